package net.sf.jaer.event;

/** Stand-in for jAER 3.3 {@code net.sf.jaer.event.TypedDataPacket}: one homogeneous packet of a {@link PacketBundle}. */
public interface TypedDataPacket {
    PacketType getPacketType();

    int getSize();

    default boolean isEmpty() {
        return getSize() == 0;
    }

    void clear();

    long getFirstTimestampUs();

    long getLastTimestampUs();
}

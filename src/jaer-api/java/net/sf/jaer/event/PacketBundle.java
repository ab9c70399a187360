package net.sf.jaer.event;

import java.util.ArrayList;
import java.util.Collections;
import java.util.Iterator;
import java.util.List;

/**
 * Stand-in for jAER 3.3 {@code net.sf.jaer.event.PacketBundle}: the typed packets of one time slice, in delivery
 * order. Note {@link #add} silently drops null and EMPTY packets; {@link #addAllowEmpty} keeps empty ones.
 */
public class PacketBundle implements Iterable<TypedDataPacket> {

    private final List<TypedDataPacket> packets = new ArrayList<>(8);

    public PacketBundle() {
    }

    public void clear() {
        packets.clear();
    }

    public void add(TypedDataPacket packet) {
        if (packet != null && !packet.isEmpty()) {
            packets.add(packet);
        }
    }

    public void addAllowEmpty(TypedDataPacket packet) {
        if (packet != null) {
            packets.add(packet);
        }
    }

    public int getNumPackets() {
        return packets.size();
    }

    public boolean isEmpty() {
        return packets.isEmpty();
    }

    public TypedDataPacket get(int i) {
        return packets.get(i);
    }

    public List<TypedDataPacket> getPackets() {
        return Collections.unmodifiableList(packets);
    }

    public EventPacket<?> getFirstPolarityPacket() {
        for (TypedDataPacket p : packets) {
            if (p.getPacketType() == PacketType.POLARITY && p instanceof EventPacket) {
                return (EventPacket<?>) p;
            }
        }
        return null;
    }

    public FramePacket getFirstFramePacket() {
        for (TypedDataPacket p : packets) {
            if (p instanceof FramePacket) {
                return (FramePacket) p;
            }
        }
        return null;
    }

    public ImuPacket getFirstImuPacket() {
        for (TypedDataPacket p : packets) {
            if (p instanceof ImuPacket) {
                return (ImuPacket) p;
            }
        }
        return null;
    }

    /** Sum of getSize() of the POLARITY packets (filtered-out events included). */
    public int getNumPolarityEvents() {
        int n = 0;
        for (TypedDataPacket p : packets) {
            if (p.getPacketType() == PacketType.POLARITY) {
                n += p.getSize();
            }
        }
        return n;
    }

    public long getFirstTimestampUs() {
        long t = Long.MAX_VALUE;
        for (TypedDataPacket p : packets) {
            if (!p.isEmpty()) {
                t = Math.min(t, p.getFirstTimestampUs());
            }
        }
        return t == Long.MAX_VALUE ? 0 : t;
    }

    public long getLastTimestampUs() {
        long t = Long.MIN_VALUE;
        for (TypedDataPacket p : packets) {
            if (!p.isEmpty()) {
                t = Math.max(t, p.getLastTimestampUs());
            }
        }
        return t == Long.MIN_VALUE ? 0 : t;
    }

    @Override
    public Iterator<TypedDataPacket> iterator() {
        return packets.iterator();
    }

    @Override
    public String toString() {
        StringBuilder sb = new StringBuilder("PacketBundle[").append(packets.size()).append(" packets:");
        for (TypedDataPacket p : packets) {
            sb.append(' ').append(p.getPacketType()).append('(').append(p.getSize()).append(')');
        }
        return sb.append(']').toString();
    }
}

package net.sf.jaer.event;

/**
 * Stand-in for jAER 3.3 {@code net.sf.jaer.event.FramePacket} (one APS frame of a {@link PacketBundle}). Only
 * what the filter API needs: it appears in {@code EventFilter2D.processFrame}, which passes it through.
 */
public class FramePacket implements TypedDataPacket {

    private int width;
    private int height;
    private long timestampStartUs;
    private long timestampEndUs;

    public FramePacket() {
    }

    @Override
    public PacketType getPacketType() {
        return PacketType.FRAME;
    }

    /** 1 when a frame is allocated, else 0. */
    @Override
    public int getSize() {
        return width > 0 && height > 0 ? 1 : 0;
    }

    @Override
    public void clear() {
        timestampStartUs = 0;
        timestampEndUs = 0;
    }

    @Override
    public long getFirstTimestampUs() {
        return timestampStartUs != 0 ? timestampStartUs : timestampEndUs;
    }

    @Override
    public long getLastTimestampUs() {
        return timestampEndUs != 0 ? timestampEndUs : timestampStartUs;
    }

    public int getWidth() {
        return width;
    }

    public int getHeight() {
        return height;
    }
}

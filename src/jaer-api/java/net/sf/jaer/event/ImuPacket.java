package net.sf.jaer.event;

import eu.seebetter.ini.chips.davis.imu.IMUSample;
import java.util.Arrays;

/**
 * Stand-in for jAER 3.3 {@code net.sf.jaer.event.ImuPacket}: a growable packet of preallocated, reused
 * {@link IMUSample} objects (copy what you keep). Type IMU6 by default.
 */
public class ImuPacket implements TypedDataPacket {

    public static final int DEFAULT_CAPACITY = 64;

    private IMUSample[] samples;
    private int size;
    private PacketType packetType = PacketType.IMU6;
    private int streamId;
    private byte source;

    public ImuPacket() {
        this(DEFAULT_CAPACITY);
    }

    public ImuPacket(int initialCapacity) {
        samples = new IMUSample[Math.max(1, initialCapacity)];
        fill(0);
    }

    private void fill(int from) {
        for (int i = from; i < samples.length; i++) {
            samples[i] = new PooledSample();
        }
    }

    /** IMUSample's no-arg constructor is protected; pooled entries are anonymous-free private subclasses. */
    private static final class PooledSample extends IMUSample {
        PooledSample() {
            super();
        }
    }

    @Override
    public PacketType getPacketType() {
        return packetType;
    }

    /** Only IMU6/IMU9 are allowed (IllegalArgumentException otherwise); null means IMU6. */
    public void setPacketType(PacketType type) {
        if (type != null && !type.isImu()) {
            throw new IllegalArgumentException("not an IMU packet type: " + type);
        }
        packetType = type == null ? PacketType.IMU6 : type;
    }

    @Override
    public int getSize() {
        return size;
    }

    public int getCapacity() {
        return samples.length;
    }

    @Override
    public void clear() {
        size = 0;
    }

    @Override
    public long getFirstTimestampUs() {
        return size == 0 ? 0 : samples[0].getTimestampUs();
    }

    @Override
    public long getLastTimestampUs() {
        return size == 0 ? 0 : samples[size - 1].getTimestampUs();
    }

    /** @throws IndexOutOfBoundsException unless 0 &lt;= i &lt; getSize() */
    public IMUSample get(int i) {
        if (i < 0 || i >= size) {
            throw new IndexOutOfBoundsException("index " + i + " size " + size);
        }
        return samples[i];
    }

    /** Returns the next pooled sample (not cleared) and grows the size by one, doubling capacity when full. */
    public IMUSample nextOutput() {
        if (size >= samples.length) {
            int old = samples.length;
            samples = Arrays.copyOf(samples, old * 2);
            fill(old);
        }
        return samples[size++];
    }

    /** Appends a copy of the given sample. */
    public void appendCopy(IMUSample sample) {
        nextOutput().copyFrom(sample);
    }

    public int getStreamId() {
        return streamId;
    }

    public void setStreamId(int streamId) {
        this.streamId = streamId;
    }

    public byte getSource() {
        return source;
    }

    public void setSource(byte source) {
        this.source = source;
    }

    @Override
    public String toString() {
        return "ImuPacket type=" + packetType + " size=" + size + " ts=[" + getFirstTimestampUs() + "," + getLastTimestampUs() + "]";
    }
}

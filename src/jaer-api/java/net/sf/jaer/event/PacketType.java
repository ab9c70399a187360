package net.sf.jaer.event;

/** Stand-in for jAER 3.3 {@code net.sf.jaer.event.PacketType} (the AEDAT-3 packet type codes). */
public enum PacketType {
    SPECIAL(0), POLARITY(1), FRAME(2), IMU6(3), IMU9(4), SAMPLE(5), EAR(6), CONFIG(7),
    POINT1D(8), POINT2D(9), POINT3D(10), POINT4D(11), SPIKE(12);

    private final int value;

    PacketType(int value) {
        this.value = value;
    }

    public int getValue() {
        return value;
    }

    public boolean isImu() {
        return this == IMU6 || this == IMU9;
    }

    public boolean isPolarity() {
        return this == POLARITY;
    }

    public boolean isFrame() {
        return this == FRAME;
    }
}

package eu.seebetter.ini.chips.davis.imu;

/**
 * Stand-in for jAER 3.3 {@code IMUSampleType}: the seven raw words of a DAVIS IMU sample, in the order they are
 * stored in the {@code short[7]} given to {@link IMUSample#IMUSample(int, short[])}.
 */
public enum IMUSampleType {
    ax("AccelX", 0), ay("AccelY", 1), az("AccelZ", 2), temp("Temperature", 3),
    gx("GyroTiltX", 4), gy("GyroPanY", 5), gz("GyroRollZ", 6);

    public final String name;
    public final int code;

    IMUSampleType(String name, int code) {
        this.name = name;
        this.code = code;
    }
}

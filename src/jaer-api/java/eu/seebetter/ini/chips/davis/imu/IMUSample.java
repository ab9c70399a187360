package eu.seebetter.ini.chips.davis.imu;

/**
 * Stand-in for jAER 3.3 {@code eu.seebetter.ini.chips.davis.imu.IMUSample}: one 6-axis IMU sample plus
 * temperature, kept as the seven raw 16-bit words (order: {@link IMUSampleType}) and converted on access.
 * <p>
 * Behaviour reproduced from jAER 3.3: physical values are raw * scale, with sign flips on accel X, gyro X
 * (tilt) and gyro Z (roll), so that the getters describe camera motion; the gyro and accel scales are
 * global static settings (class defaults 1/65.5 deg/s and 1/8192 g per LSB; real DAVIS chips overwrite them
 * from their IMU full-scale preference, by default 1/32.8 and 1/4096); temperature is raw/340 + 35 C;
 * {@link #setFromPhysicalUnits} rounds to the LSB and wraps (16-bit cast) above full scale.
 */
public class IMUSample {

    public static final int SIZE_EVENTS = 7;

    private static float accelSensitivityScaleFactorGPerLsb = 1f / 8192;
    private static float gyroSensitivityScaleFactorDegPerSecPerLsb = 1f / 65.5f;
    private static final float TEMPERATURE_SCALE_DEGC_PER_LSB = 1f / 340;
    private static final float TEMPERATURE_OFFSET_DEGC = 35;
    private static float fullScaleAccelG = 4f;
    private static float fullScaleGyroDegPerSec = 1000f;

    private static int previousTimestampUs;
    private static boolean anySampleSeen;
    private static float averageIntervalUs;

    private final short[] data = new short[SIZE_EVENTS];
    private int timestampUs;
    private int deltaTimeUs;

    public static float getFullScaleAccelG() {
        return fullScaleAccelG;
    }

    public static void setFullScaleAccelG(float g) {
        fullScaleAccelG = g;
    }

    public static float getFullScaleGyroDegPerSec() {
        return fullScaleGyroDegPerSec;
    }

    public static void setFullScaleGyroDegPerSec(float dps) {
        fullScaleGyroDegPerSec = dps;
    }

    public static float getAccelSensitivityScaleFactorGPerLsb() {
        return accelSensitivityScaleFactorGPerLsb;
    }

    public static void setAccelSensitivityScaleFactorGPerLsb(float s) {
        accelSensitivityScaleFactorGPerLsb = s;
    }

    public static float getGyroSensitivityScaleFactorDegPerSecPerLsb() {
        return gyroSensitivityScaleFactorDegPerSecPerLsb;
    }

    public static void setGyroSensitivityScaleFactorDegPerSecPerLsb(float s) {
        gyroSensitivityScaleFactorDegPerSecPerLsb = s;
    }

    protected IMUSample() {
    }

    /** Builds a sample from the seven raw words (ax, ay, az, temp, gx, gy, gz) and updates the interval statistics. */
    public IMUSample(int ts, short[] buf) {
        this();
        copyRaw(ts, buf);
        track(ts);
    }

    private void copyRaw(int ts, short[] buf) {
        timestampUs = ts;
        System.arraycopy(buf, 0, data, 0, SIZE_EVENTS);
    }

    private void track(int ts) {
        deltaTimeUs = ts - previousTimestampUs;
        float d = anySampleSeen ? deltaTimeUs : 0;
        averageIntervalUs = averageIntervalUs == 0 ? d : averageIntervalUs + 0.01f * (d - averageIntervalUs);
        anySampleSeen = true;
        previousTimestampUs = ts;
    }

    public void copyFrom(IMUSample src) {
        System.arraycopy(src.data, 0, data, 0, SIZE_EVENTS);
        timestampUs = src.timestampUs;
        deltaTimeUs = src.deltaTimeUs;
    }

    public short getSensorRaw(IMUSampleType type) {
        return data[type.ordinal()];
    }

    public final float getAccelX() {
        return -data[IMUSampleType.ax.code] * accelSensitivityScaleFactorGPerLsb;
    }

    public final float getAccelY() {
        return data[IMUSampleType.ay.code] * accelSensitivityScaleFactorGPerLsb;
    }

    public final float getAccelZ() {
        return data[IMUSampleType.az.code] * accelSensitivityScaleFactorGPerLsb;
    }

    /** Roll rate in deg/s (raw gz with sign flipped). */
    public final float getGyroRollZ() {
        return -data[IMUSampleType.gz.code] * gyroSensitivityScaleFactorDegPerSecPerLsb;
    }

    /** Tilt rate in deg/s (raw gx with sign flipped). */
    public final float getGyroTiltX() {
        return -data[IMUSampleType.gx.code] * gyroSensitivityScaleFactorDegPerSecPerLsb;
    }

    /** Pan (yaw) rate in deg/s (raw gy). */
    public final float getGyroYawY() {
        return data[IMUSampleType.gy.code] * gyroSensitivityScaleFactorDegPerSecPerLsb;
    }

    public final float getTemperature() {
        return data[IMUSampleType.temp.code] * TEMPERATURE_SCALE_DEGC_PER_LSB + TEMPERATURE_OFFSET_DEGC;
    }

    public final int getTimestampUs() {
        return timestampUs;
    }

    public void setTimestampUs(int timestamp) {
        timestampUs = timestamp;
    }

    /** Sets all values from physical units (g, deg/s, C); quantized to the current LSB, wrapping above full scale. */
    public void setFromPhysicalUnits(int timestampUs, float accelXg, float accelYg, float accelZg,
            float gyroTiltXdps, float gyroYawYdps, float gyroRollZdps, float temperatureC) {
        this.timestampUs = timestampUs;
        data[IMUSampleType.ax.code] = (short) Math.round(-accelXg / accelSensitivityScaleFactorGPerLsb);
        data[IMUSampleType.ay.code] = (short) Math.round(accelYg / accelSensitivityScaleFactorGPerLsb);
        data[IMUSampleType.az.code] = (short) Math.round(accelZg / accelSensitivityScaleFactorGPerLsb);
        data[IMUSampleType.gx.code] = (short) Math.round(-gyroTiltXdps / gyroSensitivityScaleFactorDegPerSecPerLsb);
        data[IMUSampleType.gy.code] = (short) Math.round(gyroYawYdps / gyroSensitivityScaleFactorDegPerSecPerLsb);
        data[IMUSampleType.gz.code] = (short) Math.round(-gyroRollZdps / gyroSensitivityScaleFactorDegPerSecPerLsb);
        data[IMUSampleType.temp.code] = (short) Math.round((temperatureC - TEMPERATURE_OFFSET_DEGC) / TEMPERATURE_SCALE_DEGC_PER_LSB);
        track(timestampUs);
    }

    public static float getAverageSampleIntervalUs() {
        return averageIntervalUs;
    }

    public int getDeltaTimeUs() {
        return deltaTimeUs;
    }

    @Override
    public String toString() {
        return String.format("IMUSample ts=%d accel=(%.3f,%.3f,%.3f)g gyro tilt/pan/roll=(%.2f,%.2f,%.2f)deg/s temp=%.1fC",
                timestampUs, getAccelX(), getAccelY(), getAccelZ(), getGyroTiltX(), getGyroYawY(), getGyroRollZ(), getTemperature());
    }
}

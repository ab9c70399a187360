package io.github.imusteadicam.core.imu;

import java.util.Locale;

/**
 * The IMU sanity policy: a gyro sample is usable when all three rates are finite and within
 * {@value #MAX_RATE_DEG_PER_S} deg/s (twice the widest full scale, 2000 deg/s, of the IMUs DAVIS and
 * DVXplorer cameras carry: beyond it a value is damage, not motion). Unusable samples are skipped
 * before they reach the integration or a calibration, and counted here with the time of the first.
 * A run where they outnumber the usable ones is refused ({@link #mostlyUnusable}).
 */
public final class ImuSampleCheck {
    public static final double MAX_RATE_DEG_PER_S = 4000;

    private long unusable;
    private long firstUnusableUs;

    /** True when the three rates (deg/s, any axes) are finite and within the limit. */
    public static boolean usable(double gyroXDegPerS, double gyroYDegPerS, double gyroZDegPerS) {
        // a NaN fails every comparison, an infinity this one
        return Math.abs(gyroXDegPerS) <= MAX_RATE_DEG_PER_S && Math.abs(gyroYDegPerS) <= MAX_RATE_DEG_PER_S
                && Math.abs(gyroZDegPerS) <= MAX_RATE_DEG_PER_S;
    }

    /** Checks one sample; counts it when it is unusable. Returns whether it may be used. */
    public boolean accept(long timestampUs, double gyroXDegPerS, double gyroYDegPerS, double gyroZDegPerS) {
        if (usable(gyroXDegPerS, gyroYDegPerS, gyroZDegPerS)) {
            return true;
        }
        if (unusable++ == 0) {
            firstUnusableUs = timestampUs;
        }
        return false;
    }

    /** True when the unusable samples outnumber the usable ones: the gyro stream is not to be trusted. */
    public static boolean mostlyUnusable(long unusable, long usable) {
        return unusable > usable;
    }

    /** Samples skipped so far. */
    public long unusable() {
        return unusable;
    }

    /** Timestamp of the first skipped sample (meaningful when {@link #unusable()} > 0). */
    public long firstUnusableUs() {
        return firstUnusableUs;
    }

    public void clear() {
        unusable = 0;
        firstUnusableUs = 0;
    }

    /** One sentence for summaries: how many were skipped, why, and when the first was; "" when none. */
    public String describe() {
        if (unusable == 0) {
            return "";
        }
        return String.format(Locale.ROOT, "%,d IMU sample(s) dropped (a gyro rate not finite or beyond %.0f deg/s),"
                + " the first at t=%d us", unusable, MAX_RATE_DEG_PER_S, firstUnusableUs);
    }
}

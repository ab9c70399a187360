package io.github.imusteadicam.core;

/**
 * Holding back late events, for the batch tool and the jAER filter alike: an event at or after the newest
 * IMU sample waits until the next sample makes its transform an interpolation, and at most
 * {@link #MAX_HELD_EVENTS} wait (the oldest beyond that go on, extrapolated).
 */
public final class HoldBack {
    /**
     * The cap: 2^20 events is 0.1 s of a sensor at 10 M events/s, far more than the one IMU interval
     * (about 1 ms) that normally waits, while a stalled IMU cannot grow the memory beyond some 20 MB.
     */
    public static final int MAX_HELD_EVENTS = 1 << 20;

    private HoldBack() {}

    /** Whether an event at {@code timestampUs} waits, when the IMU interpolates up to {@code coveredUs}. */
    public static boolean waits(long timestampUs, long coveredUs) {
        return timestampUs >= coveredUs;
    }

    /**
     * The time from which the time-ordered events {@code timestampUs[0, size)} wait: {@code coveredUs},
     * or later when more than {@code maxHeld} would wait, so that at most {@code maxHeld} do.
     */
    public static long waitFromUs(long[] timestampUs, int size, long coveredUs, int maxHeld) {
        int k = size;
        while (k > 0 && waits(timestampUs[k - 1], coveredUs)) {
            k--;
        }
        if (size - k <= maxHeld) {
            return coveredUs;
        }
        if (maxHeld == 0) {
            return Long.MAX_VALUE;
        }
        // the newest maxHeld wait; an equal time just before them goes on with them, not split from it
        long t = timestampUs[size - maxHeld];
        return timestampUs[size - maxHeld - 1] == t ? t + 1 : t;
    }
}

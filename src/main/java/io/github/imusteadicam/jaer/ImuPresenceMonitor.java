package io.github.imusteadicam.jaer;

import java.util.Locale;

/**
 * Decides that a camera or a recording has no IMU: no IMU sample among the first
 * {@link #NO_IMU_AFTER_EVENTS} events or {@link #NO_IMU_AFTER_US} of event time since the last reset.
 * Then the filter passes events through unchanged instead of "stabilizing" with a zero rotation, and
 * says why once. An IMU sample at any time ends that state.
 */
public final class ImuPresenceMonitor {
    public static final long NO_IMU_AFTER_EVENTS = 100_000;
    public static final long NO_IMU_AFTER_US = 1_000_000;

    private boolean imuSeen;
    private boolean noImu;
    private long eventsWithoutImu;
    private boolean haveFirstEvent;
    private long firstEventUs;

    /** An IMU sample arrived. Returns true when this ends a no-IMU state. */
    public boolean imuSample() {
        boolean ended = noImu;
        imuSeen = true;
        noImu = false;
        return ended;
    }

    /**
     * {@code n} events up to {@code lastEventUs} arrived. Returns true when this call decides that
     * there is no IMU (once).
     */
    public boolean events(int n, long firstUs, long lastUs) {
        if (imuSeen || noImu || n <= 0) {
            return false;
        }
        if (!haveFirstEvent) {
            haveFirstEvent = true;
            firstEventUs = firstUs;
        }
        eventsWithoutImu += n;
        if (eventsWithoutImu >= NO_IMU_AFTER_EVENTS || lastUs - firstEventUs >= NO_IMU_AFTER_US) {
            noImu = true;
            return true;
        }
        return false;
    }

    /** True once decided that there is no IMU, until an IMU sample arrives. */
    public boolean noImu() {
        return noImu;
    }

    public boolean imuSeen() {
        return imuSeen;
    }

    /** The one-sentence reason for a status line. */
    public String message(String chipName) {
        return String.format(Locale.ROOT,
                "no IMU samples in the first %,d events / %.1f s of %s: passing events through unchanged "
                        + "(a camera without IMU such as a DVS128, a recording without IMU data, or IMU disabled in the camera's settings)",
                eventsWithoutImu, (double) NO_IMU_AFTER_US / 1e6, chipName);
    }

    /** Forget what was seen (reset, rewind, new file). */
    public void clear() {
        imuSeen = false;
        noImu = false;
        eventsWithoutImu = 0;
        haveFirstEvent = false;
    }
}

package io.github.imusteadicam.jaer;

/**
 * Turns jAER's 32-bit int timestamps (us) into a continuous long timeline. A forward step across the
 * int overflow (about every 35.8 minutes) is just a small positive difference in int arithmetic, so
 * the long value keeps growing. A backward step larger than {@link #jumpThresholdUs()} is reported as
 * a jump (a rewind, a timestamp reset or another file): the caller resets and the timeline restarts
 * at the raw value, or on another clock with {@link #alignTo}. A step of more than 2^31 us either way
 * cannot be told from one the other way (a reset from a raw value in the negative half looks like a
 * forward step); jAER's timestamp-reset notification covers that case.
 *
 * <p>Pure and allocation-free; one per stream (events, IMU), used from one thread.
 */
public final class TimestampUnwrapper {
    private final int jumpThresholdUs;
    private boolean started;
    private boolean pendingAlign;
    private TimestampUnwrapper alignReference;
    private int lastRaw;
    private long lastUs;
    private boolean jumped;
    private long jumps;

    /** @param jumpThresholdUs a backward step of more than this many us is a jump (must be > 0) */
    public TimestampUnwrapper(int jumpThresholdUs) {
        if (jumpThresholdUs <= 0) {
            throw new IllegalArgumentException("jump threshold must be > 0 us, got " + jumpThresholdUs);
        }
        this.jumpThresholdUs = jumpThresholdUs;
    }

    public int jumpThresholdUs() {
        return jumpThresholdUs;
    }

    /**
     * The unwrapped time of {@code rawUs}. After a call, {@link #jumped()} tells whether this step was
     * a backward jump; then the returned value is {@code rawUs} itself (the timeline restarted).
     */
    public long unwrap(int rawUs) {
        if (!started) {
            start(rawUs);
            return lastUs;
        }
        if (isJump(lastRaw, rawUs)) {
            jumped = true;
            jumps++;
            lastRaw = rawUs;
            lastUs = rawUs;
            return lastUs;
        }
        jumped = false;
        lastUs = step(lastUs, lastRaw, rawUs);
        lastRaw = rawUs;
        return lastUs;
    }

    /** Whether the step from {@code fromRawUs} to {@code rawUs} goes back by more than the threshold. */
    boolean isJump(int fromRawUs, int rawUs) {
        return rawUs - fromRawUs < -jumpThresholdUs; // int arithmetic: a step across the overflow stays small
    }

    /**
     * The unwrapped time of {@code rawUs}, a step of less than 2^31 us from {@code fromRawUs}, whose
     * unwrapped time is {@code fromUs}: int arithmetic, so that a step across the overflow stays small.
     */
    public static long step(long fromUs, int fromRawUs, int rawUs) {
        return fromUs + (rawUs - fromRawUs);
    }

    /**
     * Moves the timeline to {@code rawUs} at {@code us}, which the caller unwrapped with {@link #step}
     * from {@link #lastRawUs()} and {@link #lastUs()} through steps that were no jumps (it must be started).
     */
    public void advanceTo(int rawUs, long us) {
        jumped = false;
        lastRaw = rawUs;
        lastUs = us;
    }

    private void start(int rawUs) {
        started = true;
        jumped = false;
        lastRaw = rawUs;
        if (pendingAlign && alignReference != null && alignReference.started) {
            lastUs = alignReference.lastUs + (rawUs - alignReference.lastRaw);
        } else {
            lastUs = rawUs;
        }
        pendingAlign = false;
        alignReference = null;
    }

    /** True when the last {@link #unwrap} was a backward jump beyond the threshold. */
    public boolean jumped() {
        return jumped;
    }

    /** Number of jumps seen since construction. */
    public long jumps() {
        return jumps;
    }

    public boolean isStarted() {
        return started;
    }

    /** The last raw value seen (valid once started). */
    public int lastRawUs() {
        return lastRaw;
    }

    /** The last unwrapped value (valid once started). */
    public long lastUs() {
        return lastUs;
    }

    /**
     * Re-expresses the last value on {@code reference}'s timeline (same raw clock) and returns it, so
     * that two streams of the same clock agree after one of them restarted.
     */
    public long alignTo(TimestampUnwrapper reference) {
        if (started && reference.started) {
            lastUs = reference.lastUs + (lastRaw - reference.lastRaw);
        }
        return lastUs;
    }

    /** Forget the timeline; the next value starts a new one on {@code reference}'s (or its own raw value). */
    public void restartOn(TimestampUnwrapper reference) {
        started = false;
        jumped = false;
        pendingAlign = reference != null;
        alignReference = reference;
    }

    /** Forget everything but the jump count. */
    public void clear() {
        restartOn(null);
    }
}

package io.github.imusteadicam.core;

/**
 * What the stabilized view does over time, as a user chooses it; each mode is a high-pass time
 * constant and a saccade reset limit, chosen by measurement (docs/algorithm.md, docs/metrics.md).
 * The project's defaults are {@link #BATCH_DEFAULT} for files and {@link #VIEWER_DEFAULT} for the live
 * jAER view; {@link StabilizerConfig} starts from the batch default.
 */
public enum StabilizationMode {
    /**
     * The view stays locked to the scene: no high-pass, so every window is compensated fully, even
     * under a steady pan; the transform jumps back (a saccade) only when an angle exceeds 15 deg,
     * when a large part of the array would be off the view anyway. The sharpest output of a file. A
     * file is first searched for the gyro bias across gravity ({@code calibration.GravityBias}), so an
     * uncorrected bias does not carry the locked view off the array.
     */
    LOCK(Double.POSITIVE_INFINITY, 15, true),
    /**
     * The view follows deliberate pans: the paper's high-pass, relaxing to the camera's current view
     * with a 2.5 s time constant (jAER master's Steadicam uses the same), reset at 30 deg. For
     * watching live: the picture never drifts far off, at the cost of compensating a steady rotation
     * less and less.
     */
    FOLLOW(2500, 30, false);

    /** The mode of the batch tool (files). */
    public static final StabilizationMode BATCH_DEFAULT = LOCK;
    /** The mode of the live jAER filter. */
    public static final StabilizationMode VIEWER_DEFAULT = FOLLOW;

    private final double tauMs;
    private final double resetLimitDeg;
    private final boolean biasFromGravity;

    StabilizationMode(double tauMs, double resetLimitDeg, boolean biasFromGravity) {
        this.tauMs = tauMs;
        this.resetLimitDeg = resetLimitDeg;
        this.biasFromGravity = biasFromGravity;
    }

    /**
     * True when a tool that sees the whole recording first estimates the gyro bias across gravity from
     * the accelerometer and subtracts it, unless a bias is given (option, calibration file, still segment).
     */
    public boolean biasFromGravity() {
        return biasFromGravity;
    }

    /** High-pass time constant of pan, tilt and roll, ms; infinity = no high-pass. */
    public double tauMs() {
        return tauMs;
    }

    /** Saccade reset limit, degrees. */
    public double resetLimitDeg() {
        return resetLimitDeg;
    }

    /** Sets this mode's time constants and reset limit in {@code c}; returns {@code c}. */
    public StabilizerConfig applyTo(StabilizerConfig c) {
        return c.withTauPanTiltMs(tauMs).withTauRollMs(tauMs).withResetLimitDeg(resetLimitDeg);
    }
}

package io.github.imusteadicam.core.kinematics;

/**
 * First-order high-pass of the orientation: with no rotation, each component of the rotation vector
 * decays as exp(-t/tau), so after tau it is 1/e of where it was and the stabilizing transform
 * relaxes to zero when motion stops. Separate time constants for pan/tilt (x, y) and roll (z).
 * An infinite tau turns the relaxation off.
 */
public final class HighPassRelaxation {
    private final double tauPanTiltUs;
    private final double tauRollUs;

    /** @param tauPanTiltMs tau for tilt and pan, ms (&gt; 0; infinity = off); @param tauRollMs likewise for roll */
    public HighPassRelaxation(double tauPanTiltMs, double tauRollMs) {
        if (!(tauPanTiltMs > 0) || !(tauRollMs > 0)) {
            throw new IllegalArgumentException("high-pass time constants must be > 0 ms (infinity turns the "
                    + "high-pass off), got pan/tilt " + tauPanTiltMs + " ms, roll " + tauRollMs + " ms");
        }
        this.tauPanTiltUs = tauPanTiltMs * 1000.0;
        this.tauRollUs = tauRollMs * 1000.0;
    }

    /** Decays rotation vector {@code r} over {@code dtUs} microseconds. */
    public void relax(double dtUs, double[] r) {
        if (dtUs <= 0) {
            return;
        }
        if (dtUs != cachedDtUs) {
            // IMU samples come at a fixed rate: the same step gives the same factors, so exp runs once.
            cachedDtUs = dtUs;
            cachedPanTilt = decayFactor(dtUs, tauPanTiltUs);
            cachedRoll = decayFactor(dtUs, tauRollUs);
        }
        r[0] *= cachedPanTilt;
        r[1] *= cachedPanTilt;
        r[2] *= cachedRoll;
    }

    private double cachedDtUs = Double.NaN;
    private double cachedPanTilt;
    private double cachedRoll;

    private static double decayFactor(double dtUs, double tauUs) {
        return Double.isInfinite(tauUs) ? 1.0 : Math.exp(-dtUs / tauUs);
    }
}

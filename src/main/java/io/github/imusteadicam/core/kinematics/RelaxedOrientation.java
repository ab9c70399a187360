package io.github.imusteadicam.core.kinematics;

/**
 * The orientation the stabilizer compensates: integrated gyro rates, high-passed with tau, reset to
 * zero when an angle exceeds the limit. The relaxation is split around the integration step
 * (half an interval before, half after) so that integration and decay commute to second order.
 */
public final class RelaxedOrientation {
    private final OrientationIntegrator integrator;
    private final HighPassRelaxation highPass;
    private final SaccadeReset saccade;
    private final double[] r = new double[3];
    private long resets;

    public RelaxedOrientation(IntegrationMethod method, HighPassRelaxation highPass, SaccadeReset saccade) {
        this.integrator = OrientationIntegrator.create(method);
        this.highPass = highPass;
        this.saccade = saccade;
    }

    public void reset() {
        integrator.reset();
        r[0] = 0;
        r[1] = 0;
        r[2] = 0;
    }

    /**
     * Advances over one IMU interval of {@code dtUs} with rates w0 (start) and w1 (end), rad/s.
     * Writes the orientation reached at the end of the interval, before any reset, into
     * {@code beforeReset}, and returns true when the saccade reset then fired (the orientation is
     * zero from here on).
     */
    public boolean advance(double dtUs, double w0x, double w0y, double w0z,
                           double w1x, double w1y, double w1z, double[] beforeReset) {
        double halfUs = 0.5 * dtUs;
        highPass.relax(halfUs, r);
        integrator.setRotationVectorRad(r[0], r[1], r[2]);
        integrator.integrate(dtUs * 1e-6, w0x, w0y, w0z, w1x, w1y, w1z);
        integrator.rotationVectorRad(r);
        highPass.relax(halfUs, r);
        beforeReset[0] = r[0];
        beforeReset[1] = r[1];
        beforeReset[2] = r[2];
        if (saccade.exceeds(r)) {
            reset();
            resets++;
            return true;
        }
        return false;
    }

    /** Decays without rotation over {@code dtUs} (used across IMU gaps, where the motion is unknown). */
    public void relaxOnly(double dtUs, double[] out) {
        highPass.relax(dtUs, r);
        out[0] = r[0];
        out[1] = r[1];
        out[2] = r[2];
    }

    /** The current orientation as a rotation vector (rad): x tilt, y pan, z roll. */
    public void rotationVectorRad(double[] out) {
        out[0] = r[0];
        out[1] = r[1];
        out[2] = r[2];
    }

    public long resetCount() {
        return resets;
    }
}

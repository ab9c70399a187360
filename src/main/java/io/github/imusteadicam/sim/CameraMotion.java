package io.github.imusteadicam.sim;

/**
 * A camera rotation as a smooth function of time, with its exact body rate.
 *
 * <p>Time {@code tS} is seconds since the start of the recording (the config's {@code t0Us}).
 * {@link #orientation} gives R(t), the rotation that maps camera-frame vectors to the reference frame
 * (the camera at t = 0, so R(0) = I): {@code d_ref = R(t) d_cam}. {@link #bodyRateRadPerS} gives the
 * angular rate w(t) in the camera frame with {@code dR/dt = R [w]x}; positive w_y pans the camera right
 * (a static scene then moves left in the image), positive w_x tilts it up (scene moves down), positive
 * w_z rolls it clockwise as seen from behind. Implementations compute w in closed form from the same
 * functions as R, so the two agree to rounding error.
 */
public interface CameraMotion {
    /** Writes R(t) (camera to reference) row-major into {@code rOut[0..8]}. */
    void orientation(double tS, double[] rOut);

    /** Writes the camera-frame body rate w(t) in rad/s into {@code wOut[0..2]}. */
    void bodyRateRadPerS(double tS, double[] wOut);

    /** An upper bound of |w(t)| over all t, rad/s. */
    double maxRateRadPerS();

    /**
     * An upper bound of |dw/dt| over all t, rad/s^2, which lets the simulator size its steps from the
     * current rate instead of the global maximum; infinite when unknown.
     */
    default double maxAngularAccelerationRadPerS2() {
        return Double.POSITIVE_INFINITY;
    }
}

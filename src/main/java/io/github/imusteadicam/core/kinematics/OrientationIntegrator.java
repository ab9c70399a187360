package io.github.imusteadicam.core.kinematics;

/**
 * Integrates camera-frame body rates into an orientation, kept as the rotation vector (radians) that
 * maps camera-frame directions to the reference frame. One call per IMU interval.
 */
public interface OrientationIntegrator {
    /** Back to the reference orientation (zero rotation). */
    void reset();

    /**
     * Advances over one IMU interval of {@code dtS} seconds whose rates at its start and end are
     * w0 and w1 (rad/s, camera frame: x right, y down, z forward).
     */
    void integrate(double dtS, double w0x, double w0y, double w0z, double w1x, double w1y, double w1z);

    /** Writes the current orientation as a rotation vector (rad) into {@code out[0..2]}. */
    void rotationVectorRad(double[] out);

    /** Replaces the current orientation (used by the high-pass relaxation and the saccade reset). */
    void setRotationVectorRad(double rx, double ry, double rz);

    static OrientationIntegrator create(IntegrationMethod method) {
        return method == IntegrationMethod.PER_AXIS ? new PerAxisIntegrator() : new QuaternionIntegrator();
    }
}

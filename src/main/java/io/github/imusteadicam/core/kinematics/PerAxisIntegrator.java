package io.github.imusteadicam.core.kinematics;

/**
 * The paper's eq. 2: per-axis running sums, angle_i += rate_i * dt with the interval's newest rate
 * (the sample that closes the interval), as the paper and jAER's Steadicam do. The three angles
 * are then read as a rotation vector (tilt about x, pan about y, roll about z).
 */
public final class PerAxisIntegrator implements OrientationIntegrator {
    private double angleXRad;
    private double angleYRad;
    private double angleZRad;

    @Override
    public void reset() {
        angleXRad = 0;
        angleYRad = 0;
        angleZRad = 0;
    }

    @Override
    public void integrate(double dtS, double w0x, double w0y, double w0z, double w1x, double w1y, double w1z) {
        angleXRad += w1x * dtS;
        angleYRad += w1y * dtS;
        angleZRad += w1z * dtS;
    }

    @Override
    public void rotationVectorRad(double[] out) {
        out[0] = angleXRad;
        out[1] = angleYRad;
        out[2] = angleZRad;
    }

    @Override
    public void setRotationVectorRad(double rx, double ry, double rz) {
        angleXRad = rx;
        angleYRad = ry;
        angleZRad = rz;
    }
}

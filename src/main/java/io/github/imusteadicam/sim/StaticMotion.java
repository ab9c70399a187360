package io.github.imusteadicam.sim;

/** A camera that does not move: R(t) = I, w(t) = 0. */
public final class StaticMotion implements CameraMotion {
    public static final StaticMotion INSTANCE = new StaticMotion();

    private StaticMotion() {}

    @Override
    public void orientation(double tS, double[] rOut) {
        Rotation3.set(rOut, 1, 0, 0, 0, 1, 0, 0, 0, 1);
    }

    @Override
    public void bodyRateRadPerS(double tS, double[] wOut) {
        wOut[0] = 0;
        wOut[1] = 0;
        wOut[2] = 0;
    }

    @Override
    public double maxRateRadPerS() {
        return 0;
    }

    @Override
    public double maxAngularAccelerationRadPerS2() {
        return 0;
    }
}

package io.github.imusteadicam.sim;

/**
 * A hand shake: sinusoidal pan, tilt and roll of different frequencies and phases, so that all three
 * axes are exercised and their combination does not repeat quickly. Each axis is given by its peak
 * rate; the angles start at 0 (R(0) = I).
 */
public final class ShakeMotion extends PanTiltRollMotion {
    public ShakeMotion(SinusoidAngle pan, SinusoidAngle tilt, SinusoidAngle roll) {
        super(pan, tilt, roll);
    }

    /**
     * The shake of the paper's Fig. 5 experiment (about 7 Hz, about 200 deg/s peak): pan 196 deg/s
     * peak at 7 Hz, tilt 60 deg/s at 6.3 Hz, roll 30 deg/s at 5 Hz, so that both the pan-axis peak and
     * the peak of |w| are about 200 deg/s (|w| <= sqrt(196^2 + 60^2 + 30^2) = 207 deg/s).
     */
    public static ShakeMotion paperFig5() {
        return new ShakeMotion(
                SinusoidAngle.ofDegrees(196, 7.0, 0),
                SinusoidAngle.ofDegrees(60, 6.3, 60),
                SinusoidAngle.ofDegrees(30, 5.0, 130));
    }
}

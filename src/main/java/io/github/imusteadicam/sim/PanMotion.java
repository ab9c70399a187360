package io.github.imusteadicam.sim;

/**
 * A pan (rotation about camera y) made of smooth rate pulses, optionally with a small sinusoidal
 * jitter on pan and tilt as from a hand-held camera.
 */
public final class PanMotion extends PanTiltRollMotion {
    public PanMotion(AngleProfile pan, AngleProfile tilt) {
        super(pan, tilt, AngleProfile.ZERO);
    }

    /** A pure pan at a constant rate from t = 0 (pan angle = rate * t), no tilt, no roll. */
    public static PanMotion constantRate(double rateDegPerS) {
        double w = Math.toRadians(rateDegPerS);
        AngleProfile pan = new AngleProfile() {
            @Override
            public double angleRad(double tS) {
                return w * tS;
            }

            @Override
            public double rateRadPerS(double tS) {
                return w;
            }

            @Override
            public double maxRateRadPerS() {
                return Math.abs(w);
            }

            @Override
            public double maxAccelerationRadPerS2() {
                return 0;
            }
        };
        return new PanMotion(pan, AngleProfile.ZERO);
    }

    /**
     * Back-and-forth sweeps: the duration is cut into periods of at most 1 s; in each period the camera
     * rests 10 %, ramps up 10 %, pans at {@code peakRateDegPerS} for 60 %, ramps down 10 % and rests
     * 10 %, with the direction alternating from period to period (so the view stays on the scene).
     * {@code jitterDegPerS} adds sinusoids of that peak rate on pan (11 Hz) and tilt (13 Hz); 0 for
     * none.
     */
    public static PanMotion sweeps(long durationUs, double peakRateDegPerS, double jitterDegPerS) {
        double durationS = durationUs * 1e-6;
        int periods = Math.max(1, (int) Math.ceil(durationS / 1.0 - 1e-9));
        double periodS = durationS / periods;
        double[] start = new double[periods];
        double[] ramp = new double[periods];
        double[] hold = new double[periods];
        double[] peak = new double[periods];
        for (int i = 0; i < periods; i++) {
            start[i] = i * periodS + 0.1 * periodS;
            ramp[i] = 0.1 * periodS;
            hold[i] = 0.6 * periodS;
            peak[i] = Math.toRadians(peakRateDegPerS) * (i % 2 == 0 ? 1 : -1);
        }
        AngleProfile pan = new RatePulseAngle(start, ramp, hold, peak);
        AngleProfile tilt = AngleProfile.ZERO;
        if (jitterDegPerS != 0) {
            pan = AngleProfile.sum(pan, SinusoidAngle.ofDegrees(jitterDegPerS, 11.0, 20));
            tilt = SinusoidAngle.ofDegrees(jitterDegPerS, 13.0, 75);
        }
        return new PanMotion(pan, tilt);
    }
}

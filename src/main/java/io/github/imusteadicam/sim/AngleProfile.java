package io.github.imusteadicam.sim;

/**
 * One rotation angle as a smooth function of time with its exact derivative, the building block of
 * {@link PanTiltRollMotion}. Time is seconds since the start of the recording.
 */
public interface AngleProfile {
    /** The profile that is always 0. */
    AngleProfile ZERO = new AngleProfile() {
        @Override
        public double angleRad(double tS) {
            return 0;
        }

        @Override
        public double rateRadPerS(double tS) {
            return 0;
        }

        @Override
        public double maxRateRadPerS() {
            return 0;
        }

        @Override
        public double maxAccelerationRadPerS2() {
            return 0;
        }
    };

    double angleRad(double tS);

    /** d angleRad / dt, exactly. */
    double rateRadPerS(double tS);

    /** Upper bound of |rate| over all t. */
    double maxRateRadPerS();

    /** Upper bound of |d rate / dt| over all t. */
    double maxAccelerationRadPerS2();

    /** The pointwise sum of two profiles (e.g. a pan plus a jitter). */
    static AngleProfile sum(AngleProfile a, AngleProfile b) {
        return new AngleProfile() {
            @Override
            public double angleRad(double tS) {
                return a.angleRad(tS) + b.angleRad(tS);
            }

            @Override
            public double rateRadPerS(double tS) {
                return a.rateRadPerS(tS) + b.rateRadPerS(tS);
            }

            @Override
            public double maxRateRadPerS() {
                return a.maxRateRadPerS() + b.maxRateRadPerS();
            }

            @Override
            public double maxAccelerationRadPerS2() {
                return a.maxAccelerationRadPerS2() + b.maxAccelerationRadPerS2();
            }
        };
    }
}

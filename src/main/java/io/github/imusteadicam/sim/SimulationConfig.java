package io.github.imusteadicam.sim;

/**
 * Every parameter of a simulation run except the scene and the motion; immutable, built with
 * {@link #builder()}. The defaults are a DAVIS240 with the project's default 4.5 mm lens, the DVS model of the simulator
 * (contrast threshold 0.2 with 0.02 mismatch, 100 us refractory period, 0.1 Hz/pixel background noise,
 * one hot pixel firing every 1 ms) and a 1 kHz IMU with a 2 deg/s gyro bias on x.
 *
 * <p>Times are microseconds on the event clock; the recording covers [t0Us, t0Us + durationUs).
 */
public final class SimulationConfig {
    /** Group delay of the MPU-6150 gyro at the DAVIS default filter setting. */
    public static final long MPU6150_GYRO_DELAY_US = 1900;

    private final CameraModel camera;
    private final double contrastThresholdOn;
    private final double contrastThresholdOff;
    private final double thresholdMismatchSigma;
    private final long refractoryUs;
    private final double logEpsilon;
    private final int supersample;
    private final long warmupUs;
    private final double noiseRateHzPerPixel;
    private final long hotPixelPeriodUs;
    private final int hotPixelXPx;
    private final int hotPixelYPx;
    private final double maxShiftPerStepPx;
    private final long maxStepUs;
    private final double imuRateHz;
    private final double[] gyroBiasDegPerS;
    private final double gyroNoiseDegPerS;
    private final long gyroDelayUs;
    private final double accelNoiseG;
    private final double temperatureC;
    private final long seed;
    private final long durationUs;
    private final long t0Us;
    private final long chunkDurationUs;
    private final int maxEventsPerChunk;

    private SimulationConfig(Builder b) {
        camera = b.camera;
        contrastThresholdOn = b.contrastThresholdOn;
        contrastThresholdOff = b.contrastThresholdOff;
        thresholdMismatchSigma = b.thresholdMismatchSigma;
        refractoryUs = b.refractoryUs;
        logEpsilon = b.logEpsilon;
        supersample = b.supersample;
        warmupUs = b.warmupUs;
        noiseRateHzPerPixel = b.noiseRateHzPerPixel;
        hotPixelPeriodUs = b.hotPixelPeriodUs;
        hotPixelXPx = b.hotPixelXPx;
        hotPixelYPx = b.hotPixelYPx;
        maxShiftPerStepPx = b.maxShiftPerStepPx;
        maxStepUs = b.maxStepUs;
        imuRateHz = b.imuRateHz;
        gyroBiasDegPerS = b.gyroBiasDegPerS.clone();
        gyroNoiseDegPerS = b.gyroNoiseDegPerS;
        gyroDelayUs = b.gyroDelayUs;
        accelNoiseG = b.accelNoiseG;
        temperatureC = b.temperatureC;
        seed = b.seed;
        durationUs = b.durationUs;
        t0Us = b.t0Us;
        chunkDurationUs = b.chunkDurationUs;
        maxEventsPerChunk = b.maxEventsPerChunk;
    }

    public static Builder builder() {
        return new Builder();
    }

    /** A builder holding this config's values. */
    public Builder toBuilder() {
        Builder b = new Builder();
        b.camera = camera;
        b.contrastThresholdOn = contrastThresholdOn;
        b.contrastThresholdOff = contrastThresholdOff;
        b.thresholdMismatchSigma = thresholdMismatchSigma;
        b.refractoryUs = refractoryUs;
        b.logEpsilon = logEpsilon;
        b.supersample = supersample;
        b.warmupUs = warmupUs;
        b.noiseRateHzPerPixel = noiseRateHzPerPixel;
        b.hotPixelPeriodUs = hotPixelPeriodUs;
        b.hotPixelXPx = hotPixelXPx;
        b.hotPixelYPx = hotPixelYPx;
        b.maxShiftPerStepPx = maxShiftPerStepPx;
        b.maxStepUs = maxStepUs;
        b.imuRateHz = imuRateHz;
        b.gyroBiasDegPerS = gyroBiasDegPerS.clone();
        b.gyroNoiseDegPerS = gyroNoiseDegPerS;
        b.gyroDelayUs = gyroDelayUs;
        b.accelNoiseG = accelNoiseG;
        b.temperatureC = temperatureC;
        b.seed = seed;
        b.durationUs = durationUs;
        b.t0Us = t0Us;
        b.chunkDurationUs = chunkDurationUs;
        b.maxEventsPerChunk = maxEventsPerChunk;
        return b;
    }

    public CameraModel camera() {
        return camera;
    }

    /** Nominal ON threshold, in units of ln(intensity). */
    public double contrastThresholdOn() {
        return contrastThresholdOn;
    }

    /** Nominal OFF threshold (positive number), in units of ln(intensity). */
    public double contrastThresholdOff() {
        return contrastThresholdOff;
    }

    /** Standard deviation of the per-pixel threshold around the nominal values. */
    public double thresholdMismatchSigma() {
        return thresholdMismatchSigma;
    }

    public long refractoryUs() {
        return refractoryUs;
    }

    /** Added to the intensity before the log, L = ln(I + eps), so black does not diverge. */
    public double logEpsilon() {
        return logEpsilon;
    }

    /** Samples per pixel side: 1 = pixel centre only, 2 = 2x2 box average. */
    public int supersample() {
        return supersample;
    }

    /** Time after t0 during which the pixels are held in reset (reference level set, no events). */
    public long warmupUs() {
        return warmupUs;
    }

    public double noiseRateHzPerPixel() {
        return noiseRateHzPerPixel;
    }

    /** Period of the hot pixel, 0 for none. */
    public long hotPixelPeriodUs() {
        return hotPixelPeriodUs;
    }

    /** Hot pixel column, or -1 to choose it from the seed. */
    public int hotPixelXPx() {
        return hotPixelXPx;
    }

    /** Hot pixel row, or -1 to choose it from the seed. */
    public int hotPixelYPx() {
        return hotPixelYPx;
    }

    /** Largest image motion of any pixel in one simulation step. */
    public double maxShiftPerStepPx() {
        return maxShiftPerStepPx;
    }

    public long maxStepUs() {
        return maxStepUs;
    }

    public double imuRateHz() {
        return imuRateHz;
    }

    /** Gyro bias on camera x, y, z in deg/s (a copy). */
    public double[] gyroBiasDegPerS() {
        return gyroBiasDegPerS.clone();
    }

    /** White noise per gyro sample and axis, standard deviation in deg/s. */
    public double gyroNoiseDegPerS() {
        return gyroNoiseDegPerS;
    }

    /** The gyro reports w(t - delay) at time t; see {@link #MPU6150_GYRO_DELAY_US}. */
    public long gyroDelayUs() {
        return gyroDelayUs;
    }

    public double accelNoiseG() {
        return accelNoiseG;
    }

    public double temperatureC() {
        return temperatureC;
    }

    public long seed() {
        return seed;
    }

    public long durationUs() {
        return durationUs;
    }

    public long t0Us() {
        return t0Us;
    }

    /** Nominal time slice of a streamed chunk; a chunk ends at the first step end at or after it. */
    public long chunkDurationUs() {
        return chunkDurationUs;
    }

    /** A chunk is also closed (at a step end) once it holds this many events. */
    public int maxEventsPerChunk() {
        return maxEventsPerChunk;
    }

    /** Mutable builder with the defaults described on {@link SimulationConfig}. */
    public static final class Builder {
        private CameraModel camera = CameraModel.davis240();
        private double contrastThresholdOn = 0.2;
        private double contrastThresholdOff = 0.2;
        private double thresholdMismatchSigma = 0.02;
        private long refractoryUs = 100;
        private double logEpsilon = 1e-3;
        private int supersample = 1;
        private long warmupUs = 1000;
        private double noiseRateHzPerPixel = 0.1;
        private long hotPixelPeriodUs = 1000;
        private int hotPixelXPx = -1;
        private int hotPixelYPx = -1;
        private double maxShiftPerStepPx = 0.25;
        private long maxStepUs = 500;
        private double imuRateHz = 1000;
        private double[] gyroBiasDegPerS = {2.0, 0, 0};
        private double gyroNoiseDegPerS = 0.1;
        private long gyroDelayUs = 0;
        private double accelNoiseG = 0.005;
        private double temperatureC = 30;
        private long seed = 1;
        private long durationUs = 500_000;
        private long t0Us = 0;
        private long chunkDurationUs = 10_000;
        private int maxEventsPerChunk = 65_536;

        private Builder() {}

        public Builder camera(CameraModel v) {
            camera = v;
            return this;
        }

        /** Sets the ON and OFF thresholds to the same value. */
        public Builder contrastThreshold(double v) {
            contrastThresholdOn = v;
            contrastThresholdOff = v;
            return this;
        }

        public Builder contrastThresholdOn(double v) {
            contrastThresholdOn = v;
            return this;
        }

        public Builder contrastThresholdOff(double v) {
            contrastThresholdOff = v;
            return this;
        }

        public Builder thresholdMismatchSigma(double v) {
            thresholdMismatchSigma = v;
            return this;
        }

        public Builder refractoryUs(long v) {
            refractoryUs = v;
            return this;
        }

        public Builder logEpsilon(double v) {
            logEpsilon = v;
            return this;
        }

        public Builder supersample(int v) {
            supersample = v;
            return this;
        }

        public Builder warmupUs(long v) {
            warmupUs = v;
            return this;
        }

        public Builder noiseRateHzPerPixel(double v) {
            noiseRateHzPerPixel = v;
            return this;
        }

        public Builder hotPixelPeriodUs(long v) {
            hotPixelPeriodUs = v;
            return this;
        }

        public Builder hotPixel(int xPx, int yPx) {
            hotPixelXPx = xPx;
            hotPixelYPx = yPx;
            return this;
        }

        public Builder maxShiftPerStepPx(double v) {
            maxShiftPerStepPx = v;
            return this;
        }

        public Builder maxStepUs(long v) {
            maxStepUs = v;
            return this;
        }

        public Builder imuRateHz(double v) {
            imuRateHz = v;
            return this;
        }

        public Builder gyroBiasDegPerS(double x, double y, double z) {
            gyroBiasDegPerS = new double[] {x, y, z};
            return this;
        }

        public Builder gyroNoiseDegPerS(double v) {
            gyroNoiseDegPerS = v;
            return this;
        }

        public Builder gyroDelayUs(long v) {
            gyroDelayUs = v;
            return this;
        }

        public Builder accelNoiseG(double v) {
            accelNoiseG = v;
            return this;
        }

        public Builder temperatureC(double v) {
            temperatureC = v;
            return this;
        }

        public Builder seed(long v) {
            seed = v;
            return this;
        }

        public Builder durationUs(long v) {
            durationUs = v;
            return this;
        }

        public Builder t0Us(long v) {
            t0Us = v;
            return this;
        }

        public Builder chunkDurationUs(long v) {
            chunkDurationUs = v;
            return this;
        }

        public Builder maxEventsPerChunk(int v) {
            maxEventsPerChunk = v;
            return this;
        }

        /** Turns off background noise, the hot pixel, threshold mismatch and IMU noise and bias. */
        public Builder noiseless() {
            thresholdMismatchSigma = 0;
            noiseRateHzPerPixel = 0;
            hotPixelPeriodUs = 0;
            gyroBiasDegPerS = new double[] {0, 0, 0};
            gyroNoiseDegPerS = 0;
            accelNoiseG = 0;
            return this;
        }

        public SimulationConfig build() {
            require(camera != null, "camera is required");
            require(contrastThresholdOn > 0 && contrastThresholdOff > 0, "contrast thresholds must be > 0");
            require(thresholdMismatchSigma >= 0, "threshold mismatch must be >= 0");
            require(refractoryUs >= 0, "refractory period must be >= 0");
            require(logEpsilon > 0, "log epsilon must be > 0");
            require(supersample == 1 || supersample == 2, "supersample must be 1 or 2");
            require(warmupUs >= 0 && warmupUs < durationUs, "warm-up must be in [0, duration)");
            require(noiseRateHzPerPixel >= 0, "noise rate must be >= 0");
            require(hotPixelPeriodUs >= 0, "hot pixel period must be >= 0");
            require((hotPixelXPx < 0 && hotPixelYPx < 0)
                    || (hotPixelXPx < camera.widthPx() && hotPixelYPx < camera.heightPx()
                            && hotPixelXPx >= 0 && hotPixelYPx >= 0), "hot pixel outside the array");
            require(maxShiftPerStepPx > 0, "max shift per step must be > 0");
            require(maxStepUs >= 1, "max step must be >= 1 us");
            require(imuRateHz > 0 && imuRateHz <= 1e6, "IMU rate must be in (0, 1 MHz]");
            require(gyroNoiseDegPerS >= 0 && accelNoiseG >= 0, "noise must be >= 0");
            require(gyroDelayUs >= 0, "gyro delay must be >= 0");
            require(durationUs > 0, "duration must be > 0");
            require(t0Us >= 0, "t0 must be >= 0");
            require(chunkDurationUs > 0, "chunk duration must be > 0");
            require(maxEventsPerChunk > 0, "max events per chunk must be > 0");
            return new SimulationConfig(this);
        }

        private static void require(boolean ok, String message) {
            if (!ok) {
                throw new IllegalArgumentException(message);
            }
        }
    }
}

package io.github.imusteadicam.core.imu;

import java.util.Locale;

/**
 * Zero-rate calibration with a stillness check. It collects N camera-frame gyro samples and takes
 * their mean as the bias, but refuses the result when the samples show that the camera moved: a
 * standard deviation above {@code maxStdDegPerS} on any axis, or any sample further than
 * {@code maxDeviationDegPerS} from its axis' mean. A still MPU-6150 shows about 0.1 deg/s of noise;
 * hand-held "still" is several deg/s, and a bias taken then would turn motion into drift.
 */
public final class GyroCalibrator {
    public static final double DEFAULT_MAX_STD_DEG_PER_S = 0.5;
    public static final double DEFAULT_MAX_DEVIATION_DEG_PER_S = 3.0;

    private final int samplesWanted;
    private final double maxStdDegPerS;
    private final double maxDeviationDegPerS;
    private final double[] rates;
    private int count;
    /** Samples with a NaN or infinite rate on some axis: any one of them refuses the calibration. */
    private int nonFinite;

    public GyroCalibrator(int samplesWanted) {
        this(samplesWanted, DEFAULT_MAX_STD_DEG_PER_S, DEFAULT_MAX_DEVIATION_DEG_PER_S);
    }

    public GyroCalibrator(int samplesWanted, double maxStdDegPerS, double maxDeviationDegPerS) {
        if (samplesWanted < 2) {
            throw new IllegalArgumentException("a calibration needs at least 2 samples, got " + samplesWanted);
        }
        if (!(maxStdDegPerS > 0) || !(maxDeviationDegPerS > 0)) {
            throw new IllegalArgumentException("stillness thresholds must be > 0 deg/s");
        }
        this.samplesWanted = samplesWanted;
        this.maxStdDegPerS = maxStdDegPerS;
        this.maxDeviationDegPerS = maxDeviationDegPerS;
        this.rates = new double[3 * samplesWanted];
    }

    /** Adds one camera-frame sample (deg/s). Returns true once enough samples are in. */
    public boolean add(double xDegPerS, double yDegPerS, double zDegPerS) {
        if (count < samplesWanted) {
            if (!Double.isFinite(xDegPerS) || !Double.isFinite(yDegPerS) || !Double.isFinite(zDegPerS)) {
                nonFinite++;
            }
            rates[3 * count] = xDegPerS;
            rates[3 * count + 1] = yDegPerS;
            rates[3 * count + 2] = zDegPerS;
            count++;
        }
        return isComplete();
    }

    public boolean isComplete() {
        return count >= samplesWanted;
    }

    public int samplesCollected() {
        return count;
    }

    public int samplesWanted() {
        return samplesWanted;
    }

    /** Fraction collected, 0..1, for a progress display. */
    public double progress() {
        return (double) count / samplesWanted;
    }

    /** Evaluates the samples collected so far (at least 2, all finite). */
    public GyroCalibration result() {
        if (count < 2) {
            return new GyroCalibration(false, new double[3], new double[3], 0, count,
                    "calibration needs at least 2 gyro samples, got " + count);
        }
        if (nonFinite > 0) {
            // a mean over a NaN or an infinity is no bias: refuse here, where the samples are seen
            return new GyroCalibration(false, new double[3], new double[3], 0, count, String.format(Locale.ROOT,
                    "calibration refused: %d of %d gyro samples were not finite numbers (NaN or infinite); check the "
                            + "IMU's gyro scale and retry", nonFinite, count));
        }
        double[] mean = new double[3];
        double[] std = new double[3];
        for (int i = 0; i < count; i++) {
            for (int a = 0; a < 3; a++) {
                mean[a] += rates[3 * i + a];
            }
        }
        for (int a = 0; a < 3; a++) {
            mean[a] /= count;
        }
        double maxDev = 0;
        for (int i = 0; i < count; i++) {
            for (int a = 0; a < 3; a++) {
                double d = rates[3 * i + a] - mean[a];
                std[a] += d * d;
                maxDev = Math.max(maxDev, Math.abs(d));
            }
        }
        double worstStd = 0;
        for (int a = 0; a < 3; a++) {
            std[a] = Math.sqrt(std[a] / (count - 1));
            worstStd = Math.max(worstStd, std[a]);
        }
        if (!(worstStd <= maxStdDegPerS) || !(maxDev <= maxDeviationDegPerS)) { // NaN-safe: refuse unless within
            String msg = String.format(Locale.ROOT,
                    "calibration refused: the camera moved during the capture (gyro std %s deg/s, largest "
                            + "deviation %.2f deg/s; limits %.2f std, %.2f deviation). Hold the camera still and retry.",
                    GyroCalibration.describe(std), maxDev, maxStdDegPerS, maxDeviationDegPerS);
            return new GyroCalibration(false, mean, std, maxDev, count, msg);
        }
        String msg = String.format(Locale.ROOT, "gyro bias %s deg/s from %d still samples (std %s deg/s)",
                GyroCalibration.describe(mean), count, GyroCalibration.describe(std));
        return new GyroCalibration(true, mean, std, maxDev, count, msg);
    }
}

package io.github.imusteadicam.sim;

import io.github.imusteadicam.core.imu.ImuBatch;
import java.util.Random;

/**
 * The simulated 6-axis IMU, in camera-frame axes (the matching AxisMapping is {@code IDENTITY}).
 *
 * <p>Sample k is at {@code t0 + round(k * 1e6 / rate)} us. Gyro (deg/s) = w(t_k - delay) + bias + white
 * Gaussian noise. Accelerometer (g) = R(t_k)^T (0, 1, 0) + noise: the gravity vector (the reference
 * frame's "down", y at t = 0 with the camera level) seen in the camera frame. This is gravity itself,
 * not the specific force a real accelerometer reads at rest (which points up); the stabilizer does not
 * use it. Temperature is
 * constant. Samples are produced in order from one seeded stream, so the noise does not depend on how
 * the recording is cut into chunks.
 */
final class ImuSimulator {
    private final CameraMotion motion;
    private final double rateHz;
    private final double[] biasDegPerS;
    private final double gyroNoiseDegPerS;
    private final long delayUs;
    private final double accelNoiseG;
    private final float temperatureC;
    private final long t0Us;
    private final Random random;
    private final double[] w = new double[3];
    private final double[] r = new double[9];
    private long nextIndex;

    ImuSimulator(SimulationConfig config, CameraMotion motion, long seed) {
        this.motion = motion;
        this.rateHz = config.imuRateHz();
        this.biasDegPerS = config.gyroBiasDegPerS();
        this.gyroNoiseDegPerS = config.gyroNoiseDegPerS();
        this.delayUs = config.gyroDelayUs();
        this.accelNoiseG = config.accelNoiseG();
        this.temperatureC = (float) config.temperatureC();
        this.t0Us = config.t0Us();
        this.random = new Random(seed);
    }

    /** Time of sample k, microseconds after t0. */
    private long sampleRelUs(long k) {
        return Math.round(k * 1e6 / rateHz);
    }

    /** Appends all samples with t0 + relUs in [fromRelUs, toRelUs) (call with increasing slices). */
    void fill(ImuBatch out, long fromRelUs, long toRelUs) {
        long rel;
        while ((rel = sampleRelUs(nextIndex)) < toRelUs) {
            if (rel >= fromRelUs) {
                motion.bodyRateRadPerS((rel - delayUs) * 1e-6, w);
                motion.orientation(rel * 1e-6, r);
                double gx = Math.toDegrees(w[0]) + biasDegPerS[0] + gyroNoiseDegPerS * random.nextGaussian();
                double gy = Math.toDegrees(w[1]) + biasDegPerS[1] + gyroNoiseDegPerS * random.nextGaussian();
                double gz = Math.toDegrees(w[2]) + biasDegPerS[2] + gyroNoiseDegPerS * random.nextGaussian();
                // R^T (0, 1, 0) is the middle row of R.
                double ax = r[3] + accelNoiseG * random.nextGaussian();
                double ay = r[4] + accelNoiseG * random.nextGaussian();
                double az = r[5] + accelNoiseG * random.nextGaussian();
                out.add(t0Us + rel, (float) gx, (float) gy, (float) gz, (float) ax, (float) ay, (float) az,
                        temperatureC);
            }
            nextIndex++;
        }
    }
}

package io.github.imusteadicam.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.imusteadicam.core.imu.ImuBatch;
import org.junit.jupiter.api.Test;

/** Gyro and accelerometer samples: timing, bias, noise, delay, and the Fig. 5 shake seen by the gyro. */
class ImuModelTest {
    /** The IMU does not depend on the pixel array, so a tiny camera keeps these runs fast. */
    private static final CameraModel TINY = new CameraModel(8, 6, 324.3, 324.3, 3.5, 2.5);

    private static SimulatedRecording run(SimulationConfig c, CameraMotion motion) {
        SimulationConfig config = c.withCamera(TINY);
        return new SyntheticDavis(config, SimulationPresets.paperFig5Scene(TINY), motion).collect();
    }

    private static float[][] gyro(ImuBatch imu) {
        return new float[][] {imu.gyroXDegPerS, imu.gyroYDegPerS, imu.gyroZDegPerS};
    }

    @Test
    void samplesAreAtOneKilohertzFromT0() {
        SimulatedRecording rec = run(SimulationConfig.DEFAULT.withT0Us(5_000).withDurationUs(100_000), ShakeMotion.paperFig5());
        assertEquals(100, rec.imu.size);
        for (int k = 0; k < rec.imu.size; k++) {
            assertEquals(5_000 + 1000L * k, rec.imu.timestampUs[k]);
            assertEquals(30f, rec.imu.temperatureC[k]);
            double a = Math.sqrt(rec.imu.accelXG[k] * rec.imu.accelXG[k] + rec.imu.accelYG[k] * rec.imu.accelYG[k]
                    + rec.imu.accelZG[k] * rec.imu.accelZG[k]);
            assertEquals(1.0, a, 0.05, "accelerometer magnitude (g)");
        }
    }

    @Test
    void meanGyroErrorIsTheConfiguredBias() {
        double[] bias = {2.0, -0.7, 0.3};
        double sigma = 0.1;
        SimulatedRecording rec = run(SimulationConfig.DEFAULT.withDurationUs(2_000_000)
                .withGyroBiasDegPerS(bias[0], bias[1], bias[2]).withGyroNoiseDegPerS(sigma), ShakeMotion.paperFig5());
        int n = rec.imu.size;
        assertEquals(2000, n);
        float[][] g = gyro(rec.imu);
        for (int axis = 0; axis < 3; axis++) {
            double sum = 0;
            double sumSq = 0;
            for (int k = 0; k < n; k++) {
                double err = g[axis][k] - rec.bodyRateDegPerSAt(rec.imu.timestampUs[k])[axis];
                sum += err;
                sumSq += err * err;
            }
            double mean = sum / n;
            double std = Math.sqrt(sumSq / n - mean * mean);
            assertEquals(bias[axis], mean, 3 * sigma / Math.sqrt(n), "bias on axis " + axis);
            assertEquals(sigma, std, 0.1 * sigma, "noise on axis " + axis);
        }
    }

    @Test
    void gyroDelayShiftsTheSignal() {
        long delayUs = SimulationConfig.MPU6150_GYRO_DELAY_US;
        SimulatedRecording rec = run(SimulationConfig.DEFAULT.withDurationUs(1_000_000).withGyroDelayUs(delayUs)
                .withGyroBiasDegPerS(0, 0, 0).withGyroNoiseDegPerS(0.1), ShakeMotion.paperFig5());
        // Direct comparison: search the lag that best explains the reported pan rate.
        long bestLagUs = -1;
        double bestSq = Double.POSITIVE_INFINITY;
        double zeroLagSq = 0;
        for (long lagUs = 0; lagUs <= 5000; lagUs += 10) {
            double sq = 0;
            for (int k = 0; k < rec.imu.size; k++) {
                double e = rec.imu.gyroYDegPerS[k] - rec.bodyRateDegPerSAt(rec.imu.timestampUs[k] - lagUs)[1];
                sq += e * e;
            }
            if (lagUs == 0) {
                zeroLagSq = sq;
            }
            if (sq < bestSq) {
                bestSq = sq;
                bestLagUs = lagUs;
            }
        }
        assertEquals(delayUs, bestLagUs, 20, "best-fitting lag");
        double rmsAtDelay = Math.sqrt(bestSq / rec.imu.size);
        assertEquals(0.1, rmsAtDelay, 0.02, "residual at the delay is just the white noise");
        assertTrue(Math.sqrt(zeroLagSq / rec.imu.size) > 10 * rmsAtDelay, "no-delay model fits much worse");
    }

    @Test
    void paperFig5ShakePeaksAt200DegPerSAndAbout7Hz() {
        SimulatedRecording rec = run(SimulationPresets.config(TINY, 7, 2_000_000), ShakeMotion.paperFig5());
        int n = rec.imu.size;
        double peak = 0;
        double peakNorm = 0;
        for (int k = 0; k < n; k++) {
            peak = Math.max(peak, Math.abs(rec.imu.gyroYDegPerS[k]));
            double x = rec.imu.gyroXDegPerS[k];
            double y = rec.imu.gyroYDegPerS[k];
            double z = rec.imu.gyroZDegPerS[k];
            peakNorm = Math.max(peakNorm, Math.sqrt(x * x + y * y + z * z));
        }
        assertEquals(200, peak, 10, "peak pan rate (deg/s)");
        assertEquals(200, peakNorm, 10, "peak |w| (deg/s)");
        double bestHz = 0;
        double bestPower = -1;
        for (double f = 1; f <= 20; f += 0.05) {
            double re = 0;
            double im = 0;
            for (int k = 0; k < n; k++) {
                double t = (rec.imu.timestampUs[k] - rec.imu.timestampUs[0]) * 1e-6;
                re += rec.imu.gyroYDegPerS[k] * Math.cos(2 * Math.PI * f * t);
                im += rec.imu.gyroYDegPerS[k] * Math.sin(2 * Math.PI * f * t);
            }
            double p = re * re + im * im;
            if (p > bestPower) {
                bestPower = p;
                bestHz = f;
            }
        }
        assertEquals(7.0, bestHz, 0.2, "dominant frequency of the pan rate");
        System.out.printf("Fig5 shake: peak pan rate %.1f deg/s, peak |w| %.1f deg/s, dominant %.2f Hz%n",
                peak, peakNorm, bestHz);
    }
}

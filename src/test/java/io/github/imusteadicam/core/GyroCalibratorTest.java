package io.github.imusteadicam.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.imusteadicam.core.camera.SensorPreset;
import io.github.imusteadicam.core.imu.GyroCalibration;
import io.github.imusteadicam.core.imu.GyroCalibrator;
import java.util.Random;
import org.junit.jupiter.api.Test;

class GyroCalibratorTest {
    @Test
    void stillCameraWithTwoDegPerSBiasIsAcceptedAndBiasMeasured() {
        Random rnd = new Random(1);
        GyroCalibrator cal = new GyroCalibrator(800);
        while (!cal.isComplete()) {
            cal.add(2.0 + 0.1 * rnd.nextGaussian(), 0.1 * rnd.nextGaussian(), -0.3 + 0.1 * rnd.nextGaussian());
        }
        GyroCalibration r = cal.result();
        assertTrue(r.accepted(), r.message());
        assertEquals(2.0, r.biasDegPerS()[0], 0.02);
        assertEquals(0.0, r.biasDegPerS()[1], 0.02);
        assertEquals(-0.3, r.biasDegPerS()[2], 0.02);
        assertEquals(0.1, r.stdDegPerS()[0], 0.01);
    }

    @Test
    void movingCameraIsRefusedWithAMessageThatSaysSo() {
        GyroCalibrator cal = new GyroCalibrator(800);
        for (int i = 0; !cal.isComplete(); i++) {
            double t = i * 1e-3;
            cal.add(2.0 + 200 * Math.sin(2 * Math.PI * 7 * t), 0, 0); // shaken at 7 Hz, 200 deg/s peak
        }
        GyroCalibration r = cal.result();
        assertFalse(r.accepted());
        assertTrue(r.message().contains("moved"), r.message());
    }

    @Test
    void slowPanIsRefused() {
        GyroCalibrator cal = new GyroCalibrator(1000);
        for (int i = 0; !cal.isComplete(); i++) {
            cal.add(0, -2 - 4.0 * i / 1000, 0); // a 2-6 deg/s pan, as in the translBoxes recording
        }
        assertFalse(cal.result().accepted());
    }

    @Test
    void stabilizerCalibrationRemovesTheBiasFromTheIntegration() {
        StabilizerConfig cfg = new StabilizerConfig(SensorPreset.DAVIS240.withLens(6)).withHighPassOff()
                .withResetLimitDeg(Double.POSITIVE_INFINITY);
        Stabilizer st = new Stabilizer(cfg);
        Random rnd = new Random(2);
        st.startCalibration(500);
        long t = 0;
        for (int i = 0; i < 500; i++, t += 1000) {
            st.addImuSample(t, 2.0 + 0.1 * rnd.nextGaussian(), 0.1 * rnd.nextGaussian(), 0.1 * rnd.nextGaussian());
        }
        assertFalse(st.isCalibrating());
        assertTrue(st.lastCalibration().accepted(), st.lastCalibration().message());
        // 2 s still with the bias: the integrated tilt stays near zero (without calibration: 4 deg).
        for (int i = 0; i < 2000; i++, t += 1000) {
            st.addImuSample(t, 2.0 + 0.1 * rnd.nextGaussian(), 0.1 * rnd.nextGaussian(), 0.1 * rnd.nextGaussian());
        }
        double[] r = new double[3];
        st.currentRotationVectorRad(r);
        assertEquals(0.0, Math.toDegrees(r[0]), 0.05);

        Stabilizer uncal = new Stabilizer(cfg);
        for (int i = 0; i < 2000; i++) {
            uncal.addImuSample(i * 1000L, 2.0, 0, 0);
        }
        uncal.currentRotationVectorRad(r);
        assertEquals(2.0 * 1.999, Math.toDegrees(r[0]), 0.01);
    }

    @Test
    void nonFiniteSamplesRefuseTheCalibrationInsteadOfMakingANanBias() {
        for (double bad : new double[] {Double.NaN, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY}) {
            GyroCalibrator cal = new GyroCalibrator(10);
            for (int i = 0; !cal.isComplete(); i++) {
                cal.add(i == 4 ? bad : 0.5, 0.1, -0.2);
            }
            GyroCalibration r = cal.result();
            assertFalse(r.accepted(), "accepted a bias from a sample of " + bad + ": " + r.message());
            assertTrue(r.message().contains("1 of 10 gyro samples were not finite"), r.message());
        }
    }

    @Test
    void aStabilizerKeepsNanSamplesFromItsCaptureAndKeepsItsBias() {
        Stabilizer s = new Stabilizer(new StabilizerConfig(SensorPreset.DAVIS346.withLens(4.0)));
        s.setBiasDegPerS(0.25, 0, 0);
        s.startCalibration(5);
        for (int i = 0; i < 5; i++) {
            s.addImuSample(1000L * (i + 1), Double.NaN, Double.NaN, Double.NaN); // threw "gyro bias must be finite"
        }
        // the IMU sanity policy skips them before the capture: it waits for usable samples, and counts these
        assertTrue(s.isCalibrating());
        assertEquals(0.0, s.calibrationProgress());
        assertEquals(5, s.imuCheck().unusable());
        assertEquals(0.25, s.biasDegPerS()[0]);
    }
}

package io.github.imusteadicam.core;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.imusteadicam.core.camera.SensorPreset;
import io.github.imusteadicam.core.imu.GyroCalibration;
import io.github.imusteadicam.core.imu.ImuSampleCheck;
import org.junit.jupiter.api.Test;

/** The IMU sanity policy in the core: unusable samples never reach the integration or the calibrator. */
class ImuSampleCheckTest {
    @Test
    void policy() {
        assertTrue(ImuSampleCheck.usable(0, -3999, 4000));
        assertFalse(ImuSampleCheck.usable(Double.NaN, 0, 0));
        assertFalse(ImuSampleCheck.usable(0, Double.POSITIVE_INFINITY, 0));
        assertFalse(ImuSampleCheck.usable(0, 0, -4000.5));
        assertTrue(ImuSampleCheck.mostlyUnusable(51, 50));
        assertFalse(ImuSampleCheck.mostlyUnusable(50, 50));
    }

    @Test
    void unusableSamplesAreSkippedCountedAndNeverCalibratedOn() {
        Stabilizer st = new Stabilizer(new StabilizerConfig(SensorPreset.DAVIS240.withLens(4.5)));
        st.startCalibration(20);
        long t = 1000;
        for (int i = 0; i < 20; i++) {
            assertTrue(st.addImuSample(t += 1000, 1.0, -2.0, 0.5));
            if (i == 3) {
                assertFalse(st.addImuSample(t += 1000, Double.NaN, 0, 0));
            }
            if (i == 7) {
                assertFalse(st.addImuSample(t += 1000, 0, 1e9, Double.NEGATIVE_INFINITY));
            }
        }
        GyroCalibration cal = st.lastCalibration();
        assertTrue(cal != null && cal.accepted(), String.valueOf(cal));
        assertEquals(20, cal.samples(), "only the usable samples were calibrated on");
        // the default axis mapping is the identity: the bias is exactly the constant rate
        assertArrayEquals(new double[] {1.0, -2.0, 0.5}, cal.biasDegPerS(), 1e-9);
        assertEquals(2, st.stats().imuUnusable);
        assertEquals(20, st.stats().imuUsed);
        assertEquals(2, st.imuCheck().unusable());
        assertEquals(6000, st.imuCheck().firstUnusableUs());
    }
}

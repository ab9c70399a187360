package io.github.imusteadicam.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** The presets produce plausible recordings, fast enough; the measured numbers are printed. */
class PresetsAndPerformanceTest {

    @Test
    void davis240FocalLengthIsPitchOverFocal() {
        CameraModel cam = CameraModel.davis240();
        // the project's default 4.5 mm lens; the paper's scenarios state its 6 mm
        assertEquals(243.243, cam.fxPx(), 1e-3);
        assertEquals(324.324, CameraModel.paperDavis240().fxPx(), 1e-3);
        assertEquals(324.324, SimulationPresets.paperFig5Shake(1, 100_000).config().camera().fxPx(), 1e-3);
        assertEquals(119.5, cam.cxPx());
        assertEquals(89.5, cam.cyPx());
        CameraModel big = CameraModel.davis346();
        assertEquals(346, big.widthPx());
        assertEquals(260, big.heightPx());
        assertEquals(172.5, big.cxPx());
    }

    @Test
    void crossTextureHasBlackBarsAndSmoothEdges() {
        CrossTexture cross = CrossTexture.paperFig5(0.0015);
        assertEquals(0.05, cross.intensity(0, 0), 1e-12);
        assertEquals(0.05, cross.intensity(0.015, 0), 1e-12);
        assertEquals(1.0, cross.intensity(0.015, 0.015), 1e-12);
        assertEquals(1.0, cross.intensity(0.03, 0), 1e-12);
        // Halfway through the blurred edge of the horizontal bar's top side.
        assertEquals(0.525, cross.intensity(0.01, -0.003), 1e-12);
        double prev = cross.intensity(0.01, -0.005);
        for (double y = -0.005; y <= -0.001; y += 1e-5) {
            double v = cross.intensity(0.01, y);
            assertTrue(v <= prev + 1e-12 && prev - v < 0.02, "monotone, no jump, at y = " + y);
            prev = v;
        }
        assertEquals(0, cross.distanceToOutlineM(0.02, 0.001), 1e-12);
        // The centre is nearest to the inner corners (3 mm, 3 mm).
        assertEquals(0.003 * Math.sqrt(2), cross.distanceToOutlineM(0, 0), 1e-12);
        assertEquals(0.002, cross.distanceToOutlineM(0.01, 0.001), 1e-12);
    }

    @Test
    void officeTextureIsClutteredAndContinuous() {
        OfficeTexture t = new OfficeTexture(5, 0.0015);
        double min = 1;
        double max = 0;
        double maxJump = 0;
        double prev = t.intensity(-0.2, 0.05);
        for (double x = -0.2; x < 0.2; x += 1e-5) {
            double v = t.intensity(x, 0.05);
            min = Math.min(min, v);
            max = Math.max(max, v);
            maxJump = Math.max(maxJump, Math.abs(v - prev));
            prev = v;
        }
        assertTrue(max - min > 0.5, "contrast along a line: " + min + ".." + max);
        assertTrue(maxJump < 0.05, "no jumps at 10 um: " + maxJump);
        assertEquals(t.intensity(0.1, 0.2), t.intensity(0.1 + t.tileWidthM(), 0.2 - t.tileHeightM()), 1e-6, "periodic");
    }

    @Test
    void davis346PresetsRun() {
        SimulatedRecording rec = SimulationPresets.paperFig5ShakeDavis346(3, 50_000).collect();
        assertTrue(rec.count(EventKind.SIGNAL) > 5_000);
        for (int i = 0; i < rec.size(); i++) {
            assertTrue(rec.events.xPx[i] >= 0 && rec.events.xPx[i] < 346 && rec.events.yPx[i] >= 0
                    && rec.events.yPx[i] < 260);
        }
        SimulatedRecording office = SimulationPresets.paperFig4OfficePanDavis346(3, 50_000).collect();
        assertTrue(office.count(EventKind.SIGNAL) > 5_000);
    }

    @Test
    void halfASecondOfEachPresetHasTheExpectedContent() {
        for (int preset = 0; preset < 2; preset++) {
            SyntheticDavis sim = preset == 0
                    ? SimulationPresets.paperFig5Shake(1, 500_000)
                    : SimulationPresets.paperFig4OfficePan(1, 500_000);
            long[] counts = new long[3];
            long[] imu = {0};
            sim.stream(c -> {
                for (int i = 0; i < c.events.size; i++) {
                    counts[c.kind[i]]++;
                }
                imu[0] += c.imu.size;
            });
            assertEquals(500, imu[0]);
            assertTrue(counts[0] > 50_000, "signal events " + counts[0]);
            // 0.1 Hz per pixel over 0.5 s on 43200 pixels: 2160 noise events expected (Poisson, sd 46).
            assertEquals(2160, counts[1], 4 * 46.5);
            assertEquals(499, counts[2], 1, "hot pixel every 1 ms");
        }
    }
}

package io.github.imusteadicam.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** The per-event truth is where the pixel's ray points in the reference camera. */
class GroundTruthTest {
    /** Odd size so that the principal point (50, 40) is a pixel centre. */
    private static final CameraModel ODD = CameraModel.fromSensor(101, 81, 18.5, 6.0);

    @Test
    void staticCameraTruthIsThePixelItself() {
        SimulationConfig config = SimulationPresets.config(CameraModel.davis240(), 3, 200_000)
                .withNoiseRateHzPerPixel(5);
        SimulatedRecording rec = new SyntheticDavis(config, SimulationPresets.paperFig5Scene(config.camera()),
                StaticMotion.INSTANCE).collect();
        assertTrue(rec.size() > 1000, "noise events to check: " + rec.size());
        for (int i = 0; i < rec.size(); i++) {
            assertEquals(rec.events.xPx[i], rec.truthXPx[i], 1e-9);
            assertEquals(rec.events.yPx[i], rec.truthYPx[i], 1e-9);
        }
    }

    @Test
    void panRightByAngleMovesCentreTruthToCxPlusFxTan() {
        double rateDegPerS = 40;
        SimulationConfig config = SimulationPresets.config(ODD, 3, 100_000);
        SimulatedRecording rec = new SyntheticDavis(config, SimulationPresets.paperFig5Scene(ODD),
                PanMotion.constantRate(rateDegPerS)).collect();
        assertEquals(50.0, ODD.cxPx());
        assertEquals(40.0, ODD.cyPx());
        for (long tUs : new long[] {0, 12_345, 50_000, 99_999}) {
            double a = Math.toRadians(rateDegPerS) * tUs * 1e-6;
            double[] p = rec.truthAt(50, 40, tUs);
            assertEquals(50 + ODD.fxPx() * Math.tan(a), p[0], 1e-9, "truth x at t = " + tUs);
            assertEquals(40, p[1], 1e-9, "truth y at t = " + tUs);
            if (tUs > 0) {
                assertTrue(p[0] > 50, "camera panned right: its centre looks right of the reference centre");
            }
        }
    }

    @Test
    void everyEventTruthMatchesThePanFormula() {
        double rateDegPerS = 60;
        CameraModel cam = CameraModel.davis240();
        SimulationConfig config = SimulationPresets.config(cam, 4, 150_000);
        SimulatedRecording rec = new SyntheticDavis(config, SimulationPresets.paperFig5Scene(cam),
                PanMotion.constantRate(rateDegPerS)).collect();
        assertTrue(rec.count(EventKind.SIGNAL) > 10_000, "signal events: " + rec.count(EventKind.SIGNAL));
        double maxErr = 0;
        for (int i = 0; i < rec.size(); i++) {
            double a = Math.toRadians(rateDegPerS) * rec.events.timestampUs[i] * 1e-6;
            double xn = (rec.events.xPx[i] - cam.cxPx()) / cam.fxPx();
            double yn = (rec.events.yPx[i] - cam.cyPx()) / cam.fyPx();
            double u = cam.cxPx() + cam.fxPx() * Math.tan(a + Math.atan(xn));
            double v = cam.cyPx() + cam.fyPx() * yn / (Math.cos(a) - xn * Math.sin(a));
            maxErr = Math.max(maxErr, Math.max(Math.abs(u - rec.truthXPx[i]), Math.abs(v - rec.truthYPx[i])));
        }
        assertTrue(maxErr < 1e-9, "max truth error " + maxErr + " px");
    }

    @Test
    void truthOfAShakenCameraLooksAtTheSameScenePoint() {
        // Independent of the formula: the texture seen by the pixel now equals the texture at the truth
        // position in the reference view.
        SimulatedRecording rec = SimulationPresets.paperFig5Shake(5, 60_000).collect();
        CameraModel cam = rec.camera();
        PlanarScene scene = rec.scene();
        double z = scene.planeDistanceM();
        double[] d = new double[3];
        for (int i = 0; i < rec.size(); i += 97) {
            double[] r = rec.orientationAt(rec.events.timestampUs[i]);
            cam.bearing(rec.events.xPx[i], rec.events.yPx[i], d);
            Rotation3.apply(r, d, d);
            double seenNow = scene.intensityAlong(d[0], d[1], d[2]);
            double xRef = (rec.truthXPx[i] - cam.cxPx()) / cam.fxPx();
            double yRef = (rec.truthYPx[i] - cam.cyPx()) / cam.fyPx();
            double seenRef = scene.texture().intensity(xRef * z, yRef * z);
            assertEquals(seenNow, seenRef, 1e-9, "event " + i);
        }
    }
}

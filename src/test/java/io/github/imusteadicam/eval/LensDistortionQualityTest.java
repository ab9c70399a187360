package io.github.imusteadicam.eval;

import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.imusteadicam.core.EventBatch;
import io.github.imusteadicam.core.Stabilizer;
import io.github.imusteadicam.core.StabilizerConfig;
import io.github.imusteadicam.core.camera.LensDistortion;
import io.github.imusteadicam.core.imu.ImuBatch;
import io.github.imusteadicam.sim.CameraModel;
import io.github.imusteadicam.sim.SimulatedRecording;
import io.github.imusteadicam.sim.SimulationPresets;
import io.github.imusteadicam.sim.SyntheticDavis;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * A DAVIS346 behind the DV fixture's lens (k1 = -0.35), simulated through the simulator's own lens model,
 * panning over the office scene: near the array's corners, stabilizing with the lens model must bring
 * the events to within half a pixel of the truth, where the pinhole model leaves several pixels.
 */
class LensDistortionQualityTest {
    /** The DV fixture's camera (calibration_fixture.json). */
    private static final double K1 = -0.35;
    private static final double K2 = 0.12;
    private static final double P1 = 0.0005;
    private static final double P2 = -0.0003;
    /** Events within this many pixels of a corner (in x and in y) count as "at the corner". */
    private static final int CORNER_PX = 40;

    private static SimulatedRecording rec;

    @BeforeAll
    static void simulate() {
        CameraModel cam = new CameraModel(346, 260, 243.1, 243.4, 173.2, 129.8).withRadialTangential(K1, K2, P1, P2, 0);
        rec = new SyntheticDavis(SimulationPresets.config(cam, 11, 400_000).noiseless(),
                SimulationPresets.paperFig4Scene(cam, 11), SimulationPresets.paperFig4Motion(400_000)).collect();
    }

    /** Mean residual (px, sub-pixel output against the truth) of the events near the four corners. */
    private static double cornerResidualPx(LensDistortion lens) {
        CameraModel m = rec.camera();
        StabilizerConfig cfg = new StabilizerConfig(SimulatedEvaluation.geometryOf(m)).withHighPassOff()
                .withResetLimitDeg(Double.POSITIVE_INFINITY).withLensDistortion(lens);
        Stabilizer st = new Stabilizer(cfg);
        ImuBatch imu = rec.imu;
        st.addImu(imu);
        EventBatch ev = rec.events;
        float[] sx = new float[ev.size];
        float[] sy = new float[ev.size];
        st.warpSubPixel(ev, sx, sy);
        double sum = 0;
        int n = 0;
        for (int i = 0; i < ev.size; i++) {
            int x = ev.xPx[i];
            int y = ev.yPx[i];
            boolean corner = (x < CORNER_PX || x >= m.widthPx() - CORNER_PX) && (y < CORNER_PX || y >= m.heightPx() - CORNER_PX);
            if (!corner || Double.isNaN(rec.truthXPx[i]) || Float.isNaN(sx[i])) {
                continue;
            }
            sum += Math.hypot(sx[i] - rec.truthXPx[i], sy[i] - rec.truthYPx[i]);
            n++;
        }
        assertTrue(n > 1000, "events at the corners: " + n);
        return sum / n;
    }

    @Test
    void theLensModelBringsTheCornersWithinHalfAPixelWhereThePinholeLeavesSeveral() {
        double pinhole = cornerResidualPx(LensDistortion.NONE);
        double lens = cornerResidualPx(new LensDistortion(K1, K2, P1, P2, 0));
        System.out.printf("corner residual: pinhole %.3f px, lens model %.3f px%n", pinhole, lens);
        assertTrue(lens <= 0.5, "with the lens model: " + lens + " px");
        assertTrue(pinhole >= 3, "the pinhole model: " + pinhole + " px");
    }
}

package io.github.imusteadicam.core;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.github.imusteadicam.core.imu.AxisMapping;
import org.junit.jupiter.api.Test;

class AxisMappingTest {
    private static double[] map(AxisMapping m, double x, double y, double z) {
        double[] out = new double[3];
        m.toCamera(x, y, z, out);
        return out;
    }

    @Test
    void davisRawWordsFlipXAndZ() {
        // Verified on DAVIS240C data: w_cam = (-gx, +gy, -gz).
        assertArrayEquals(new double[] {-1, 2, -3}, map(AxisMapping.DAVIS_RAW, 1, 2, 3), 0);
    }

    @Test
    void jaerGettersAreAlreadyCameraMotion() {
        // tilt, pan (yaw), roll as jAER reports them: tilt up, pan right, roll clockwise are positive.
        assertArrayEquals(new double[] {1, 2, 3}, map(AxisMapping.JAER_IMUSAMPLE, 1, 2, 3), 0);
    }

    @Test
    void dvGyroscopeIsTheChipsAxesLikeTheRawWords() {
        assertArrayEquals(new double[] {-1, 2, -3}, map(AxisMapping.DV_AEDAT4, 1, 2, 3), 0);
    }

    @Test
    void customPermutationAndSigns() {
        AxisMapping swap = AxisMapping.of("swap", new int[] {1, 0, 2}, new int[] {-1, 1, 1});
        assertArrayEquals(new double[] {-2, 1, 3}, map(swap, 1, 2, 3), 0);
        assertThrows(IllegalArgumentException.class, () -> AxisMapping.of("bad", new int[] {0, 0, 2}, new int[] {1, 1, 1}));
        assertThrows(IllegalArgumentException.class, () -> AxisMapping.of("bad", new int[] {0, 1, 2}, new int[] {1, 2, 1}));
    }

    @Test
    void presetsAreFoundByName() {
        assertArrayEquals(new double[] {-1, 2, -3}, map(AxisMapping.preset("davis_raw"), 1, 2, 3), 0);
        assertThrows(IllegalArgumentException.class, () -> AxisMapping.preset("nope"));
    }
}

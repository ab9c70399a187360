package io.github.imusteadicam.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.github.imusteadicam.core.camera.CameraGeometry;
import io.github.imusteadicam.core.camera.SensorPreset;
import org.junit.jupiter.api.Test;

class CameraGeometryTest {
    @Test
    void paperGainOfDavis240WithSixMillimetreLensIs324PxPerRad() {
        CameraGeometry cam = SensorPreset.DAVIS240.withLens(6.0);
        assertEquals(324.3, cam.paperGainXPxPerRad(), 0.05);
        // The paper's "k = 5.66" is pixels per degree.
        assertEquals(5.66, cam.paperGainXPxPerRad() * Math.PI / 180, 0.005);
        assertEquals(6.0 / 0.0185, cam.fxPx(), 1e-9);
    }

    @Test
    void principalPointDefaultsToArrayCentre() {
        CameraGeometry cam = SensorPreset.DAVIS346.withLens(4.5);
        assertEquals(172.5, cam.cxPx(), 0);
        assertEquals(129.5, cam.cyPx(), 0);
        CameraGeometry moved = cam.withPrincipalPoint(170.0, 131.0).withFocalLengths(250, 251);
        assertEquals(170.0, moved.cxPx(), 0);
        assertEquals(251.0, moved.fyPx(), 0);
    }

    @Test
    void presetsHaveTheDocumentedArrays() {
        assertEquals(640, SensorPreset.DVXPLORER.widthPx);
        assertEquals(9.0, SensorPreset.DVXPLORER.pixelPitchUm, 0);
        assertEquals(128, SensorPreset.DVS128.heightPx);
        assertEquals(40.0, SensorPreset.DVS128.pixelPitchUm, 0);
        assertEquals(SensorPreset.DAVIS240, SensorPreset.forSize(240, 180));
    }

    @Test
    void badGeometryIsRefusedWithTheValueInTheMessage() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> CameraGeometry.fromLens(240, 180, 18.5, -2));
        assertEquals(true, e.getMessage().contains("-2"));
        assertThrows(IllegalArgumentException.class, () -> new CameraGeometry(0, 10, 100, 100, 0, 0));
    }
}

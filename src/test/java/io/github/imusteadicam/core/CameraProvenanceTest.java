package io.github.imusteadicam.core;

import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.imusteadicam.core.camera.CameraProvenance;
import io.github.imusteadicam.core.camera.CameraProvenance.Parameter;
import io.github.imusteadicam.core.camera.ParameterSource;
import java.util.List;
import org.junit.jupiter.api.Test;

/** One record of where each parameter came from: what the summaries show and what the headers say agree. */
class CameraProvenanceTest {
    @Test
    void sourcesAndDetailsAreKeptPerParameterAndCopiesStayApart() {
        CameraProvenance d = CameraProvenance.defaults();
        for (Parameter p : Parameter.values()) {
            assertEquals(ParameterSource.DEFAULT, d.sourceOf(p), p.name());
            assertEquals("default", d.said(p), p.name());
        }
        CameraProvenance u = d.with(Parameter.FOCAL_LENGTH, ParameterSource.USER, "--fx/--fy")
                .with(Parameter.GYRO_BIAS, ParameterSource.CALIBRATION_FILE, "cal.json").withHints(List.of("lens = 6"));
        assertEquals(ParameterSource.USER, u.focal());
        assertEquals("user setting: --fx/--fy", u.said(Parameter.FOCAL_LENGTH));
        assertEquals(ParameterSource.CALIBRATION_FILE, u.bias());
        assertEquals("calibration file: cal.json", u.said(Parameter.GYRO_BIAS));
        assertEquals(ParameterSource.DEFAULT, u.centre());
        assertEquals(List.of("lens = 6"), u.hints());
        assertEquals(ParameterSource.DEFAULT, d.focal(), "with() leaves the original as it was");
        assertEquals("estimated", u.with(Parameter.GYRO_BIAS, ParameterSource.ESTIMATED, null).said(Parameter.GYRO_BIAS),
                "a null detail drops the old one");
        CameraProvenance four = new CameraProvenance(ParameterSource.USER, ParameterSource.DEFAULT, ParameterSource.ESTIMATED, List.of());
        assertEquals(ParameterSource.USER, four.focal());
        assertEquals(ParameterSource.ESTIMATED, four.bias());
        assertEquals(ParameterSource.DEFAULT, four.sourceOf(Parameter.AXES));
    }
}

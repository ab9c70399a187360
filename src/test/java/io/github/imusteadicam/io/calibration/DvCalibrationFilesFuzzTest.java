package io.github.imusteadicam.io.calibration;

import com.code_intelligence.jazzer.junit.FuzzTest;

/**
 * Fuzz targets: any bytes as a DV calibration file (docs/fuzzing.md), seeded with the JSON and the XML
 * fixture respectively. Only a {@link CalibrationFileException} (file, field, reason) is an accepted
 * refusal; any other throwable is a finding. Seeds and regressions: DvCalibrationFilesFuzzTestInputs.
 */
public class DvCalibrationFilesFuzzTest {
    @FuzzTest(maxDuration = "15s")
    void json(byte[] file) {
        parse(file);
    }

    @FuzzTest(maxDuration = "15s")
    void xml(byte[] file) {
        parse(file);
    }

    /** Parses {@code file}; any outcome but a parsed file or a {@link CalibrationFileException} throws. */
    public static void parse(byte[] file) {
        try {
            DvCalibrationFile parsed = DvCalibrationFiles.parse(file, "fuzz");
            if (parsed == null) {
                throw new AssertionError("a calibration file that parsed has no content");
            }
        } catch (CalibrationFileException expected) {
            // refused with its field and reason: the outcome wanted
        }
    }
}

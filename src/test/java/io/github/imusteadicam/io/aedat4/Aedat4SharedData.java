package io.github.imusteadicam.io.aedat4;

import io.github.imusteadicam.TestData;
import java.nio.file.Path;

/** The AEDAT-4 recordings the io tests read (found by {@link TestData}). */
final class Aedat4SharedData {
    static final String AESTREAM = TestData.AESTREAM;
    static final String AEDAT_PYPI = TestData.AEDAT_PYPI;
    static final String TONIC = TestData.TONIC;
    static final String DV_FIXTURE = TestData.DV_FIXTURE;

    private Aedat4SharedData() {}

    static Path file(String relative) {
        return TestData.file(relative);
    }
}

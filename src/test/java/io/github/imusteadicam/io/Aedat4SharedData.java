package io.github.imusteadicam.io;

import static org.junit.jupiter.api.Assertions.fail;

import java.nio.file.Files;
import java.nio.file.Path;

/** The read-only recordings in ../shared/data beside the project; a missing file fails the test. */
final class Aedat4SharedData {
    static final String AESTREAM = "davis346-aestream/davis.aedat4";
    static final String AEDAT_PYPI = "davis346-aedat-pypi/test_data.aedat4";
    static final String TONIC = "dvxplorer-tonic/sample.aedat4";
    static final String DV_FIXTURE = "dv-processing-fixtures/events_imu_fixture.aedat4";

    private Aedat4SharedData() {}

    static Path file(String relative) {
        Path p = Path.of(System.getProperty("user.dir")).resolve("../shared/data").resolve(relative).normalize();
        if (!Files.isRegularFile(p)) {
            fail("shared test recording missing: " + p + " (expected the shared/ folder beside the project"
                    + " checkout, see shared/data/README.md); this test does not skip");
        }
        return p;
    }
}

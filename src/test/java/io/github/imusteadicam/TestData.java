package io.github.imusteadicam;

import static org.junit.jupiter.api.Assertions.fail;

import java.net.URISyntaxException;
import java.net.URL;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import org.junit.jupiter.api.Assumptions;

/**
 * Finds the real recordings for every test. Looks in {@code -Dsteadicam.data=DIR} when given, then in
 * the copies bundled under src/test/resources/data (the recordings whose licence allows it), then in
 * {@code ../shared/data} beside the project. A recording found nowhere skips the test with one line that
 * names it and its origin, or fails it when the data is required ({@code CI=true} or
 * {@code -Dsteadicam.requireData}).
 */
public final class TestData {
    public static final String TRANSL_BOXES = "davis240c-translBoxes/IMU_translBoxes.aedat";
    public static final String AESTREAM = "davis346-aestream/davis.aedat4";
    public static final String AEDAT_PYPI = "davis346-aedat-pypi/test_data.aedat4";
    public static final String TONIC = "dvxplorer-tonic/sample.aedat4";
    public static final String DV_FIXTURE = "dv-processing-fixtures/events_imu_fixture.aedat4";

    private static final Set<String> REPORTED = ConcurrentHashMap.newKeySet();

    private TestData() {}

    /** The recording at {@code relative} (a path under the data folder); skips or fails the test when it is missing. */
    public static Path file(String relative) {
        Optional<Path> p = find(relative);
        if (p.isPresent()) {
            return p.get();
        }
        String line = relative + " is missing (" + origin(relative) + "); looked in " + searched()
                + ". Put the shared data folder at ../shared/data or pass -Dsteadicam.data=DIR";
        if (required()) {
            fail("test data required (CI=true or -Dsteadicam.requireData): " + line);
        }
        if (REPORTED.add(relative)) {
            System.err.println("[skip] " + line);
        }
        Assumptions.abort("skipped: " + line);
        throw new AssertionError("unreachable");
    }

    /** The recording at {@code relative}, if any of the data folders has it (for tools that are not tests). */
    public static Optional<Path> find(String relative) {
        for (Path dir : folders()) {
            Path p = dir.resolve(relative).normalize();
            if (Files.isRegularFile(p)) {
                return Optional.of(p);
            }
        }
        return Optional.empty();
    }

    /** True when a missing recording must fail the build: on CI, or with -Dsteadicam.requireData. */
    public static boolean required() {
        String prop = System.getProperty("steadicam.requireData");
        if (prop != null) {
            return !prop.equalsIgnoreCase("false");
        }
        return "true".equalsIgnoreCase(System.getenv("CI"));
    }

    /** Where a recording comes from, in a few words (the PROVENANCE.txt beside it says it in full). */
    public static String origin(String relative) {
        String folder = relative.contains("/") ? relative.substring(0, relative.indexOf('/')) : relative;
        return switch (folder) {
            case "davis240c-translBoxes" -> "DAVIS240C recording from GitHub believeinlain/PyAedatTools, "
                    + "example_data/IMU_translBoxes.aedat; no licence stated, so it is not bundled";
            case "dvxplorer-tonic" -> "DVXplorer recording from GitHub neuromorphs/tonic, test/test_data/sample.aedat4; "
                    + "GPL-3.0, so it is read in place and never copied";
            case "davis346-aestream" -> "GitHub aestream/aestream, example/davis.aedat4, MIT; bundled in src/test/resources/data";
            case "davis346-aedat-pypi" -> "PyPI aedat 2.3.0 sdist, tests/data/test_data.aedat4, MIT; bundled in src/test/resources/data";
            case "dv-processing-fixtures" -> "written for this project with dv-processing 2.0.4; bundled in src/test/resources/data";
            case "hostile" -> "hostile reproducers of the shared data folder (../shared/data/hostile/README.md); not bundled";
            default -> "see ../shared/data/README.md";
        };
    }

    static List<Path> folders() {
        List<Path> dirs = new ArrayList<>();
        Path cwd = Path.of(System.getProperty("user.dir"));
        String override = System.getProperty("steadicam.data");
        if (override != null && !override.isBlank()) {
            dirs.add(cwd.resolve(override));
        }
        bundled().ifPresent(dirs::add);
        dirs.add(cwd.resolve("src/test/resources/data"));
        dirs.add(cwd.resolve("../shared/data"));
        return dirs;
    }

    private static Optional<Path> bundled() {
        URL u = TestData.class.getResource("/data/README.md");
        if (u == null || !"file".equals(u.getProtocol())) {
            return Optional.empty();
        }
        try {
            return Optional.of(Path.of(u.toURI()).getParent());
        } catch (URISyntaxException e) {
            return Optional.empty();
        }
    }

    private static String searched() {
        return String.join(", ", folders().stream().map(d -> d.normalize().toString()).distinct().toList());
    }
}

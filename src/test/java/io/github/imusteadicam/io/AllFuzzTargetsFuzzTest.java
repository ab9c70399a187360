package io.github.imusteadicam.io;

import com.code_intelligence.jazzer.junit.FuzzTest;
import io.github.imusteadicam.io.calibration.DvCalibrationFilesFuzzTest;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.URISyntaxException;
import java.net.URL;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.atomic.AtomicLongArray;
import java.util.stream.Stream;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * Every fuzz target behind one, for the short fuzz of {@code mvn verify} (docs/fuzzing.md): Jazzer fuzzes
 * one target per JVM, and starting a JVM with Jazzer's agent costs more than the whole fuzz budget on a
 * loaded machine. The first byte of an input picks the target ({@link #TARGETS}), the rest is that
 * target's input; the seeds are every target's seed and regression inputs with their target's byte in
 * front. A finding is written into AllFuzzTargetsFuzzTestInputs/anyTarget/ and replayed by every test run.
 */
class AllFuzzTargetsFuzzTest {
    interface Target {
        void run(byte[] input) throws IOException;
    }

    private static final Aedat4PacketsFuzzTest PACKETS = new Aedat4PacketsFuzzTest();

    /** The targets in the order of their selector byte, with the folder of their own inputs. */
    static final List<Object[]> TARGETS = List.of(
            new Object[] {"Aedat2ReaderFuzzTestInputs/read", (Target) b -> new Aedat2ReaderFuzzTest().read(b)},
            new Object[] {"Aedat3ReaderFuzzTestInputs/read", (Target) b -> new Aedat3ReaderFuzzTest().read(b)},
            new Object[] {"Aedat4ReaderFuzzTestInputs/read", (Target) b -> new Aedat4ReaderFuzzTest().read(b)},
            new Object[] {"Aedat4PacketsFuzzTestInputs/flatBuffers", (Target) PACKETS::flatBuffers},
            new Object[] {"Aedat4PacketsFuzzTestInputs/lz4", (Target) PACKETS::lz4},
            new Object[] {"Aedat4PacketsFuzzTestInputs/zstd", (Target) PACKETS::zstd},
            new Object[] {"calibration/DvCalibrationFilesFuzzTestInputs/json", (Target) DvCalibrationFilesFuzzTest::parse},
            new Object[] {"calibration/DvCalibrationFilesFuzzTestInputs/xml", (Target) DvCalibrationFilesFuzzTest::parse});

    private static final AtomicLongArray RUNS = new AtomicLongArray(TARGETS.size());

    @MethodSource("seeds")
    @FuzzTest(maxDuration = "40s")
    void anyTarget(byte[] input) throws IOException {
        if (input.length == 0) {
            return;
        }
        int t = (input[0] & 0xff) % TARGETS.size();
        RUNS.incrementAndGet(t);
        ((Target) TARGETS.get(t)[1]).run(Arrays.copyOfRange(input, 1, input.length));
    }

    /** How many inputs each target got, so that the build log shows every target was fuzzed. */
    @AfterAll
    static void report() {
        StringBuilder sb = new StringBuilder("inputs per fuzz target:");
        for (int t = 0; t < TARGETS.size(); t++) {
            sb.append(' ').append(TARGETS.get(t)[0]).append(' ').append(RUNS.get(t)).append(t + 1 < TARGETS.size() ? "," : "");
        }
        System.out.println(sb);
    }

    /** Every target's seed and regression inputs, each with its target's selector byte in front. */
    static Stream<byte[]> seeds() {
        List<byte[]> out = new ArrayList<>();
        for (int t = 0; t < TARGETS.size(); t++) {
            URL dir = AllFuzzTargetsFuzzTest.class.getResource((String) TARGETS.get(t)[0]);
            if (dir == null) {
                throw new IllegalStateException("no fuzz inputs folder " + TARGETS.get(t)[0]);
            }
            try (Stream<Path> files = Files.list(Path.of(dir.toURI()))) {
                for (Path f : files.sorted().toList()) {
                    byte[] body = Files.readAllBytes(f);
                    byte[] seed = new byte[body.length + 1];
                    seed[0] = (byte) t;
                    System.arraycopy(body, 0, seed, 1, body.length);
                    out.add(seed);
                }
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            } catch (URISyntaxException e) {
                throw new IllegalStateException(e);
            }
        }
        return out.stream();
    }
}

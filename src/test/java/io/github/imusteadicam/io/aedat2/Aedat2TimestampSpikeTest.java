package io.github.imusteadicam.io.aedat2;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.imusteadicam.io.ReaderOptions;
import io.github.imusteadicam.io.RecordingContents;
import io.github.imusteadicam.io.TestFiles;
import io.github.imusteadicam.io.TimestampOrderException;
import java.io.RandomAccessFile;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * One stray 0xFFFFFFFF timestamp in a real recording (translBoxes, record 98304) is an isolated spike,
 * not a 32-bit wrap: an error at its offset by default, one clamped record with a lenient read.
 */
class Aedat2TimestampSpikeTest {
    /** Record 98304 of translBoxes starts here (its timestamp is bytes 961704-961707). */
    static final long SPIKE_RECORD = 961_700;

    @TempDir
    Path tmp;

    /** A copy of translBoxes in {@code dir} with record 98304's timestamp set to 0xFFFFFFFF. */
    static Path spiked(Path dir) throws Exception {
        Path f = dir.resolve("translBoxes-spike.aedat");
        Files.copy(TestFiles.translBoxes(), f);
        try (RandomAccessFile raf = new RandomAccessFile(f.toFile(), "rw")) {
            raf.seek(SPIKE_RECORD + 4);
            raf.writeInt(0xFFFFFFFF);
        }
        return f;
    }

    @Test
    void spikeIsAnErrorAtItsOffset() throws Exception {
        Path f = spiked(tmp);
        RecordingContents before = new RecordingContents();
        try (Aedat2Reader r = Aedat2Reader.open(f)) {
            TimestampOrderException e = assertThrows(TimestampOrderException.class, () -> RecordingContents.readAll(r, before));
            assertEquals(SPIKE_RECORD, e.byteOffset(), e.getMessage());
            assertTrue(e.getMessage().contains("4294967295") && e.getMessage().contains("isolated spike"), e.getMessage());
            assertEquals(0, r.timestampWraps(), "not taken as a wrap");
        }
        for (long t : before.eventTs) {
            assertTrue(t < 3_000_000_000L, "nothing shifted by 2^32 before the error: " + t);
        }
    }

    @Test
    void lenientReadClampsTheOneRecord() throws Exception {
        RecordingContents original;
        try (Aedat2Reader r = Aedat2Reader.open(TestFiles.translBoxes())) {
            original = RecordingContents.readAll(r);
        }
        Path f = spiked(tmp);
        try (Aedat2Reader r = Aedat2Reader.open(f, ReaderOptions.of(true, false))) {
            RecordingContents got = RecordingContents.readAll(r);
            assertEquals(0, r.timestampWraps());
            assertEquals(1, r.nonMonotonicTimestamps());
            assertEquals(1, r.timestampSpikes());
            assertEquals(SPIKE_RECORD, r.firstTimestampRepairOffset());
            assertTrue(r.notes().stream().anyMatch(n -> n.startsWith("1 timestamp(s) repaired") && n.contains("961,700")),
                    r.notes().toString());
            assertEquals(original.events, got.events);
            assertEquals(original.imuSamples, got.imuSamples);
            assertArrayEquals(original.imuTs, got.imuTs);
            int differing = 0;
            for (int i = 0; i < got.events; i++) {
                if (got.eventTs[i] != original.eventTs[i]) {
                    differing++;
                    // clamped to the previous record's time (an event's or an IMU word's): between its neighbours
                    assertTrue(got.eventTs[i] >= original.eventTs[i - 1] && got.eventTs[i] <= original.eventTs[i],
                            got.eventTs[i] + " not within " + original.eventTs[i - 1] + ".." + original.eventTs[i]);
                }
            }
            assertTrue(differing <= 1, differing + " events changed");
            assertEquals(original.eventTs[original.events - 1], got.eventTs[got.events - 1], "the end is not shifted by 2^32");
        }
    }
}

package io.github.imusteadicam.io;

import static org.junit.jupiter.api.Assertions.assertDoesNotThrow;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.imusteadicam.io.aedat2.Aedat2Reader;
import io.github.imusteadicam.io.aedat3.Aedat3Reader;
import io.github.imusteadicam.io.aedat4.Aedat4Compression;
import io.github.imusteadicam.io.aedat4.Aedat4Reader;
import java.io.InputStream;
import java.lang.management.ManagementFactory;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import org.junit.jupiter.api.Test;

/** What the fuzz campaign found (docs/fuzzing.md), checked on the inputs it found them with. */
class FuzzFindingsTest {
    private static byte[] input(String cls, String name) throws Exception {
        return input(cls, "read", name);
    }

    private static byte[] input(String cls, String method, String name) throws Exception {
        try (InputStream in = FuzzFindingsTest.class.getResourceAsStream(cls + "Inputs/" + method + "/" + name)) {
            return in.readAllBytes();
        }
    }

    @Test
    void aHeaderScaleOfSixtyDigitsIsNoNumberFormatException() throws Exception {
        byte[] file = input("Aedat2ReaderFuzzTest", "regression-07432ee53464");
        assertDoesNotThrow(() -> FuzzReading.readAll(file, Aedat2Reader::open)); // threw NumberFormatException
    }

    @Test
    void aRecordClaimingMoreThanTheFileHoldsAllocatesNoMoreThanTheFile() throws Exception {
        byte[] file = input("Aedat3ReaderFuzzTest", "regression-296c2d426ac7");
        com.sun.management.ThreadMXBean mx = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        FuzzReading.readAll(file, Aedat3Reader::open); // warm up class loading
        long before = mx.getCurrentThreadAllocatedBytes();
        FuzzReading.readAll(file, Aedat3Reader::open);
        long allocated = mx.getCurrentThreadAllocatedBytes() - before;
        // it allocated the record's claimed size (out of memory in a 256 MB heap)
        assertTrue(allocated < 16 << 20, "reading a " + file.length + "-byte file allocated " + allocated + " bytes");
    }

    @Test
    void aSensorSizeBeyondAnIntIsAnErrorThatNamesTheLine() throws Exception {
        Path file = Files.createTempFile("sensor-size", ".aedat");
        try {
            Files.write(file, input("Aedat3ReaderFuzzTest", "regression-65080bcbe53d"));
            // threw NumberFormatException out of the header
            RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> Aedat3Reader.open(file).close());
            assertTrue(e.getMessage().contains("implausible sensor size in the header line '#Sensor-Size: 240x1222"), e.getMessage());
        } finally {
            Files.delete(file);
        }
    }

    @Test
    void aZstdFrameLargerThanItsDeclaredZeroBytesIsAnErrorNotAHang() throws Exception {
        byte[] prefix = FuzzSeeds.aedat4Prefix(Aedat4Compression.ZSTD);
        byte[] packets = input("Aedat4PacketsFuzzTest", "zstd", "regression-1e9698238ca6");
        byte[] bytes = new byte[prefix.length + packets.length];
        System.arraycopy(prefix, 0, bytes, 0, prefix.length);
        System.arraycopy(packets, 0, bytes, prefix.length, packets.length);
        Path file = Files.createTempFile("zstd-declared-0", ".aedat4");
        try {
            Files.write(file, bytes);
            // it doubled a zero-byte buffer for ever (a hang in the campaign); the bound only stops a hang
            RecordingFormatException e = assertTimeoutPreemptively(Duration.ofSeconds(60), () -> assertThrows(
                    RecordingFormatException.class, () -> {
                        try (RecordingReader r = Aedat4Reader.open(file)) {
                            RecordingChunk chunk = new RecordingChunk(1 << 12, 1 << 8);
                            while (r.read(chunk)) {
                                // to the end
                            }
                        }
                    }));
            assertTrue(e.getMessage().contains("more than the 0 bytes its frame header declares"), e.getMessage());
        } finally {
            Files.delete(file);
        }
    }
}

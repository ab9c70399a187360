package io.github.imusteadicam.io;

import static org.junit.jupiter.api.Assertions.assertDoesNotThrow;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.imusteadicam.io.aedat2.Aedat2Reader;
import io.github.imusteadicam.io.aedat3.Aedat3Reader;
import java.io.InputStream;
import java.lang.management.ManagementFactory;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;

/** What the fuzz campaign found (docs/fuzzing.md), checked on the inputs it found them with. */
class FuzzFindingsTest {
    private static byte[] input(String cls, String name) throws Exception {
        try (InputStream in = FuzzFindingsTest.class.getResourceAsStream(cls + "Inputs/read/" + name)) {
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
}

package io.github.imusteadicam.io;

import com.code_intelligence.jazzer.junit.FuzzTest;
import io.github.imusteadicam.io.aedat4.Aedat4Reader;
import java.io.IOException;

/**
 * Fuzz target: any bytes as an AEDAT-4.0 file: version line, IOHeader (FlatBuffers, stream XML), packets
 * and file table (docs/fuzzing.md). Seeds and regressions: Aedat4ReaderFuzzTestInputs.
 */
class Aedat4ReaderFuzzTest {
    @FuzzTest(maxDuration = "15s")
    void read(byte[] file) throws IOException {
        FuzzReading.readAll(file, Aedat4Reader::open);
    }
}

package io.github.imusteadicam.io;

import com.code_intelligence.jazzer.junit.FuzzTest;
import io.github.imusteadicam.io.aedat2.Aedat2Reader;
import java.io.IOException;

/** Fuzz target: any bytes as an AEDAT-2.0 file (docs/fuzzing.md). Seeds and regressions: Aedat2ReaderFuzzTestInputs. */
class Aedat2ReaderFuzzTest {
    @FuzzTest(maxDuration = "15s")
    void read(byte[] file) throws IOException {
        FuzzReading.readAll(file, Aedat2Reader::open);
    }
}

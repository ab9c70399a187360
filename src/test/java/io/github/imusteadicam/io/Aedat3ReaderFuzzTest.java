package io.github.imusteadicam.io;

import com.code_intelligence.jazzer.junit.FuzzTest;
import io.github.imusteadicam.io.aedat3.Aedat3Reader;
import java.io.IOException;

/** Fuzz target: any bytes as an AEDAT-3.1 file (docs/fuzzing.md). Seeds and regressions: Aedat3ReaderFuzzTestInputs. */
class Aedat3ReaderFuzzTest {
    @FuzzTest(maxDuration = "15s")
    void read(byte[] file) throws IOException {
        FuzzReading.readAll(file, Aedat3Reader::open);
    }
}

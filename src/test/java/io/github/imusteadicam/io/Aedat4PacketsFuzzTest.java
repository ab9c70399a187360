package io.github.imusteadicam.io;

import com.code_intelligence.jazzer.junit.FuzzTest;
import io.github.imusteadicam.io.aedat4.Aedat4Compression;
import io.github.imusteadicam.io.aedat4.Aedat4Reader;
import java.io.IOException;
import java.io.UncheckedIOException;

/**
 * Fuzz targets for the AEDAT-4 packet path: the fuzzer's bytes are the packets (stream id, size,
 * payload, ...) after a fixed valid IOHeader without a file table, so every input reaches the payload
 * codec (LZ4 frames, ZSTD frames, or none) and the FlatBuffers decoding of events, IMU and triggers
 * (docs/fuzzing.md). Seeds and regressions: Aedat4PacketsFuzzTestInputs/&lt;method&gt;.
 */
class Aedat4PacketsFuzzTest {
    private static final byte[] NONE = prefix(Aedat4Compression.NONE);
    private static final byte[] LZ4 = prefix(Aedat4Compression.LZ4);
    private static final byte[] ZSTD = prefix(Aedat4Compression.ZSTD);

    private static byte[] prefix(Aedat4Compression c) {
        try {
            return FuzzSeeds.aedat4Prefix(c);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    private static byte[] concat(byte[] a, byte[] b) {
        byte[] r = new byte[a.length + b.length];
        System.arraycopy(a, 0, r, 0, a.length);
        System.arraycopy(b, 0, r, a.length, b.length);
        return r;
    }

    @FuzzTest(maxDuration = "15s")
    void flatBuffers(byte[] packets) throws IOException {
        FuzzReading.readAll(concat(NONE, packets), Aedat4Reader::open);
    }

    @FuzzTest(maxDuration = "15s")
    void lz4(byte[] packets) throws IOException {
        FuzzReading.readAll(concat(LZ4, packets), Aedat4Reader::open);
    }

    @FuzzTest(maxDuration = "15s")
    void zstd(byte[] packets) throws IOException {
        FuzzReading.readAll(concat(ZSTD, packets), Aedat4Reader::open);
    }
}

package io.github.imusteadicam.io;

import com.google.common.jimfs.Configuration;
import com.google.common.jimfs.Jimfs;
import io.github.imusteadicam.core.EventBatch;
import io.github.imusteadicam.core.imu.AxisMapping;
import io.github.imusteadicam.core.imu.ImuBatch;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.FileSystem;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * What the fuzz targets share: the fuzzer's bytes go into one scratch file (the readers read files), the
 * reader reads it to the end, and only a {@link RecordingFormatException} (the readers' documented error
 * for bad input, with file and offset) is an accepted outcome; any other throwable is a finding.
 */
final class FuzzReading {
    /** Chunks read from one input at most: a reader that keeps returning chunks past this is hanging. */
    static final int MAX_CHUNKS = 100_000;

    /**
     * In an in-memory file system (the readers open it through the same FileChannel API): opening,
     * writing and reading a real file took 70 % of an input's time, even on /dev/shm.
     */
    private static final Path SCRATCH;
    /** One chunk for every input, at the readers' chunk sizes: growing a fresh one dominated the run time. */
    private static final RecordingChunk CHUNK = new RecordingChunk(1 << 18, 1 << 15);

    static {
        try {
            FileSystem memory = Jimfs.newFileSystem(Configuration.unix());
            SCRATCH = Files.createDirectories(memory.getPath("/fuzz")).resolve("input.bin");
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    interface Opener {
        RecordingReader open(Path file) throws IOException;
    }

    private FuzzReading() {
    }

    /** Writes {@code bytes} to the scratch file and reads them with the reader {@code opener} opens. */
    static void readAll(byte[] bytes, Opener opener) throws IOException {
        Files.write(SCRATCH, bytes);
        RecordingReader r;
        try {
            r = opener.open(SCRATCH);
        } catch (RecordingFormatException expected) {
            return;
        }
        try (r) {
            RecordingInfo info = r.info();
            if (info == null) {
                throw new AssertionError("a reader that opened has no info");
            }
            RecordingChunk chunk = CHUNK;
            int chunks = 0;
            while (r.read(chunk)) {
                check(chunk.events, chunk.imu);
                if (++chunks > MAX_CHUNKS) {
                    throw new AssertionError("more than " + MAX_CHUNKS + " chunks from " + bytes.length + " bytes");
                }
            }
        } catch (RecordingFormatException expected) {
            // bad input, reported with its offset: the outcome wanted
        }
    }

    /** The chunk's sizes are within its arrays (a reader must never hand out a batch it did not fill). */
    private static void check(EventBatch ev, ImuBatch imu) {
        if (ev.size < 0 || ev.size > ev.timestampUs.length || imu.size < 0 || imu.size > imu.timestampUs.length) {
            throw new AssertionError("chunk sizes out of their arrays: events " + ev.size + ", imu " + imu.size);
        }
    }

    /** A DAVIS-like description of a synthetic recording, for the seed files. */
    static RecordingInfo info(RecordingFormat format, String sensor, int w, int h, AxisMapping axes) {
        return new RecordingInfo(format, sensor, w, h, true, axes, 32.8, 4096, "");
    }
}

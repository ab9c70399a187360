package io.github.imusteadicam.io;

import java.io.Closeable;
import java.io.IOException;

/**
 * Writes chunks in one format. Pass-through records of another format are skipped and counted in
 * {@link #skippedPassThrough()}.
 */
public interface RecordingWriter extends Closeable {
    void write(RecordingChunk chunk) throws IOException;

    long skippedPassThrough();
}

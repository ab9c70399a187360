package io.github.imusteadicam.io;

import java.nio.file.Path;

/**
 * Timestamps out of order in a way a lenient read ({@link ReaderOptions#lenientTimestamps()}) repairs:
 * an isolated spike or a short backward run, at the record's byte offset.
 */
public final class TimestampOrderException extends RecordingFormatException {
    private static final long serialVersionUID = 1L;

    public TimestampOrderException(Path file, long byteOffset, String what) {
        super(file, byteOffset, what);
    }
}

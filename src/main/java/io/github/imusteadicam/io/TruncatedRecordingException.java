package io.github.imusteadicam.io;

import java.nio.file.Path;

/**
 * The recording ends inside a record or packet (a recorder that crashed, a copy cut short): everything
 * before it is complete, and a salvaging read ({@link ReaderOptions#salvage()}) keeps it.
 */
public final class TruncatedRecordingException extends RecordingFormatException {
    private static final long serialVersionUID = 1L;

    public TruncatedRecordingException(Path file, long byteOffset, String what) {
        super(file, byteOffset, what);
    }
}

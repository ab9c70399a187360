package io.github.imusteadicam.io;

import java.io.IOException;
import java.nio.file.Path;

/** Bad input: says what is wrong, in which file, at which byte offset. */
public class RecordingFormatException extends IOException {
    private static final long serialVersionUID = 1L;
    private final Path file;
    private final long byteOffset;

    public RecordingFormatException(Path file, long byteOffset, String what) {
        super(file + " at byte " + byteOffset + ": " + what);
        this.file = file;
        this.byteOffset = byteOffset;
    }

    public RecordingFormatException(Path file, long byteOffset, String what, Throwable cause) {
        super(file + " at byte " + byteOffset + ": " + what, cause);
        this.file = file;
        this.byteOffset = byteOffset;
    }

    public Path file() {
        return file;
    }

    public long byteOffset() {
        return byteOffset;
    }
}

package io.github.imusteadicam.io.calibration;

import java.io.IOException;

/** A calibration file that cannot be used: which file, which field, and why. */
public final class CalibrationFileException extends IOException {
    private final String source;
    private final String field;
    private final String reason;

    public CalibrationFileException(String source, String field, String reason) {
        this(source, field, reason, null);
    }

    public CalibrationFileException(String source, String field, String reason, Throwable cause) {
        super("calibration file " + source + (field == null ? "" : ": field " + field) + ": " + reason, cause);
        this.source = source;
        this.field = field;
        this.reason = reason;
    }

    /** The file (its path, or the name given to {@link DvCalibrationFiles#parse}). */
    public String source() {
        return source;
    }

    /** The field, as a path into the file (e.g. {@code cameras.C0.focalLength[1]}), or null for the whole file. */
    public String field() {
        return field;
    }

    public String reason() {
        return reason;
    }
}

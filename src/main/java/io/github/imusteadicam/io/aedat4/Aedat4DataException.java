package io.github.imusteadicam.io.aedat4;

import io.github.imusteadicam.io.RecordingFormatException;

/**
 * Damaged packet content found while decompressing or decoding a payload. The reader turns it into a
 * {@link RecordingFormatException} that names the file and the packet's byte offset.
 */
class Aedat4DataException extends Exception {
    private static final long serialVersionUID = 1L;

    Aedat4DataException(String what) {
        super(what);
    }

    Aedat4DataException(String what, Throwable cause) {
        super(what, cause);
    }
}

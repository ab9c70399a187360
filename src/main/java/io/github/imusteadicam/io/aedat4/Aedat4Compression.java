package io.github.imusteadicam.io.aedat4;

/**
 * The packet compression of an AEDAT 4.0 file, as the IOHeader's {@code compression} enum stores it
 * (dv-processing's {@code CompressionType}: NONE 0, LZ4 1, LZ4_HIGH 2, ZSTD 3, ZSTD_HIGH 4).
 */
public enum Aedat4Compression {
    NONE(0, "NONE"),
    LZ4(1, "LZ4"),
    LZ4_HIGH(2, "LZ4_HIGH"),
    ZSTD(3, "ZSTD"),
    ZSTD_HIGH(4, "ZSTD_HIGH");

    /** Value of the IOHeader enum. */
    public final int code;
    /** Text of the stream description's {@code compression} attribute. */
    public final String xmlName;

    Aedat4Compression(int code, String xmlName) {
        this.code = code;
        this.xmlName = xmlName;
    }

    /** The constant for an IOHeader value, or null when the value is not one of the five. */
    public static Aedat4Compression fromCode(int code) {
        for (Aedat4Compression c : values()) {
            if (c.code == code) {
                return c;
            }
        }
        return null;
    }

    boolean isLz4() {
        return this == LZ4 || this == LZ4_HIGH;
    }

    boolean isZstd() {
        return this == ZSTD || this == ZSTD_HIGH;
    }
}

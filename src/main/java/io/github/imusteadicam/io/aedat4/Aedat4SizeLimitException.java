package io.github.imusteadicam.io.aedat4;

/**
 * A packet payload that declares, or decompresses to, more bytes than a packet of its stream can hold:
 * refused before the memory is allocated (a decompression bomb, or a damaged size field).
 */
final class Aedat4SizeLimitException extends Aedat4DataException {
    private static final long serialVersionUID = 1L;
    /** The compressed payload's size in bytes. */
    final long compressedBytes;
    /** The decompressed size the payload declares, or -1 when it declares none. */
    final long declaredBytes;
    /** The most a packet of the stream may hold. */
    final long limitBytes;

    Aedat4SizeLimitException(long compressedBytes, long declaredBytes, long limitBytes) {
        super(String.format("payload of %,d compressed bytes %s, over the limit of %,d bytes", compressedBytes,
                declaredBytes >= 0 ? String.format("declares %,d decompressed bytes", declaredBytes)
                        : declaredBytes == -1 ? "declares no decompressed size and decodes to more" : "declares an impossible size " + declaredBytes,
                limitBytes));
        this.compressedBytes = compressedBytes;
        this.declaredBytes = declaredBytes;
        this.limitBytes = limitBytes;
    }

    /** A packet whose compressed size alone is past what any codec could need for {@code limitBytes}. */
    static Aedat4SizeLimitException compressedSize(long compressedBytes, long limitBytes) {
        return new Aedat4SizeLimitException(String.format("payload of %,d compressed bytes, more than any codec needs"
                + " for the limit of %,d bytes", compressedBytes, limitBytes), compressedBytes, limitBytes);
    }

    private Aedat4SizeLimitException(String what, long compressedBytes, long limitBytes) {
        super(what);
        this.compressedBytes = compressedBytes;
        this.declaredBytes = compressedBytes;
        this.limitBytes = limitBytes;
    }
}

package io.github.imusteadicam.io.aedat4;

import java.io.InputStream;

/**
 * An unsynchronized input stream over part of a byte array. The commons-compress LZ4 block decoder reads
 * tokens one byte at a time; {@link java.io.ByteArrayInputStream} locks on every byte.
 */
final class Aedat4ByteArraySource extends InputStream {
    private final byte[] buf;
    private int pos;
    private final int end;

    Aedat4ByteArraySource(byte[] buf, int off, int len) {
        this.buf = buf;
        this.pos = off;
        this.end = off + len;
    }

    @Override
    public int read() {
        return pos < end ? buf[pos++] & 0xFF : -1;
    }

    @Override
    public int read(byte[] b, int off, int len) {
        if (len == 0) {
            return 0;
        }
        int n = Math.min(len, end - pos);
        if (n <= 0) {
            return -1;
        }
        System.arraycopy(buf, pos, b, off, n);
        pos += n;
        return n;
    }

    @Override
    public int available() {
        return end - pos;
    }
}

package io.github.imusteadicam.io.aedat4;

import java.io.OutputStream;
import java.util.Arrays;

/** A growable byte array that compressors write into; reused from packet to packet, no copy on read. */
final class Aedat4ByteSink extends OutputStream {
    byte[] buf;
    int size;

    Aedat4ByteSink(int capacity) {
        buf = new byte[capacity];
    }

    void reset() {
        size = 0;
    }

    void ensureCapacity(int n) {
        if (n > buf.length) {
            buf = Arrays.copyOf(buf, Math.max(n, buf.length + (buf.length >> 1)));
        }
    }

    @Override
    public void write(int b) {
        ensureCapacity(size + 1);
        buf[size++] = (byte) b;
    }

    @Override
    public void write(byte[] b, int off, int len) {
        ensureCapacity(size + len);
        System.arraycopy(b, off, buf, size, len);
        size += len;
    }
}

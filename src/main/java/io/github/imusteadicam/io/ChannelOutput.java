package io.github.imusteadicam.io;

import java.io.Closeable;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;

/**
 * Sequential buffered writing of one file, the twin of {@link ChannelInput}. The encoders put records
 * into {@link #buf} directly and call {@link #flush()} when it is full.
 */
public final class ChannelOutput implements Closeable {
    public static final int DEFAULT_CAPACITY = 1 << 20;

    public final ByteBuffer buf;
    private final FileChannel channel;

    public ChannelOutput(Path file, ByteOrder order) throws IOException {
        this.channel = FileChannel.open(file, StandardOpenOption.CREATE, StandardOpenOption.TRUNCATE_EXISTING,
                StandardOpenOption.WRITE);
        this.buf = ByteBuffer.allocate(DEFAULT_CAPACITY).order(order);
    }

    /** Appends bytes, writing a payload larger than the buffer straight through. */
    public void writeBytes(byte[] payload) throws IOException {
        if (payload.length > buf.remaining()) {
            flush();
            if (payload.length > buf.capacity()) {
                ByteBuffer w = ByteBuffer.wrap(payload);
                while (w.hasRemaining()) {
                    channel.write(w);
                }
                return;
            }
        }
        buf.put(payload);
    }

    /** Writes out everything buffered. */
    public void flush() throws IOException {
        buf.flip();
        while (buf.hasRemaining()) {
            channel.write(buf);
        }
        buf.clear();
    }

    @Override
    public void close() throws IOException {
        try {
            flush();
        } finally {
            channel.close();
        }
    }
}

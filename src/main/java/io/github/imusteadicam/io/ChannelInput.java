package io.github.imusteadicam.io;

import java.io.Closeable;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.List;

/**
 * Sequential buffered reading of one file. The decoders work on {@link #buf} directly (absolute gets
 * between position and limit) so that the hot loops have no per-record calls; the file offset of every
 * buffered byte is {@link #bufStartOffset} + index, which the error messages need.
 */
public final class ChannelInput implements Closeable {
    public static final int DEFAULT_CAPACITY = 1 << 20;
    /** A single record larger than this (an AEDAT-3 frame event, say) is treated as corrupt. */
    public static final int MAX_CAPACITY = 256 << 20;
    /** Header text beyond this is treated as corrupt rather than read into memory. */
    public static final int MAX_HEADER_BYTES = 64 << 20;

    public final Path file;
    private final FileChannel channel;
    public ByteBuffer buf;
    /** File offset of {@code buf} index 0. */
    public long bufStartOffset;
    private boolean eof;

    public ChannelInput(Path file, ByteOrder order) throws IOException {
        this.file = file;
        this.channel = FileChannel.open(file, StandardOpenOption.READ);
        // a small file gets a buffer of its size (it grows for a larger record): opening many small files
        // (the fuzz targets) spent its time zeroing 1 MB buffers
        this.buf = ByteBuffer.allocate((int) Math.min(DEFAULT_CAPACITY, Math.max(4096, channel.size()))).order(order);
        buf.limit(0);
    }

    public long size() throws IOException {
        return channel.size();
    }

    /** File offset of the next unconsumed byte. */
    public long offset() {
        return bufStartOffset + buf.position();
    }

    public long offsetOf(int bufIndex) {
        return bufStartOffset + bufIndex;
    }

    /**
     * Makes at least {@code n} unconsumed bytes available, compacting, reading and (for large records)
     * growing the buffer; false when the file ends first (the bytes that are there stay available).
     */
    public boolean ensure(int n) throws IOException {
        if (buf.remaining() >= n) {
            return true;
        }
        if (n > buf.capacity()) {
            if (n > MAX_CAPACITY) {
                throw new RecordingFormatException(file, offset(), "a record of " + n + " bytes is larger than the "
                        + MAX_CAPACITY + "-byte limit");
            }
            // never larger than the rest of the file: a record that claims more than the file holds is cut
            // short (false below), and reading it must not allocate what it claims
            long left = Math.max(0, channel.size() - offset());
            int want = (int) Math.min(n, left);
            if (want > buf.capacity()) {
                ByteBuffer bigger = ByteBuffer.allocate((int) Math.max(want, Math.min(2L * buf.capacity(), left)))
                        .order(buf.order());
                bufStartOffset += buf.position();
                bigger.put(buf);
                bigger.flip();
                buf = bigger;
            }
        }
        bufStartOffset += buf.position();
        buf.compact();
        while (!eof && buf.position() < n && buf.hasRemaining()) {
            if (channel.read(buf) < 0) {
                eof = true;
            }
        }
        buf.flip();
        return buf.remaining() >= n;
    }

    /** True once a read met the end of the file: the buffered bytes are all that is left. */
    public boolean atEof() {
        return eof;
    }

    /** Next byte without consuming it, or -1 at the end of the file. */
    public int peek() throws IOException {
        return ensure(1) ? buf.get(buf.position()) & 0xFF : -1;
    }

    /** One header line without its line terminator (ISO-8859-1), or null at the end of the file. */
    public String readLine(StringBuilder sb) throws IOException {
        sb.setLength(0);
        if (!ensure(1)) {
            return null;
        }
        while (ensure(1)) {
            byte b = buf.get();
            if (b == '\n') {
                break;
            }
            sb.append((char) (b & 0xFF));
        }
        int len = sb.length();
        if (len > 0 && sb.charAt(len - 1) == '\r') {
            sb.setLength(len - 1);
        }
        return sb.toString();
    }

    /**
     * Reads the '#' comment lines at the start of the file. With {@code endLine} null the header ends at
     * the first line that does not start with '#' (AEDAT-2; a first data byte of 0x23 would be taken as
     * header, as in jAER); otherwise it ends after the line equal to {@code endLine} (AEDAT-3).
     */
    public List<String> readHeaderLines(String endLine) throws IOException {
        List<String> lines = new ArrayList<>();
        StringBuilder sb = new StringBuilder(128);
        long start = offset();
        while (true) {
            if (endLine == null && peek() != '#') {
                return lines;
            }
            long lineOffset = offset();
            String line = readLine(sb);
            if (line == null) {
                if (endLine != null) {
                    throw new RecordingFormatException(file, lineOffset, "the header has no '" + endLine + "' line");
                }
                return lines;
            }
            if (endLine != null && !line.startsWith("#")) {
                throw new RecordingFormatException(file, lineOffset, "header line does not start with '#' before '"
                        + endLine + "'");
            }
            lines.add(line);
            if (endLine != null && line.trim().equals(endLine)) {
                return lines;
            }
            if (offset() - start > MAX_HEADER_BYTES) {
                throw new RecordingFormatException(file, lineOffset, "header longer than " + MAX_HEADER_BYTES + " bytes");
            }
        }
    }

    /** The first line (up to 64 bytes) for magic detection, without consuming it; "" for an empty file. */
    public static String firstLine(Path file) throws IOException {
        try (FileChannel ch = FileChannel.open(file, StandardOpenOption.READ)) {
            ByteBuffer b = ByteBuffer.allocate(64);
            while (b.hasRemaining() && ch.read(b) >= 0) {
                // keep reading until 64 bytes or end of file
            }
            b.flip();
            String s = StandardCharsets.ISO_8859_1.decode(b).toString();
            int nl = s.indexOf('\n');
            if (nl >= 0) {
                s = s.substring(0, nl);
            }
            return s.endsWith("\r") ? s.substring(0, s.length() - 1) : s;
        }
    }

    @Override
    public void close() throws IOException {
        channel.close();
    }

    /** The first 40 characters of {@code s}, each one outside printable ASCII as '?' (for error messages). */
    public static String abbreviate(String s) {
        StringBuilder sb = new StringBuilder();
        for (int i = 0; i < s.length() && i < 40; i++) {
            char c = s.charAt(i);
            sb.append(c >= 32 && c < 127 ? c : '?');
        }
        return sb.toString();
    }
}

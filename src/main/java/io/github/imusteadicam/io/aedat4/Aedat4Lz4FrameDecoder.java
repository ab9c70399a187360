package io.github.imusteadicam.io.aedat4;

import java.io.IOException;
import java.util.Arrays;
import net.jpountz.lz4.LZ4Exception;
import net.jpountz.lz4.LZ4Factory;
import net.jpountz.lz4.LZ4SafeDecompressor;
import net.jpountz.xxhash.XXHash32;
import net.jpountz.xxhash.XXHashFactory;
import org.apache.commons.compress.compressors.lz4.BlockLZ4CompressorInputStream;

/**
 * Decodes LZ4 frames (the LZ4 frame format, magic 0x184D2204) held in a byte array, block by block.
 *
 * <p>Why not {@code net.jpountz.lz4.LZ4FrameInputStream}: it rejects frames with linked blocks
 * ("Dependent block stream is unsupported", lz4-java issues 176 and 190), and DV and dv-processing write
 * exactly such frames (FLG 0x40: linked 64 KiB blocks). Commons-compress's frame stream reads them, but
 * far too slowly. So this class reads the frame container (header, block sizes, checksums) itself and
 * leaves the LZ4 block decoding to libraries:
 * <ul>
 *   <li>lz4-java's safe block decompressor for independent blocks and for the first block of a frame.
 *       It refuses any match that points before the block's start, so on a linked block it either
 *       decodes the block exactly (the block made no use of the previous one) or throws;</li>
 *   <li>commons-compress's {@link BlockLZ4CompressorInputStream} primed with the previous 64 KiB for
 *       linked blocks that do refer back (slower).</li>
 * </ul>
 * Header, block and content checksums are verified when the frame has them (DV's frames and this
 * project's have only the header checksum; files written by earlier versions have a content checksum).
 */
final class Aedat4Lz4FrameDecoder {
    private static final int MAGIC = 0x184D2204;
    private static final int SKIPPABLE_MASK = 0xFFFFFFF0;
    private static final int SKIPPABLE_MAGIC = 0x184D2A50;
    private static final int LINKED_WINDOW_BYTES = 64 * 1024;

    private final LZ4SafeDecompressor blockDecoder = LZ4Factory.fastestInstance().safeDecompressor();
    private final XXHash32 xxhash = XXHashFactory.fastestInstance().hash32();

    /** Decodes all frames in {@code src[off, off+len)} into {@code out} (from index 0); returns the size. */
    int decode(byte[] src, int off, int len, Aedat4ByteSink out) throws Aedat4DataException {
        return decode(src, off, len, out, Integer.MAX_VALUE - 16);
    }

    /**
     * As {@link #decode(byte[], int, int, Aedat4ByteSink)}; a frame whose header declares, or whose blocks
     * decode to, more than {@code maxBytes} in all is refused with {@link Aedat4SizeLimitException}
     * before its memory is allocated (the output grows by at most one block past the limit).
     */
    int decode(byte[] src, int off, int len, Aedat4ByteSink out, int maxBytes) throws Aedat4DataException {
        out.reset();
        int p = off;
        int end = off + len;
        if (len < 4) {
            throw new Aedat4DataException("LZ4 payload of " + len + " bytes is too short for a frame");
        }
        while (p < end) {
            need(p, 4, end, "LZ4 frame magic");
            int magic = leInt(src, p);
            if ((magic & SKIPPABLE_MASK) == SKIPPABLE_MAGIC) {
                need(p, 8, end, "LZ4 skippable frame size");
                long skip = leInt(src, p + 4) & 0xFFFFFFFFL;
                if (skip > end - p - 8) {
                    throw new Aedat4DataException("LZ4 skippable frame runs past the payload end");
                }
                p += 8 + (int) skip;
                continue;
            }
            if (magic != MAGIC) {
                throw new Aedat4DataException(String.format(
                        "not an LZ4 frame at payload byte %d (magic 0x%08X)", p - off, magic));
            }
            p = decodeFrame(src, p + 4, end, off, out, len, maxBytes);
        }
        return out.size;
    }

    private int decodeFrame(byte[] src, int descStart, int end, int off, Aedat4ByteSink out, int payloadBytes,
            int maxBytes) throws Aedat4DataException {
        need(descStart, 2, end, "LZ4 frame descriptor");
        int flg = src[descStart] & 0xFF;
        int bd = src[descStart + 1] & 0xFF;
        if ((flg >>> 6) != 1) {
            throw new Aedat4DataException("LZ4 frame version " + (flg >>> 6) + " is not 1");
        }
        if ((flg & 0x02) != 0 || (bd & 0x8F) != 0) {
            throw new Aedat4DataException(String.format("LZ4 frame descriptor has reserved bits set (FLG 0x%02X BD 0x%02X)", flg, bd));
        }
        boolean independent = (flg & 0x20) != 0;
        boolean blockChecksum = (flg & 0x10) != 0;
        boolean hasContentSize = (flg & 0x08) != 0;
        boolean contentChecksum = (flg & 0x04) != 0;
        if ((flg & 0x01) != 0) {
            throw new Aedat4DataException("LZ4 frame needs a dictionary (dictionary ID set), which AEDAT 4.0 never uses");
        }
        int blockSizeId = (bd >>> 4) & 7;
        if (blockSizeId < 4) {
            throw new Aedat4DataException("LZ4 frame block size id " + blockSizeId + " is invalid");
        }
        int maxBlock = 1 << (8 + 2 * blockSizeId);
        int descLen = 2 + (hasContentSize ? 8 : 0);
        need(descStart, descLen + 1, end, "LZ4 frame descriptor");
        long contentSize = hasContentSize ? leLong(src, descStart + 2) : -1;
        int headerChecksum = src[descStart + descLen] & 0xFF;
        int expected = (xxhash.hash(src, descStart, descLen, 0) >>> 8) & 0xFF;
        if (headerChecksum != expected) {
            throw new Aedat4DataException(String.format(
                    "LZ4 frame header checksum mismatch (0x%02X, expected 0x%02X)", headerChecksum, expected));
        }
        if (contentSize < -1 || (contentSize >= 0 && out.size + contentSize > maxBytes)) {
            throw new Aedat4SizeLimitException(payloadBytes, contentSize, maxBytes);
        }
        int p = descStart + descLen + 1;
        // a payload that could expand past the limit (LZ4 expands at most 255-fold) is measured first,
        // reading only the compressed bytes, so that a bomb is refused without allocating its output
        if (256L * (end - p) > (long) maxBytes - out.size) {
            long decoded = decodedFrameSize(src, p, end, blockChecksum, maxBlock, (long) maxBytes - out.size);
            if (decoded > (long) maxBytes - out.size) {
                throw new Aedat4SizeLimitException(payloadBytes, contentSize, maxBytes);
            }
        }
        int frameStart = out.size;
        // once a linked block needed the previous block, the next ones will too: skip the fast attempt
        boolean useLinkedDecoder = false;
        while (true) {
            need(p, 4, end, "LZ4 block size");
            int word = leInt(src, p);
            p += 4;
            if (word == 0) {
                break;
            }
            boolean stored = word < 0;
            int n = word & 0x7FFFFFFF;
            if (n > maxBlock) {
                throw new Aedat4DataException("LZ4 block of " + n + " bytes exceeds the frame's maximum " + maxBlock);
            }
            need(p, n + (blockChecksum ? 4 : 0), end, "LZ4 block data");
            if (blockChecksum && xxhash.hash(src, p, n, 0) != leInt(src, p + n)) {
                throw new Aedat4DataException("LZ4 block checksum mismatch at payload byte " + (p - off));
            }
            if ((long) out.size + (stored ? n : 1) > maxBytes) {
                throw new Aedat4SizeLimitException(payloadBytes, contentSize, maxBytes);
            }
            // room for the block: its maximum, but never past the limit (+1, to see it crossed) and never
            // more than n compressed bytes can hold (an LZ4 sequence expands at most 255-fold)
            long toLimit = (long) maxBytes + 1 - out.size;
            int room = (int) Math.min(maxBlock, Math.min(toLimit, 256L * n + 64));
            boolean cutByLimit = room == toLimit && room < maxBlock;
            out.ensureCapacity(out.size + room);
            if (stored) {
                System.arraycopy(src, p, out.buf, out.size, n);
                out.size += n;
            } else {
                boolean linked = !independent && out.size > frameStart;
                if (!(linked && useLinkedDecoder)) {
                    try {
                        out.size += blockDecoder.decompress(src, p, n, out.buf, out.size, room);
                        checkLimit(out, payloadBytes, contentSize, maxBytes);
                        p += n + (blockChecksum ? 4 : 0);
                        continue;
                    } catch (LZ4Exception e) {
                        if (cutByLimit) {
                            throw new Aedat4SizeLimitException(payloadBytes, contentSize, maxBytes);
                        }
                        if (!linked) {
                            throw new Aedat4DataException("corrupt LZ4 block at payload byte " + (p - off) + ": " + e.getMessage(), e);
                        }
                    }
                }
                useLinkedDecoder = true;
                if (!decodeLinkedBlock(src, p, n, out, frameStart, room, off)) {
                    if (cutByLimit) {
                        throw new Aedat4SizeLimitException(payloadBytes, contentSize, maxBytes);
                    }
                    throw new Aedat4DataException("LZ4 block at payload byte " + (p - off) + " decodes to more than " + room + " bytes");
                }
                checkLimit(out, payloadBytes, contentSize, maxBytes);
            }
            p += n + (blockChecksum ? 4 : 0);
        }
        if (contentChecksum) {
            need(p, 4, end, "LZ4 content checksum");
            int sum = xxhash.hash(out.buf, frameStart, out.size - frameStart, 0);
            if (sum != leInt(src, p)) {
                throw new Aedat4DataException("LZ4 content checksum mismatch");
            }
            p += 4;
        }
        if (contentSize >= 0 && contentSize != out.size - frameStart) {
            throw new Aedat4DataException("LZ4 frame decoded to " + (out.size - frameStart)
                    + " bytes but its header says " + contentSize);
        }
        return p;
    }

    /**
     * The decompressed size of the frame's blocks from {@code p} on, from the block headers and the LZ4
     * sequence lengths alone; stops at the first malformed part (decoding reports it), so it is a lower bound,
     * and as soon as it passes {@code stopAbove}.
     */
    static long decodedFrameSize(byte[] src, int p, int end, boolean blockChecksum, int maxBlock, long stopAbove) {
        long total = 0;
        while (end - p >= 4 && total <= stopAbove) {
            int word = leInt(src, p);
            p += 4;
            int n = word & 0x7FFFFFFF;
            if (word == 0 || n > maxBlock || end - p < n) {
                break;
            }
            total += word < 0 ? n : decodedBlockSize(src, p, p + n);
            p += n + (blockChecksum ? 4 : 0);
        }
        return total;
    }

    /** The decompressed size of one LZ4 block {@code src[p, end)}: the sum of its literal and match lengths. */
    private static long decodedBlockSize(byte[] src, int p, int end) {
        long total = 0;
        int i = p;
        while (i < end) {
            int token = src[i++] & 0xFF;
            long literals = token >>> 4;
            if (literals == 15) {
                int b;
                do {
                    if (i >= end) {
                        return total;
                    }
                    b = src[i++] & 0xFF;
                    literals += b;
                } while (b == 255);
            }
            total += literals;
            i += (int) Math.min(literals, end - i);
            if (end - i < 2) {
                break; // the last sequence has literals only
            }
            i += 2;
            long match = (token & 15) + 4;
            if ((token & 15) == 15) {
                int b;
                do {
                    if (i >= end) {
                        return total + match;
                    }
                    b = src[i++] & 0xFF;
                    match += b;
                } while (b == 255);
            }
            total += match;
        }
        return total;
    }

    private static void checkLimit(Aedat4ByteSink out, int payloadBytes, long contentSize, int maxBytes)
            throws Aedat4SizeLimitException {
        if (out.size > maxBytes) {
            throw new Aedat4SizeLimitException(payloadBytes, contentSize, maxBytes);
        }
    }

    /** Decodes one linked block into at most {@code room} bytes; false if it decodes to more (nothing else is wrong). */
    private static boolean decodeLinkedBlock(byte[] src, int p, int n, Aedat4ByteSink out, int frameStart,
            int room, int off) throws Aedat4DataException {
        int prefixStart = Math.max(frameStart, out.size - LINKED_WINDOW_BYTES);
        int start = out.size;
        try (BlockLZ4CompressorInputStream in =
                new BlockLZ4CompressorInputStream(new Aedat4ByteArraySource(src, p, n))) {
            in.prefill(Arrays.copyOfRange(out.buf, prefixStart, start));
            int limit = start + room;
            int r;
            while (out.size < limit && (r = in.read(out.buf, out.size, limit - out.size)) > 0) {
                out.size += r;
            }
            return !(out.size == limit && in.read() >= 0);
        } catch (IOException | RuntimeException e) {
            throw new Aedat4DataException("corrupt linked LZ4 block at payload byte " + (p - off) + ": " + e.getMessage(), e);
        }
    }

    private static void need(int p, int n, int end, String what) throws Aedat4DataException {
        if (n < 0 || end - p < n) {
            throw new Aedat4DataException("LZ4 payload ends inside the " + what);
        }
    }

    static int leInt(byte[] b, int p) {
        return (b[p] & 0xFF) | (b[p + 1] & 0xFF) << 8 | (b[p + 2] & 0xFF) << 16 | (b[p + 3] & 0xFF) << 24;
    }

    static long leLong(byte[] b, int p) {
        return (leInt(b, p) & 0xFFFFFFFFL) | ((long) leInt(b, p + 4)) << 32;
    }
}

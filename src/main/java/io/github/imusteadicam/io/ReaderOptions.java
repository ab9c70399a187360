package io.github.imusteadicam.io;

/**
 * How the AEDAT-2/3 readers cut and check the stream.
 *
 * @param chunkRecords at most this many file records (events, IMU words, pass-through records) per
 *     {@link RecordingReader#read} call; bounds the memory of a chunk
 * @param lenientTimestamps when true, a backwards timestamp step that is not a 32-bit wrap is accepted
 *     (kept as it is and counted) instead of throwing {@link RecordingFormatException}
 */
public record ReaderOptions(int chunkRecords, boolean lenientTimestamps) {
    public static final ReaderOptions DEFAULT = new ReaderOptions(1 << 16, false);

    public ReaderOptions {
        if (chunkRecords < 7) {
            throw new IllegalArgumentException("chunkRecords must be >= 7, got " + chunkRecords);
        }
    }
}

package io.github.imusteadicam.bench;

/** The least work a per-event warp does on a batch, as the baseline of the "within 3x of a copy" target. */
final class CopyBaseline {
    private CopyBaseline() {}

    /** Reads every timestamp and source coordinate and writes the coordinates; returns the timestamps' xor so none is skipped. */
    static long copyReadingTimestamps(long[] timestampUs, int[] srcXPx, int[] srcYPx, int[] xPx, int[] yPx, int n) {
        long t = 0;
        for (int i = 0; i < n; i++) {
            t ^= timestampUs[i];
            xPx[i] = srcXPx[i];
            yPx[i] = srcYPx[i];
        }
        return t;
    }
}

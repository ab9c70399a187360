package io.github.imusteadicam.metrics;

import io.github.imusteadicam.core.EventBatch;

/**
 * Fraction of events lost because their stabilized position left the pixel array:
 * {@code offArray / total}. Read it next to any sharpness gain: dropping events changes S_G and S.
 */
public final class OffArrayFraction {
    private OffArrayFraction() {}

    /** {@code offArray / total}; NaN when total is 0. */
    public static double of(long offArray, long total) {
        if (offArray < 0 || total < 0 || offArray > total) {
            throw new IllegalArgumentException("need 0 <= offArray <= total, got " + offArray + " of " + total);
        }
        return total == 0 ? Double.NaN : (double) offArray / total;
    }

    /** Events of the batch carrying {@link EventBatch#FLAG_OFF_ARRAY}. */
    public static int countFlagged(EventBatch batch) {
        int c = 0;
        byte[] flags = batch.flags;
        for (int i = 0; i < batch.size; i++) {
            if ((flags[i] & EventBatch.FLAG_OFF_ARRAY) != 0) {
                c++;
            }
        }
        return c;
    }
}

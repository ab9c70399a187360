package io.github.imusteadicam.core.warp;

/**
 * The per-event loops. Each runs over a run of events that share one piece of a
 * {@link TransformSegment} (see {@link TransformSegment#narrowTo}), so the coefficients are loop
 * invariants and the body is straight-line float arithmetic over int arrays, which the JIT turns
 * into SIMD code: the homography applied to (x, y) and rounding. The array-bounds test is a second,
 * equally simple pass.
 */
public final class EventWarper {
    /**
     * Rounding to the nearest pixel as floor(v + 0.5) without Math.floor, which keeps the loops
     * vectorizable: shift by a whole number so that the value is positive, truncate, shift back.
     * Exact for v &gt; -INT_BIAS; anything further out is off the array either way.
     */
    static final int INT_BIAS = 4096;
    static final float ROUND_BIAS = INT_BIAS + 0.5f;

    private EventWarper() {}

    /**
     * Affine warp (last homography row 0 0 1) of the run [from, to) with the segment's constant
     * coefficients {@code c} (a piece from {@link TransformSegment#narrowTo}), rounded to the nearest
     * pixel. Writes outX/outY; {@link #flagOffArray} sets the flags afterwards, once for a whole batch.
     */
    public static void warpAffine(int[] xPx, int[] yPx, int from, int to, TransformSegment s,
                                  int[] outXPx, int[] outYPx) {
        final float[] c = s.c;
        final float c0 = c[0], c1 = c[1], c2 = c[2] + ROUND_BIAS, c3 = c[3], c4 = c[4], c5 = c[5] + ROUND_BIAS;
        for (int i = from; i < to; i++) {
            float x = xPx[i];
            float y = yPx[i];
            outXPx[i] = (int) (c0 * x + c1 * y + c2) - INT_BIAS;
            outYPx[i] = (int) (c3 * x + c4 * y + c5) - INT_BIAS;
        }
    }

    /** Projective warp (full homography) with constant coefficients; as {@link #warpAffine}. */
    public static void warpProjective(int[] xPx, int[] yPx, int from, int to, TransformSegment s,
                                      int[] outXPx, int[] outYPx) {
        final float[] c = s.c;
        final float c0 = c[0], c1 = c[1], c2 = c[2], c3 = c[3], c4 = c[4], c5 = c[5], c6 = c[6], c7 = c[7], c8 = c[8];
        for (int i = from; i < to; i++) {
            float x = xPx[i];
            float y = yPx[i];
            float r = 1f / (c6 * x + c7 * y + c8);
            outXPx[i] = (int) ((c0 * x + c1 * y + c2) * r + ROUND_BIAS) - INT_BIAS;
            outYPx[i] = (int) ((c3 * x + c4 * y + c5) * r + ROUND_BIAS) - INT_BIAS;
        }
    }

    /**
     * Sets the flags of a run from its output coordinates. A first pass only ORs the bounds tests
     * together (cheap and vectorizable); most runs have no event off the array, and then the flags
     * are only cleared.
     */
    public static int flagOffArray(int from, int to, int widthPx, int heightPx,
                                    int[] outXPx, int[] outYPx, byte[] flags) {
        final int wMax = widthPx - 1;
        final int hMax = heightPx - 1;
        int any = 0;
        for (int i = from; i < to; i++) {
            int ui = outXPx[i];
            int vi = outYPx[i];
            any |= ui | vi | (wMax - ui) | (hMax - vi);
        }
        if (any >= 0) {
            java.util.Arrays.fill(flags, from, to, (byte) 0);
            return 0;
        }
        int off = 0;
        for (int i = from; i < to; i++) {
            int ui = outXPx[i];
            int vi = outYPx[i];
            int o = (ui | vi | (wMax - ui) | (hMax - vi)) >>> 31;
            flags[i] = (byte) o;
            off += o;
        }
        return off;
    }

    /** Truncation toward zero (jAER's behaviour), for comparisons only: simple, not tuned. */
    public static void warpTruncated(int[] xPx, int[] yPx, int from, int to, TransformSegment s,
                                     int[] outXPx, int[] outYPx) {
        final float[] c = s.c;
        for (int i = from; i < to; i++) {
            float x = xPx[i];
            float y = yPx[i];
            float w = c[6] * x + c[7] * y + c[8];
            outXPx[i] = (int) ((c[0] * x + c[1] * y + c[2]) / w);
            outYPx[i] = (int) ((c[3] * x + c[4] * y + c[5]) / w);
        }
    }

    /** Sub-pixel warp (no rounding, no array test), for metrics and drawing. */
    public static void warpSubPixel(long[] tUs, int[] xPx, int[] yPx, int from, int to, TransformSegment s,
                                    float[] outXPx, float[] outYPx) {
        final float[] c = s.c;
        final float[] d = s.d;
        final long origin = s.originUs;
        final float inv = s.invSpanPerUs;
        for (int i = from; i < to; i++) {
            float a = (tUs[i] - origin) * inv;
            float x = xPx[i];
            float y = yPx[i];
            float w = (c[6] + a * d[6]) * x + (c[7] + a * d[7]) * y + (c[8] + a * d[8]);
            outXPx[i] = ((c[0] + a * d[0]) * x + (c[1] + a * d[1]) * y + (c[2] + a * d[2])) / w;
            outYPx[i] = ((c[3] + a * d[3]) * x + (c[4] + a * d[4]) * y + (c[5] + a * d[5])) / w;
        }
    }

}

package io.github.imusteadicam.core.warp;

/**
 * The per-event loops. Each runs over a run of events that share one {@link TransformSegment}, so
 * the coefficients are loop invariants in registers and the body is straight-line arithmetic over
 * primitive arrays: per event, the interpolation factor a from its timestamp, the homography
 * C + a D applied to (x, y), rounding and the on-array test, without branches.
 */
public final class EventWarper {
    private EventWarper() {}

    /**
     * Affine warp (last homography row 0 0 1) with rounding. Writes outX/outY and flags for
     * [from, to) and returns how many of them left the {@code widthPx} x {@code heightPx} array.
     */
    public static int warpAffine(long[] tUs, int[] xPx, int[] yPx, int from, int to, TransformSegment s,
                                 boolean truncate, int widthPx, int heightPx,
                                 int[] outXPx, int[] outYPx, byte[] flags) {
        final float[] c = s.c;
        final float[] d = s.d;
        final float c0 = c[0], c1 = c[1], c2 = c[2], c3 = c[3], c4 = c[4], c5 = c[5];
        final float d0 = d[0], d1 = d[1], d2 = d[2], d3 = d[3], d4 = d[4], d5 = d[5];
        final long origin = s.originUs;
        final float inv = s.invSpanPerUs;
        final float half = truncate ? 0f : 0.5f;
        final int wMax = widthPx - 1;
        final int hMax = heightPx - 1;
        int off = 0;
        for (int i = from; i < to; i++) {
            float a = (tUs[i] - origin) * inv;
            float x = xPx[i];
            float y = yPx[i];
            float u = (c0 + a * d0) * x + (c1 + a * d1) * y + (c2 + a * d2);
            float v = (c3 + a * d3) * x + (c4 + a * d4) * y + (c5 + a * d5);
            int ui = toPixel(u, half, truncate);
            int vi = toPixel(v, half, truncate);
            outXPx[i] = ui;
            outYPx[i] = vi;
            int o = (ui | vi | (wMax - ui) | (hMax - vi)) >>> 31;
            flags[i] = (byte) o;
            off += o;
        }
        return off;
    }

    /** Projective warp (full homography) with rounding; as {@link #warpAffine}. */
    public static int warpProjective(long[] tUs, int[] xPx, int[] yPx, int from, int to, TransformSegment s,
                                     boolean truncate, int widthPx, int heightPx,
                                     int[] outXPx, int[] outYPx, byte[] flags) {
        final float[] c = s.c;
        final float[] d = s.d;
        final float c0 = c[0], c1 = c[1], c2 = c[2], c3 = c[3], c4 = c[4], c5 = c[5], c6 = c[6], c7 = c[7], c8 = c[8];
        final float d0 = d[0], d1 = d[1], d2 = d[2], d3 = d[3], d4 = d[4], d5 = d[5], d6 = d[6], d7 = d[7], d8 = d[8];
        final long origin = s.originUs;
        final float inv = s.invSpanPerUs;
        final float half = truncate ? 0f : 0.5f;
        final int wMax = widthPx - 1;
        final int hMax = heightPx - 1;
        int off = 0;
        for (int i = from; i < to; i++) {
            float a = (tUs[i] - origin) * inv;
            float x = xPx[i];
            float y = yPx[i];
            float w = (c6 + a * d6) * x + (c7 + a * d7) * y + (c8 + a * d8);
            float r = 1f / w;
            float u = ((c0 + a * d0) * x + (c1 + a * d1) * y + (c2 + a * d2)) * r;
            float v = ((c3 + a * d3) * x + (c4 + a * d4) * y + (c5 + a * d5)) * r;
            int ui = toPixel(u, half, truncate);
            int vi = toPixel(v, half, truncate);
            outXPx[i] = ui;
            outYPx[i] = vi;
            int o = (ui | vi | (wMax - ui) | (hMax - vi)) >>> 31;
            flags[i] = (byte) o;
            off += o;
        }
        return off;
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

    private static int toPixel(float v, float half, boolean truncate) {
        // floor(v + 0.5) rounds half up for both signs; truncation is the plain cast.
        return truncate ? (int) v : (int) Math.floor(v + half);
    }
}

package io.github.imusteadicam.core.warp;

/**
 * A stretch of time over which the warp is one homography moving linearly in time:
 * H(t) = C + a D with a = (t - originUs) * invSpanPerUs, valid for startUs &lt;= t &lt; endUs.
 * Filled by {@link TransformTrack#locate}, reused, never allocated per event.
 */
public final class TransformSegment {
    public enum Kind {
        /** Between two IMU samples: interpolated. */
        INTERPOLATED,
        /** After the newest IMU sample, up to the extrapolation limit: extrapolated from the last interval. */
        EXTRAPOLATED,
        /** Before the oldest retained sample, beyond the extrapolation limit, or with latest-sample timing: constant. */
        HELD,
        /** No IMU sample yet: identity. */
        IDENTITY
    }

    public Kind kind = Kind.IDENTITY;
    public long startUs = Long.MIN_VALUE;
    public long endUs = Long.MAX_VALUE;
    public long originUs;
    public float invSpanPerUs;
    public final float[] c = new float[9];
    public final float[] d = new float[9];

    void setConstant(Kind k, long start, long end, float[] src, int off) {
        kind = k;
        startUs = start;
        endUs = end;
        originUs = start == Long.MIN_VALUE ? 0 : start;
        invSpanPerUs = 0;
        System.arraycopy(src, off, c, 0, 9);
        java.util.Arrays.fill(d, 0f);
    }

    void setIdentity() {
        kind = Kind.IDENTITY;
        startUs = Long.MIN_VALUE;
        endUs = Long.MAX_VALUE;
        originUs = 0;
        invSpanPerUs = 0;
        java.util.Arrays.fill(c, 0f);
        c[0] = 1;
        c[4] = 1;
        c[8] = 1;
        java.util.Arrays.fill(d, 0f);
    }

    /** Whether timestamp {@code tUs} falls in this segment. */
    public boolean contains(long tUs) {
        return tUs >= startUs && tUs < endUs;
    }
}

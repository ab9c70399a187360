package io.github.imusteadicam.metrics;

import java.util.Arrays;
import java.util.Locale;

/**
 * Per-event residual against ground truth: {@code r_i = |p_out,i - p_truth,i|} (Euclidean, px) over the
 * events with {@code mask[i] != 0} (all events if the mask is null).
 *
 * <p>Median and p95 are nearest-rank percentiles ({@link Percentiles#nearestRank}); bias is the mean
 * signed difference {@code out - truth} per axis (x right, y down); RMS is {@code sqrt(mean r^2)}. With no
 * selected event, count is 0 and every statistic is NaN. The factories sort a copy of the residuals: one
 * array of n doubles per call (or pass a scratch array of at least n to reuse), nothing per event.
 *
 * @param count selected events
 * @param medianPx nearest-rank 50th percentile of r
 * @param p95Px nearest-rank 95th percentile of r
 * @param maxPx largest r
 * @param biasXPx mean of {@code outX - truthX}
 * @param biasYPx mean of {@code outY - truthY}
 * @param rmsPx root mean square of r
 */
public record ResidualStats(
        int count, double medianPx, double p95Px, double maxPx, double biasXPx, double biasYPx, double rmsPx) {

    public static ResidualStats compute(
            double[] outXPx, double[] outYPx, double[] truthXPx, double[] truthYPx, int n, byte[] mask) {
        return compute(outXPx, outYPx, truthXPx, truthYPx, n, mask, null);
    }

    /** As above, sorting in {@code scratch} when it holds at least n values (null: allocate). */
    public static ResidualStats compute(
            double[] outXPx, double[] outYPx, double[] truthXPx, double[] truthYPx, int n, byte[] mask,
            double[] scratch) {
        checkLengths(outXPx.length, outYPx.length, truthXPx, truthYPx, n, mask);
        return compute(PixelPositions.of(outXPx, outYPx), truthXPx, truthYPx, n, mask, scratch);
    }

    public static ResidualStats compute(
            float[] outXPx, float[] outYPx, double[] truthXPx, double[] truthYPx, int n, byte[] mask) {
        return compute(outXPx, outYPx, truthXPx, truthYPx, n, mask, null);
    }

    public static ResidualStats compute(
            float[] outXPx, float[] outYPx, double[] truthXPx, double[] truthYPx, int n, byte[] mask,
            double[] scratch) {
        checkLengths(outXPx.length, outYPx.length, truthXPx, truthYPx, n, mask);
        return compute(PixelPositions.of(outXPx, outYPx), truthXPx, truthYPx, n, mask, scratch);
    }

    /** Rounded (integer pixel) output against sub-pixel truth; includes the up-to-0.71 px rounding error. */
    public static ResidualStats compute(
            int[] outXPx, int[] outYPx, double[] truthXPx, double[] truthYPx, int n, byte[] mask) {
        return compute(outXPx, outYPx, truthXPx, truthYPx, n, mask, null);
    }

    public static ResidualStats compute(
            int[] outXPx, int[] outYPx, double[] truthXPx, double[] truthYPx, int n, byte[] mask,
            double[] scratch) {
        checkLengths(outXPx.length, outYPx.length, truthXPx, truthYPx, n, mask);
        return compute(PixelPositions.of(outXPx, outYPx), truthXPx, truthYPx, n, mask, scratch);
    }

    private static ResidualStats compute(PixelPositions out, double[] truthXPx, double[] truthYPx, int n, byte[] mask,
                                         double[] scratch) {
        double[] r = scratchFor(scratch, n);
        int c = 0;
        double sumDx = 0;
        double sumDy = 0;
        for (int i = 0; i < n; i++) {
            if (mask != null && mask[i] == 0) {
                continue;
            }
            double dx = out.xPx(i) - truthXPx[i];
            double dy = out.yPx(i) - truthYPx[i];
            sumDx += dx;
            sumDy += dy;
            r[c++] = Math.sqrt(dx * dx + dy * dy);
        }
        return finish(r, c, sumDx, sumDy);
    }

    private static void checkLengths(int outX, int outY, double[] truthX, double[] truthY, int n, byte[] mask) {
        if (n < 0 || outX < n || outY < n || truthX.length < n || truthY.length < n
                || (mask != null && mask.length < n)) {
            throw new IllegalArgumentException("arrays shorter than n = " + n);
        }
    }

    private static double[] scratchFor(double[] scratch, int n) {
        return scratch != null && scratch.length >= n ? scratch : new double[n];
    }

    private static ResidualStats finish(double[] r, int c, double sumDx, double sumDy) {
        if (c == 0) {
            return new ResidualStats(0, Double.NaN, Double.NaN, Double.NaN, Double.NaN, Double.NaN, Double.NaN);
        }
        double sumSq = 0;
        for (int i = 0; i < c; i++) {
            sumSq += r[i] * r[i];
        }
        Arrays.sort(r, 0, c);
        return new ResidualStats(
                c,
                Percentiles.nearestRank(r, c, 50),
                Percentiles.nearestRank(r, c, 95),
                r[c - 1],
                sumDx / c,
                sumDy / c,
                Math.sqrt(sumSq / c));
    }

    /** One line, e.g. {@code median 0.41 px, p95 0.78 px, max 1.90 px, bias (+0.01, -0.00) px, rms 0.45 px, n=123456}. */
    @Override
    public String toString() {
        if (count == 0) {
            return "no events, n=0";
        }
        return String.format(Locale.ROOT, "median %.2f px, p95 %.2f px, max %.2f px, bias (%+.2f, %+.2f) px, rms %.2f px, n=%d",
                medianPx, p95Px, maxPx, biasXPx, biasYPx, rmsPx, count);
    }
}

package io.github.imusteadicam.metrics;

/** Percentiles by the nearest-rank definition, so every reported value is one that was observed. */
public final class Percentiles {
    private Percentiles() {}

    /**
     * The nearest-rank p-th percentile of {@code sorted[0 .. count-1]} (ascending): the value of 1-based
     * rank {@code ceil(p/100 * count)}, at least rank 1. The median (p = 50) of an even count is therefore
     * the lower of the two middle values, not their mean.
     *
     * @param percent in (0, 100]
     */
    public static double nearestRank(double[] sorted, int count, double percent) {
        if (!(percent > 0 && percent <= 100)) {
            throw new IllegalArgumentException("percent must be in (0, 100], got " + percent);
        }
        if (count <= 0) {
            return Double.NaN;
        }
        // Multiply before dividing: for integer percent, percent*count is exact and so is the quotient,
        // so ceil() does not see 19.000000000000004 for 95 % of 20.
        long rank = (long) Math.ceil(percent * count / 100.0);
        rank = Math.max(1, Math.min(count, rank));
        return sorted[(int) rank - 1];
    }
}

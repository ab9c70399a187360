package io.github.imusteadicam.metrics;

/**
 * Nearest-pixel sharpness S: per time window, {@code C(x)} counts the events whose position rounds to
 * pixel x, and {@code S = sum_x C(x)^2 / sum_x C(x)} (the mean number of same-window events sharing an
 * event's pixel, itself included). Reported for comparison with the literature, which uses this count.
 *
 * <p><b>Not a quality measure for sub-pixel output.</b> Rounding alone moves S: whether two nearly
 * coincident events share a pixel depends on where the pixel edge falls, not on how well they are
 * aligned. The project's measurements on real recordings found that jittering raw events randomly by
 * 0-1 px raises S by 17-31 % while S_G correctly drops; {@code NearestPixelSharpnessTest} constructs a
 * case where S doubles under a blur that lowers S_G. Use {@link GaussianSharpness} to judge quality.
 *
 * <p>Rounding is {@code floor(v + 0.5)} (pixel k spans {@code [k - 0.5, k + 0.5)}). The canvas is the
 * sensor plus a margin on every side; events rounding beyond it, or with non-finite positions, are
 * counted in {@link SharpnessSeries#offCanvasEvents()} and ignored. Cost: O(events) per window (counts
 * are cleared by revisiting the window's events, not the canvas). Not thread-safe.
 */
public final class NearestPixelSharpness {
    private final int sensorWidthPx;
    private final int sensorHeightPx;
    private final int marginPx;
    private final int canvasWidthPx;
    private final int[] counts;

    /** Margin 64 px, as for {@link GaussianSharpness}. */
    public NearestPixelSharpness(int sensorWidthPx, int sensorHeightPx) {
        this(sensorWidthPx, sensorHeightPx, GaussianSharpness.DEFAULT_MARGIN_PX);
    }

    public NearestPixelSharpness(int sensorWidthPx, int sensorHeightPx, int marginPx) {
        if (sensorWidthPx <= 0 || sensorHeightPx <= 0 || marginPx < 0) {
            throw new IllegalArgumentException("bad canvas: " + sensorWidthPx + "x" + sensorHeightPx + " margin " + marginPx);
        }
        this.sensorWidthPx = sensorWidthPx;
        this.sensorHeightPx = sensorHeightPx;
        this.marginPx = marginPx;
        this.canvasWidthPx = sensorWidthPx + 2 * marginPx;
        this.counts = new int[Math.multiplyExact(canvasWidthPx, sensorHeightPx + 2 * marginPx)];
    }

    /** S per window for integer pixel positions. */
    public SharpnessSeries compute(TimeWindows windows, int[] xPx, int[] yPx) {
        return compute(windows, PixelPositions.of(xPx, yPx));
    }

    /** S per window for sub-pixel positions, each rounded to the nearest pixel. */
    public SharpnessSeries compute(TimeWindows windows, double[] xPx, double[] yPx) {
        return compute(windows, PixelPositions.of(xPx, yPx));
    }

    /** S per window for sub-pixel positions in float, each rounded to the nearest pixel. */
    public SharpnessSeries compute(TimeWindows windows, float[] xPx, float[] yPx) {
        return compute(windows, PixelPositions.of(xPx, yPx));
    }

    private SharpnessSeries compute(TimeWindows windows, PixelPositions pos) {
        checkLength(windows, pos.length(), pos.length());
        int k = windows.windowCount();
        double[] values = new double[k];
        long used = 0;
        long off = 0;
        for (int w = 0; w < k; w++) {
            int start = windows.windowStart(w);
            int end = windows.windowEnd(w);
            long sum = 0;
            long sumSq = 0;
            for (int p = start; p < end; p++) {
                int i = windows.eventIndex(p);
                int cell = cell(pos.xPx(i), pos.yPx(i));
                if (cell < 0) {
                    off++;
                    continue;
                }
                int c = counts[cell]++;
                sumSq += 2L * c + 1; // (c+1)^2 - c^2
                sum++;
            }
            for (int p = start; p < end; p++) {
                int i = windows.eventIndex(p);
                int cell = cell(pos.xPx(i), pos.yPx(i));
                if (cell >= 0) {
                    counts[cell] = 0;
                }
            }
            used += sum;
            values[w] = sum == 0 ? Double.NaN : (double) sumSq / sum;
        }
        return new SharpnessSeries(windows.originUs(), windows.windowUs(), values, used, off);
    }

    private static void checkLength(TimeWindows windows, int xLength, int yLength) {
        if (xLength < windows.eventCount() || yLength < windows.eventCount()) {
            throw new IllegalArgumentException("position arrays shorter than the " + windows.eventCount() + " events");
        }
    }

    /** Canvas index of the pixel a sub-pixel position rounds to, or -1 beyond the canvas or not finite. */
    private int cell(double xPx, double yPx) {
        double rx = Math.floor(xPx + 0.5);
        double ry = Math.floor(yPx + 0.5);
        if (!(rx >= -marginPx && rx <= sensorWidthPx - 1 + marginPx
                && ry >= -marginPx && ry <= sensorHeightPx - 1 + marginPx)) {
            return -1;
        }
        return ((int) ry + marginPx) * canvasWidthPx + (int) rx + marginPx;
    }
}

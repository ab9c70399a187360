package io.github.imusteadicam.metrics;

import io.github.imusteadicam.core.sharpness.GaussianSplat;

/**
 * Gaussian-splat sharpness S_G per time window: every event is drawn as a unit-mass 2-D Gaussian
 * (sigma {@link #sigmaPx()}) integrated over each pixel, and {@code S_G = sum_x I(x)^2 / sum_x I(x)}.
 * The splat, its truncation at +-4 sigma, the canvas (sensor plus {@code marginPx}) and the sums are the
 * core's {@link GaussianSplat}, the same kernel the self-calibration maximizes; this class runs it over
 * {@link TimeWindows} and counts the events whose footprint left the canvas in
 * {@link SharpnessSeries#offCanvasEvents()}. One instance owns its canvas; it is not thread-safe.
 */
public final class GaussianSharpness {
    public static final double DEFAULT_SIGMA_PX = GaussianSplat.DEFAULT_SIGMA_PX;
    public static final int DEFAULT_MARGIN_PX = GaussianSplat.DEFAULT_MARGIN_PX;
    /** Truncation of the splat, in sigmas. */
    public static final double TRUNCATION_SIGMAS = GaussianSplat.TRUNCATION_SIGMAS;

    private final GaussianSplat splat;

    /** Sigma 1 px, margin 64 px. */
    public GaussianSharpness(int sensorWidthPx, int sensorHeightPx) {
        this(sensorWidthPx, sensorHeightPx, DEFAULT_MARGIN_PX, DEFAULT_SIGMA_PX);
    }

    public GaussianSharpness(int sensorWidthPx, int sensorHeightPx, int marginPx, double sigmaPx) {
        this.splat = new GaussianSplat(sensorWidthPx, sensorHeightPx, marginPx, sigmaPx);
    }

    public int sensorWidthPx() {
        return splat.sensorWidthPx();
    }

    public int sensorHeightPx() {
        return splat.sensorHeightPx();
    }

    public int marginPx() {
        return splat.marginPx();
    }

    public double sigmaPx() {
        return splat.sigmaPx();
    }

    /** S_G per window for sub-pixel positions. */
    public SharpnessSeries compute(TimeWindows windows, double[] xPx, double[] yPx) {
        return compute(windows, PixelPositions.of(xPx, yPx));
    }

    /** S_G per window for sub-pixel positions in float. */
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
            splat.beginWindow();
            for (int p = windows.windowStart(w), end = windows.windowEnd(w); p < end; p++) {
                int i = windows.eventIndex(p);
                if (splat.add(pos.xPx(i), pos.yPx(i))) {
                    used++;
                } else {
                    off++;
                }
            }
            if (splat.sweepIsCheaper()) {
                splat.beginSweep();
                for (int p = windows.windowStart(w), end = windows.windowEnd(w); p < end; p++) {
                    int i = windows.eventIndex(p);
                    splat.sweep(pos.xPx(i), pos.yPx(i));
                }
                values[w] = splat.sweptValue();
            } else {
                values[w] = splat.finishWindow();
            }
        }
        return new SharpnessSeries(windows.originUs(), windows.windowUs(), values, used, off);
    }

    /**
     * S_G per window for integer pixel positions (raw events, rounded output). Same result as the double
     * overload at the same integer positions, but uses one precomputed kernel.
     */
    public SharpnessSeries compute(TimeWindows windows, int[] xPx, int[] yPx) {
        checkLength(windows, xPx.length, yPx.length);
        int k = windows.windowCount();
        double[] values = new double[k];
        long used = 0;
        long off = 0;
        for (int w = 0; w < k; w++) {
            splat.beginWindow();
            for (int p = windows.windowStart(w), end = windows.windowEnd(w); p < end; p++) {
                int i = windows.eventIndex(p);
                if (splat.addAtCentre(xPx[i], yPx[i])) {
                    used++;
                } else {
                    off++;
                }
            }
            if (splat.sweepIsCheaper()) {
                splat.beginSweep();
                for (int p = windows.windowStart(w), end = windows.windowEnd(w); p < end; p++) {
                    int i = windows.eventIndex(p);
                    splat.sweepAtCentre(xPx[i], yPx[i]);
                }
                values[w] = splat.sweptValue();
            } else {
                values[w] = splat.finishWindow();
            }
        }
        return new SharpnessSeries(windows.originUs(), windows.windowUs(), values, used, off);
    }

    private static void checkLength(TimeWindows windows, int xLength, int yLength) {
        if (xLength < windows.eventCount() || yLength < windows.eventCount()) {
            throw new IllegalArgumentException("position arrays shorter than the " + windows.eventCount() + " events");
        }
    }
}

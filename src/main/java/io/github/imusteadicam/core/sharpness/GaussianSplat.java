package io.github.imusteadicam.core.sharpness;

import java.util.Arrays;

/**
 * The Gaussian-splat sharpness kernel S_G of one window of events: every event is drawn as a unit-mass
 * 2-D Gaussian (sigma {@link #sigmaPx()}) integrated over each pixel, and {@code S_G = sum_x I(x)^2 / sum_x I(x)}.
 * Unlike counting events per rounded pixel, S_G moves smoothly with sub-pixel positions, so it rewards
 * real alignment and not the accident of two events rounding to the same pixel. The metrics' evaluator
 * and the self-calibration's objective both use this one kernel.
 *
 * <p>Pixel k spans {@code [k - 0.5, k + 0.5)} (integer coordinates are pixel centres). An event at
 * {@code (x, y)} gives pixel (i, j) the weight {@code wx(i) * wy(j)}, with
 * {@code wx(i) = [Phi(clip((i + 0.5 - x)/sigma)) - Phi(clip((i - 0.5 - x)/sigma))] / [Phi(4) - Phi(-4)]}
 * and {@code clip} to [-4, 4]: the Gaussian truncated at +-4 sigma and renormalised so every event adds
 * exactly 1 (to rounding). The canvas is the sensor plus {@code marginPx} on every side, so events warped
 * off the array still count; an event whose +-4 sigma footprint does not fit entirely inside the canvas
 * (or whose position is not finite) is not drawn ({@link #add} returns false).
 *
 * <p>Use per window: {@link #beginWindow}, {@link #add} each event, then either {@link #finishWindow}, or,
 * when {@link #sweepIsCheaper} (short windows on a large canvas), {@link #beginSweep}, {@link #sweep} each
 * event again and {@link #sweptValue}. {@link #windowValue} does all of it for float arrays.
 *
 * <p>Cost: separable weights, footprint + 1 CDF values per axis per event (10 for sigma 1, sharing one
 * node offset via {@link NormalCdf#cdfRun}), then footprint^2 additions. One instance owns its canvas
 * and scratch arrays (allocated once); nothing is allocated per event; it is not thread-safe.
 */
public final class GaussianSplat {
    public static final double DEFAULT_SIGMA_PX = 1.0;
    public static final int DEFAULT_MARGIN_PX = 64;
    /** Truncation of the splat, in sigmas. */
    public static final double TRUNCATION_SIGMAS = 4.0;

    private final int sensorWidthPx;
    private final int sensorHeightPx;
    private final int marginPx;
    private final double sigmaPx;
    private final double invSigma;
    private final double reachPx;
    private final int canvasWidthPx;
    private final double[] canvas;
    private final double[] wx;
    private final double[] wy;
    /** Phi(-4) and Phi(4): the clipped outer edges of every footprint. */
    private final double cdfLow;
    private final double cdfHigh;
    /** 1 / (Phi(4) - Phi(-4)) squared, applied once per event to the y weights. */
    private final double norm2;
    /** Weights for an event exactly at a pixel centre (the int overload), already normalised. */
    private final double[] centreKernel;
    private final int centreKernelLo;

    // Bounding box of the pixels touched in the current window, in canvas coordinates (inclusive).
    private int boxX0;
    private int boxX1;
    private int boxY0;
    private int boxY1;
    private int drawn;
    // Sums of the current window when it is cleared by revisiting its events instead of its bounding box.
    private double sweptSum;
    private double sweptSumSq;

    /** Sigma 1 px, margin 64 px. */
    public GaussianSplat(int sensorWidthPx, int sensorHeightPx) {
        this(sensorWidthPx, sensorHeightPx, DEFAULT_MARGIN_PX, DEFAULT_SIGMA_PX);
    }

    public GaussianSplat(int sensorWidthPx, int sensorHeightPx, int marginPx, double sigmaPx) {
        if (sensorWidthPx <= 0 || sensorHeightPx <= 0 || marginPx < 0) {
            throw new IllegalArgumentException("bad canvas: " + sensorWidthPx + "x" + sensorHeightPx + " margin " + marginPx);
        }
        if (!(sigmaPx >= 0.05 && sigmaPx <= 16)) {
            throw new IllegalArgumentException("sigmaPx must be in [0.05, 16], got " + sigmaPx);
        }
        this.sensorWidthPx = sensorWidthPx;
        this.sensorHeightPx = sensorHeightPx;
        this.marginPx = marginPx;
        this.sigmaPx = sigmaPx;
        this.invSigma = 1.0 / sigmaPx;
        this.reachPx = TRUNCATION_SIGMAS * sigmaPx;
        this.canvasWidthPx = sensorWidthPx + 2 * marginPx;
        int canvasHeightPx = sensorHeightPx + 2 * marginPx;
        this.canvas = new double[Math.multiplyExact(canvasWidthPx, canvasHeightPx)];
        int maxFootprint = (int) Math.floor(2 * reachPx) + 2;
        this.wx = new double[maxFootprint];
        this.wy = new double[maxFootprint];
        this.cdfLow = NormalCdf.cdf(-TRUNCATION_SIGMAS);
        this.cdfHigh = NormalCdf.cdf(TRUNCATION_SIGMAS);
        double norm = 1.0 / (cdfHigh - cdfLow);
        this.norm2 = norm * norm;
        this.centreKernelLo = firstPixel(0.0);
        int len = weights(0.0, centreKernelLo, wx);
        this.centreKernel = new double[len];
        for (int j = 0; j < len; j++) {
            centreKernel[j] = wx[j] * norm;
        }
        beginWindow();
    }

    public int sensorWidthPx() {
        return sensorWidthPx;
    }

    public int sensorHeightPx() {
        return sensorHeightPx;
    }

    public int marginPx() {
        return marginPx;
    }

    public double sigmaPx() {
        return sigmaPx;
    }

    /**
     * S_G of the events {@code from..to-1} at sub-pixel positions (x, y): one whole window; NaN
     * when none was drawn.
     */
    public double windowValue(float[] xPx, float[] yPx, int from, int to) {
        beginWindow();
        for (int i = from; i < to; i++) {
            add(xPx[i], yPx[i]);
        }
        if (sweepIsCheaper()) {
            beginSweep();
            for (int i = from; i < to; i++) {
                sweep(xPx[i], yPx[i]);
            }
            return sweptValue();
        }
        return finishWindow();
    }

    /** Starts a window (the canvas is clear). */
    public void beginWindow() {
        boxX0 = Integer.MAX_VALUE;
        boxY0 = Integer.MAX_VALUE;
        boxX1 = Integer.MIN_VALUE;
        boxY1 = Integer.MIN_VALUE;
        drawn = 0;
    }

    /** Events drawn since {@link #beginWindow}. */
    public int drawn() {
        return drawn;
    }

    /** First pixel whose extent overlaps [x - reach, x + reach]. */
    private int firstPixel(double xPx) {
        return (int) Math.floor(xPx - reachPx + 0.5);
    }

    /**
     * Unnormalised pixel weights from pixel {@code lo} on; returns how many. The first pixel's lower edge
     * is at or below x - reach and the last pixel's upper edge at or above x + reach, so those two edges
     * clip to exactly -4 and +4 sigma and only the interior edges need the CDF.
     */
    private int weights(double xPx, int lo, double[] out) {
        int hi = (int) Math.floor(xPx + reachPx + 0.5);
        int len = hi - lo + 1;
        // Interior edges lo + 0.5 .. hi - 0.5 lie within (-4, 4] sigma; CDF values go to out[0 .. len-2].
        NormalCdf.cdfRun((lo + 0.5 - xPx) * invSigma, invSigma, len - 1, out);
        double prev = cdfLow;
        for (int j = 0; j < len - 1; j++) {
            double c = out[j];
            out[j] = c - prev;
            prev = c;
        }
        out[len - 1] = cdfHigh - prev;
        return len;
    }

    /**
     * Whether a footprint with these (floored) bounds lies inside the canvas: tested in double, before
     * any cast, so that NaN (which fails every comparison) and huge positions are refused.
     */
    private boolean fits(double loX, double hiX, double loY, double hiY) {
        return loX >= -marginPx && hiX <= sensorWidthPx - 1 + marginPx
                && loY >= -marginPx && hiY <= sensorHeightPx - 1 + marginPx;
    }

    /** Draws an event at a sub-pixel position; false (nothing drawn) when its footprint leaves the canvas. */
    public boolean add(double xPx, double yPx) {
        double loX = Math.floor(xPx - reachPx + 0.5);
        double hiX = Math.floor(xPx + reachPx + 0.5);
        double loY = Math.floor(yPx - reachPx + 0.5);
        double hiY = Math.floor(yPx + reachPx + 0.5);
        if (!fits(loX, hiX, loY, hiY)) {
            return false;
        }
        int x0 = (int) loX;
        int y0 = (int) loY;
        int nx = weights(xPx, x0, wx);
        int ny = weights(yPx, y0, wy);
        int cx0 = x0 + marginPx;
        int cy0 = y0 + marginPx;
        for (int r = 0; r < ny; r++) {
            double wr = wy[r] * norm2;
            int base = (cy0 + r) * canvasWidthPx + cx0;
            for (int c = 0; c < nx; c++) {
                canvas[base + c] += wr * wx[c];
            }
        }
        growBox(cx0, cx0 + nx - 1, cy0, cy0 + ny - 1);
        drawn++;
        return true;
    }

    /** Draws an event at a pixel centre with the precomputed kernel (same result as {@link #add} there). */
    public boolean addAtCentre(int xPx, int yPx) {
        int len = centreKernel.length;
        long x0 = (long) xPx + centreKernelLo;
        long y0 = (long) yPx + centreKernelLo;
        if (x0 < -marginPx || x0 + len - 1 > sensorWidthPx - 1 + marginPx
                || y0 < -marginPx || y0 + len - 1 > sensorHeightPx - 1 + marginPx) {
            return false;
        }
        int cx0 = (int) x0 + marginPx;
        int cy0 = (int) y0 + marginPx;
        double[] kernel = centreKernel;
        for (int r = 0; r < len; r++) {
            double wr = kernel[r];
            int base = (cy0 + r) * canvasWidthPx + cx0;
            for (int c = 0; c < len; c++) {
                canvas[base + c] += wr * kernel[c];
            }
        }
        growBox(cx0, cx0 + len - 1, cy0, cy0 + len - 1);
        drawn++;
        return true;
    }

    /**
     * Whether revisiting the window's footprints (about footprint^2 reads per drawn event) costs less than
     * scanning the bounding box: true for sparse windows on large canvases (short windows, big sensors).
     */
    public boolean sweepIsCheaper() {
        if (boxX1 < boxX0) {
            return false;
        }
        long box = (long) (boxX1 - boxX0 + 1) * (boxY1 - boxY0 + 1);
        long footprint = wx.length;
        return box > 2 * footprint * footprint * drawn;
    }

    /** Starts clearing the window by revisiting its events ({@link #sweep}). */
    public void beginSweep() {
        sweptSum = 0;
        sweptSumSq = 0;
    }

    /** Adds the footprint of a sub-pixel event to the sums and clears it (each pixel is counted once). */
    public void sweep(double xPx, double yPx) {
        double loX = Math.floor(xPx - reachPx + 0.5);
        double hiX = Math.floor(xPx + reachPx + 0.5);
        double loY = Math.floor(yPx - reachPx + 0.5);
        double hiY = Math.floor(yPx + reachPx + 0.5);
        if (!fits(loX, hiX, loY, hiY)) {
            return; // was not drawn
        }
        sweepBox((int) loX, (int) hiX, (int) loY, (int) hiY);
    }

    /** As {@link #sweep(double, double)} for an event drawn with {@link #addAtCentre}. */
    public void sweepAtCentre(int xPx, int yPx) {
        int len = centreKernel.length;
        double x0 = (double) xPx + centreKernelLo;
        double y0 = (double) yPx + centreKernelLo;
        if (x0 < -marginPx || x0 + len - 1 > sensorWidthPx - 1 + marginPx
                || y0 < -marginPx || y0 + len - 1 > sensorHeightPx - 1 + marginPx) {
            return;
        }
        sweepBox((int) x0, (int) x0 + len - 1, (int) y0, (int) y0 + len - 1);
    }

    private void sweepBox(int x0, int x1, int y0, int y1) {
        for (int y = y0; y <= y1; y++) {
            int base = (y + marginPx) * canvasWidthPx + marginPx;
            for (int x = x0; x <= x1; x++) {
                double v = canvas[base + x];
                if (v != 0) {
                    sweptSum += v;
                    sweptSumSq += v * v;
                    canvas[base + x] = 0;
                }
            }
        }
    }

    /** S_G of the swept window (the canvas is clear again); NaN if nothing was drawn. */
    public double sweptValue() {
        return sweptSum > 0 ? sweptSumSq / sweptSum : Double.NaN;
    }

    private void growBox(int x0, int x1, int y0, int y1) {
        if (x0 < boxX0) {
            boxX0 = x0;
        }
        if (x1 > boxX1) {
            boxX1 = x1;
        }
        if (y0 < boxY0) {
            boxY0 = y0;
        }
        if (y1 > boxY1) {
            boxY1 = y1;
        }
    }

    /** S_G of the window drawn so far, clearing the canvas; NaN if nothing was drawn. */
    public double finishWindow() {
        if (boxX1 < boxX0) {
            return Double.NaN;
        }
        double sum = 0;
        double sumSq = 0;
        for (int y = boxY0; y <= boxY1; y++) {
            int from = y * canvasWidthPx + boxX0;
            int to = y * canvasWidthPx + boxX1 + 1;
            for (int i = from; i < to; i++) {
                double v = canvas[i];
                sum += v;
                sumSq += v * v;
            }
            Arrays.fill(canvas, from, to, 0.0);
        }
        beginWindow();
        return sum > 0 ? sumSq / sum : Double.NaN;
    }
}

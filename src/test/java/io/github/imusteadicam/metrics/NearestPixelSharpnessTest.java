package io.github.imusteadicam.metrics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class NearestPixelSharpnessTest {
    private static final long WINDOW_US = 10_000;

    @Test
    void handComputedCounts() {
        // Window 0: 3 events in (5,5), 1 in (6,5): (9 + 1) / 4 = 2.5.
        // Window 1: 2 events in (5,5), 1 in (7,7), 1 in (8,8): (4 + 1 + 1) / 4 = 1.5.
        long[] t = {0, 1, 2, 3, 10_000, 10_001, 10_002, 19_999};
        int[] x = {5, 5, 5, 6, 5, 5, 7, 8};
        int[] y = {5, 5, 5, 5, 5, 5, 7, 8};
        TimeWindows w = TimeWindows.of(t, t.length, WINDOW_US);
        assertEquals(2, w.windowCount());
        SharpnessSeries s = new NearestPixelSharpness(20, 20).compute(w, x, y);
        assertEquals(2.5, s.valueAt(0), 0);
        assertEquals(1.5, s.valueAt(1), 0); // counts from window 0 were cleared
        assertEquals(2.0, s.mean(), 0);
        assertEquals(8, s.eventsUsed());
    }

    @Test
    void subPixelPositionsRoundToTheNearestPixel() {
        // floor(v + 0.5): 5.49 -> 5, 5.5 -> 6, -0.5 -> 0, -0.51 -> -1.
        long[] t = {0, 1, 2, 3, 9_999};
        double[] x = {5.0, 5.49, 5.5, -0.5, -0.51};
        double[] y = {0, 0.2, -0.2, 0.4, 0.1};
        // Pixels: (5,0) (5,0) (6,0) (0,0) (-1,0): (4 + 1 + 1 + 1) / 5 = 1.4.
        TimeWindows w = TimeWindows.of(t, t.length, WINDOW_US);
        assertEquals(1.4, new NearestPixelSharpness(20, 20).compute(w, x, y).mean(), 1e-15);
        float[] xf = {5.0f, 5.49f, 5.5f, -0.5f, -0.51f};
        float[] yf = {0, 0.2f, -0.2f, 0.4f, 0.1f};
        assertEquals(1.4, new NearestPixelSharpness(20, 20).compute(w, xf, yf).mean(), 1e-15);
    }

    @Test
    void eventsBeyondTheCanvasAreCounted() {
        // Sensor 20 x 20, margin 10: canvas pixels -10 .. 29.
        long[] t = {0, 1, 2, 3, 4, 9_999};
        double[] x = {-10.4, -10.6, 29.4, 29.6, Double.NaN, 3};
        double[] y = {0, 0, 0, 0, 0, 1e12};
        SharpnessSeries s = new NearestPixelSharpness(20, 20, 10).compute(TimeWindows.of(t, 6, WINDOW_US), x, y);
        assertEquals(2, s.eventsUsed());
        assertEquals(4, s.offCanvasEvents());
        int[] xi = {-10, -11, 29, 30, Integer.MAX_VALUE, Integer.MIN_VALUE};
        int[] yi = {0, 0, 0, 0, 0, 0};
        SharpnessSeries si = new NearestPixelSharpness(20, 20, 10).compute(TimeWindows.of(t, 6, WINDOW_US), xi, yi);
        assertEquals(2, si.eventsUsed());
        assertEquals(4, si.offCanvasEvents());
    }

    /**
     * Rounding can make S rise under a blur that S_G sees. 100 sharp points sit on a pixel edge: each is
     * 500 events at x = c + 0.49 and 500 at c + 0.51 (0.02 px apart). Rounding splits every point over two
     * pixels: S = (500^2 + 500^2) / 1000 = 500. Now blur them: every event moves left by its own offset
     * u_j = 0.5 (j + 0.5) / 500, j = 0..499, spreading each point over 0.5 px. The c + 0.49 events land in
     * [c - 0.01, c + 0.49] and all round to c; of the c + 0.51 events only those with u_j < 0.01 (j <= 9)
     * stay at c + 1. So S = (990^2 + 10^2) / 1000 = 980.2: +96 %, for a blurrier image. S_G instead drops:
     * the spread adds variance 1/48 px^2 in x to the effective 1 + 1/12 of the splat, so
     * S_G ratio ~ sqrt((1 + 1/12) / (1 + 1/12 + 1/48)) = 0.9905.
     */
    @Test
    void roundingMakesSRiseWhileSgFallsUnderBlur() {
        int points = 100;
        int half = 500;
        int n = points * 2 * half;
        double[] sharpX = new double[n];
        double[] blurX = new double[n];
        double[] y = new double[n];
        for (int p = 0; p < points; p++) {
            double c = 20 + 30 * (p % 10);
            double cy = 20 + 24 * (p / 10);
            for (int j = 0; j < half; j++) {
                double u = 0.5 * (j + 0.5) / half;
                int a = p * 2 * half + 2 * j;
                sharpX[a] = c + 0.49;
                sharpX[a + 1] = c + 0.51;
                blurX[a] = c + 0.49 - u;
                blurX[a + 1] = c + 0.51 - u;
                y[a] = cy;
                y[a + 1] = cy;
            }
        }
        long[] t = new long[n];
        for (int i = 0; i < n; i++) {
            t[i] = (long) i * (WINDOW_US - 1) / (n - 1);
        }
        TimeWindows w = TimeWindows.of(t, n, WINDOW_US);
        assertEquals(1, w.windowCount());

        NearestPixelSharpness s = new NearestPixelSharpness(346, 260);
        assertEquals(500.0, s.compute(w, sharpX, y).mean(), 0);
        assertEquals(980.2, s.compute(w, blurX, y).mean(), 1e-9);

        GaussianSharpness sg = new GaussianSharpness(346, 260);
        double ratio = sg.compute(w, blurX, y).mean() / sg.compute(w, sharpX, y).mean();
        assertTrue(ratio < 1, "S_G must fall, ratio " + ratio);
        assertEquals(Math.sqrt((1 + 1.0 / 12) / (1 + 1.0 / 12 + 1.0 / 48)), ratio, 1e-3);
    }
}

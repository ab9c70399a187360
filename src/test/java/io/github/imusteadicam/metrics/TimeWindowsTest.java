package io.github.imusteadicam.metrics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.Random;
import org.junit.jupiter.api.Test;

class TimeWindowsTest {

    private static long[] every10Us(long fromUs, long toUs) {
        int n = (int) ((toUs - fromUs) / 10) + 1;
        long[] t = new long[n];
        for (int i = 0; i < n; i++) {
            t[i] = fromUs + 10L * i;
        }
        return t;
    }

    @Test
    void threeAndAHalfWindowsGiveFour() {
        // Data from 1 000 000 to 1 035 000 us: the last window [1 030 000, 1 040 000) holds 5 000 us of
        // data, exactly half a window, so it is kept.
        long[] t = every10Us(1_000_000, 1_035_000);
        TimeWindows w = TimeWindows.of(t, t.length, 10_000);
        assertEquals(4, w.windowCount());
        assertEquals(1_000_000, w.originUs());
        assertEquals(1000, w.windowEnd(0) - w.windowStart(0));
        assertEquals(501, w.windowEnd(3) - w.windowStart(3));
        assertEquals(t.length, w.eventsInWindows());
    }

    @Test
    void lessThanHalfALastWindowIsDropped() {
        long[] t = every10Us(0, 34_990); // last window holds 4 990 us < 5 000
        TimeWindows w = TimeWindows.of(t, t.length, 10_000);
        assertEquals(3, w.windowCount());
        assertEquals(3000, w.eventsInWindows());
        assertEquals(t.length, w.eventCount());
    }

    @Test
    void shortRecordingGivesNoWindow() {
        long[] t = every10Us(500, 4_990);
        assertEquals(0, TimeWindows.of(t, t.length, 10_000).windowCount());
        assertEquals(0, TimeWindows.of(new long[0], 0, 10_000).windowCount());
        assertEquals(1, TimeWindows.of(every10Us(500, 5_500), 501, 10_000).windowCount());
        assertThrows(IllegalArgumentException.class, () -> TimeWindows.of(t, t.length, 0));
    }

    @Test
    void unorderedInputGivesTheSameWindowsAndValues() {
        long[] t = every10Us(0, 35_000);
        int n = t.length;
        double[] x = new double[n];
        double[] y = new double[n];
        Random r = new Random(2);
        for (int i = 0; i < n; i++) {
            x[i] = 100 + 10 * Math.sin(i * 0.01) + r.nextGaussian();
            y[i] = 80 + r.nextGaussian();
        }
        // Shuffle events (with their positions) out of time order.
        long[] ts = t.clone();
        double[] xs = x.clone();
        double[] ys = y.clone();
        for (int i = n - 1; i > 0; i--) {
            int j = r.nextInt(i + 1);
            long tt = ts[i];
            ts[i] = ts[j];
            ts[j] = tt;
            double xx = xs[i];
            xs[i] = xs[j];
            xs[j] = xx;
            double yy = ys[i];
            ys[i] = ys[j];
            ys[j] = yy;
        }
        TimeWindows ordered = TimeWindows.of(t, n, 10_000);
        TimeWindows shuffled = TimeWindows.of(ts, n, 10_000);
        assertEquals(4, shuffled.windowCount());
        for (int k = 0; k < 4; k++) {
            assertEquals(ordered.windowEnd(k) - ordered.windowStart(k), shuffled.windowEnd(k) - shuffled.windowStart(k));
        }
        GaussianSharpness sg = new GaussianSharpness(346, 260);
        SharpnessSeries a = sg.compute(ordered, x, y);
        SharpnessSeries b = sg.compute(shuffled, xs, ys);
        for (int k = 0; k < 4; k++) {
            assertEquals(a.valueAt(k), b.valueAt(k), 1e-12 * a.valueAt(k)); // only summation order differs
        }
        NearestPixelSharpness s = new NearestPixelSharpness(346, 260);
        assertEquals(s.compute(ordered, x, y), s.compute(shuffled, xs, ys));
    }

    @Test
    void emptyMiddleWindowIsNaNAndSkippedInTheMean() {
        long[] t = {0, 1, 25_000, 25_001}; // window 1 ([10, 20) ms) is empty; window 2 has 5 ms of data
        double[] x = {50, 50, 50, 80};
        double[] y = {50, 50, 50, 50};
        TimeWindows w = TimeWindows.of(t, 4, 10_000);
        assertEquals(3, w.windowCount());
        SharpnessSeries s = new NearestPixelSharpness(346, 260).compute(w, x, y);
        assertEquals(2.0, s.valueAt(0), 0);
        assertEquals(Double.NaN, s.valueAt(1));
        assertEquals(1.0, s.valueAt(2), 0);
        assertEquals(1.5, s.mean(), 0);
        assertEquals(2, s.validWindows());
    }
}

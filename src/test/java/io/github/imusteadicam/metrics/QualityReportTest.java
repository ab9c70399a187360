package io.github.imusteadicam.metrics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.imusteadicam.core.EventBatch;
import org.junit.jupiter.api.Test;

class QualityReportTest {

    @Test
    void offArrayFraction() {
        assertEquals(0.25, OffArrayFraction.of(1, 4), 0);
        assertEquals(0.0, OffArrayFraction.of(0, 4), 0);
        assertTrue(Double.isNaN(OffArrayFraction.of(0, 0)));
        assertThrows(IllegalArgumentException.class, () -> OffArrayFraction.of(5, 4));
        EventBatch b = new EventBatch(4);
        for (int i = 0; i < 4; i++) {
            b.add(i, i, i, true);
        }
        b.flags[1] = EventBatch.FLAG_OFF_ARRAY;
        b.flags[3] = EventBatch.FLAG_OFF_ARRAY;
        assertEquals(2, OffArrayFraction.countFlagged(b));
    }

    @Test
    void bundlesTheNumbersAndPrintsAlignedColumns() {
        // Window 0: raw 4 events at two far points, stabilized all at one point; window 1 identical.
        long[] t = {0, 1, 2, 3, 10_000, 10_001, 19_999};
        double[] rawX = {50, 50, 80, 80, 50, 60, 70};
        double[] stabX = {50, 50, 50, 50, 50, 60, 70};
        double[] y = {50, 50, 50, 50, 50, 50, 50};
        TimeWindows w = TimeWindows.of(t, t.length, 10_000);
        GaussianSharpness sg = new GaussianSharpness(346, 260);
        NearestPixelSharpness s = new NearestPixelSharpness(346, 260);
        ResidualStats res = ResidualStats.compute(stabX, y, stabX, y, t.length, null);
        QualityReport q = QualityReport.of(res, sg.compute(w, rawX, y), sg.compute(w, stabX, y),
                s.compute(w, rawX, y), s.compute(w, stabX, y), 1, 8);
        assertEquals(1.5, q.gaussianGain(), 1e-9);
        assertEquals((2.0 + 1.0) / 2, q.nearestRaw(), 0); // window 0: (4+4)/4, window 1: 1
        assertEquals((4.0 + 1.0) / 2, q.nearestStabilized(), 0);
        assertEquals(0.125, q.offArrayFraction(), 0);
        String text = q.toString();
        String[] lines = text.split("\\R");
        assertEquals(6, lines.length, text);
        assertTrue(lines[0].startsWith("quality over 2 windows of 10.0 ms"), text);
        assertTrue(lines[2].contains("gain x1.5000"), text);
        assertTrue(lines[4].contains("12.500 %"), text);
        assertTrue(lines[5].contains("median 0.00 px"), text);
        // Columns line up: "before"/"after" headers end where the numbers end.
        assertEquals(lines[1].indexOf("before") + "before".length(), lines[2].indexOf("   gain") - 13);
        assertEquals(lines[1].length(), lines[2].indexOf("   gain"));

        QualityReport noTruth = QualityReport.of(null, sg.compute(w, rawX, y), sg.compute(w, rawX, y),
                s.compute(w, rawX, y), s.compute(w, rawX, y), 0, 8);
        assertEquals(1.0, noTruth.gaussianGain(), 0);
        assertTrue(noTruth.toString().contains("n/a (no ground truth)"));
    }
}

package io.github.imusteadicam.metrics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class ResidualStatsTest {

    @Test
    void statisticsOfHandMadeResiduals() {
        // Truth at the origin, output along x: residuals 1, 2, 3, 4, 10.
        double[] outX = {1, 2, 3, 4, 10};
        double[] outY = new double[5];
        double[] truth = new double[5];
        ResidualStats s = ResidualStats.compute(outX, outY, truth, truth, 5, null);
        assertEquals(5, s.count());
        assertEquals(3.0, s.medianPx(), 0); // rank ceil(2.5) = 3
        assertEquals(10.0, s.p95Px(), 0); // rank ceil(4.75) = 5
        assertEquals(10.0, s.maxPx(), 0);
        assertEquals(4.0, s.biasXPx(), 1e-15); // (1+2+3+4+10)/5
        assertEquals(0.0, s.biasYPx(), 0);
        assertEquals(Math.sqrt(130.0 / 5), s.rmsPx(), 1e-15);
        assertEquals("median 3.00 px, p95 10.00 px, max 10.00 px, bias (+4.00, +0.00) px, rms 5.10 px, n=5", s.toString());
    }

    @Test
    void residualIsEuclideanAndBiasIsSigned() {
        // 3-4-5 triangles in opposite directions: residual 5 each, bias cancels.
        double[] outX = {3, -3};
        double[] outY = {4, -4};
        double[] truthX = {0, 0};
        double[] truthY = {0, 0};
        ResidualStats s = ResidualStats.compute(outX, outY, truthX, truthY, 2, null);
        assertEquals(5.0, s.medianPx(), 0);
        assertEquals(5.0, s.maxPx(), 0);
        assertEquals(5.0, s.rmsPx(), 1e-15);
        assertEquals(0.0, s.biasXPx(), 0);
        assertEquals(0.0, s.biasYPx(), 0);
        // One-sided: bias (+3, +4) px.
        ResidualStats one = ResidualStats.compute(outX, outY, truthX, truthY, 1, null);
        assertEquals(3.0, one.biasXPx(), 0);
        assertEquals(4.0, one.biasYPx(), 0);
    }

    @Test
    void nearestRankPercentileOnSmallArrays() {
        double[] four = {1, 2, 3, 4};
        assertEquals(2.0, Percentiles.nearestRank(four, 4, 50), 0); // lower middle, not 2.5
        assertEquals(4.0, Percentiles.nearestRank(four, 4, 95), 0); // ceil(3.8) = 4
        assertEquals(1.0, Percentiles.nearestRank(four, 4, 25), 0); // ceil(1.0) = 1
        assertEquals(2.0, Percentiles.nearestRank(four, 4, 25.01), 0);
        assertEquals(4.0, Percentiles.nearestRank(four, 4, 100), 0);
        assertEquals(1.0, Percentiles.nearestRank(four, 4, 1e-9), 0);

        double[] twenty = new double[20];
        for (int i = 0; i < 20; i++) {
            twenty[i] = i + 1;
        }
        // 95 % of 20 is exactly rank 19; a naive 0.95 * 20 = 19.000000000000004 would give 20.
        assertEquals(19.0, Percentiles.nearestRank(twenty, 20, 95), 0);
        assertEquals(10.0, Percentiles.nearestRank(twenty, 20, 50), 0);

        double[] hundred = new double[100];
        for (int i = 0; i < 100; i++) {
            hundred[i] = i + 1;
        }
        assertEquals(95.0, Percentiles.nearestRank(hundred, 100, 95), 0);
        assertEquals(50.0, Percentiles.nearestRank(hundred, 100, 50), 0);
        assertTrue(Double.isNaN(Percentiles.nearestRank(hundred, 0, 50)));
        assertThrows(IllegalArgumentException.class, () -> Percentiles.nearestRank(four, 4, 0));
    }

    @Test
    void unsortedInputIsSortedOnACopy() {
        double[] outX = {10, 4, 1, 3, 2};
        double[] zeros = new double[5];
        ResidualStats s = ResidualStats.compute(outX, zeros, zeros, zeros, 5, null);
        assertEquals(3.0, s.medianPx(), 0);
        assertEquals(10.0, s.maxPx(), 0);
        assertEquals(10.0, outX[0], 0); // input untouched
    }

    @Test
    void maskSelectsEvents() {
        double[] outX = {1, 2, 3, 4, 100};
        double[] zeros = new double[5];
        byte[] mask = {1, 1, 1, 1, 0}; // the outlier is off-array, not kept
        ResidualStats s = ResidualStats.compute(outX, zeros, zeros, zeros, 5, mask);
        assertEquals(4, s.count());
        assertEquals(2.0, s.medianPx(), 0);
        assertEquals(4.0, s.p95Px(), 0);
        assertEquals(4.0, s.maxPx(), 0);
        assertEquals(2.5, s.biasXPx(), 0);
        // Any non-zero byte selects.
        byte[] odd = {0, 5, 0, -1, 0};
        ResidualStats t = ResidualStats.compute(outX, zeros, zeros, zeros, 5, odd);
        assertEquals(2, t.count());
        assertEquals(3.0, t.biasXPx(), 0);
    }

    @Test
    void emptySelectionGivesNaN() {
        double[] x = {1};
        ResidualStats s = ResidualStats.compute(x, x, x, x, 1, new byte[] {0});
        assertEquals(0, s.count());
        assertTrue(Double.isNaN(s.medianPx()));
        assertTrue(Double.isNaN(s.biasXPx()));
        assertEquals("no events, n=0", s.toString());
    }

    @Test
    void floatAndIntOverloadsAgreeWithDouble() {
        double[] truthX = {0.25, 1.5, 2.75, -3.0};
        double[] truthY = {0.5, -1.25, 2.0, 4.0};
        int[] outXi = {0, 2, 3, -3};
        int[] outYi = {1, -1, 2, 5};
        double[] outXd = new double[4];
        double[] outYd = new double[4];
        float[] outXf = new float[4];
        float[] outYf = new float[4];
        for (int i = 0; i < 4; i++) {
            outXd[i] = outXi[i];
            outYd[i] = outYi[i];
            outXf[i] = outXi[i];
            outYf[i] = outYi[i];
        }
        ResidualStats d = ResidualStats.compute(outXd, outYd, truthX, truthY, 4, null);
        assertEquals(d, ResidualStats.compute(outXi, outYi, truthX, truthY, 4, null));
        assertEquals(d, ResidualStats.compute(outXf, outYf, truthX, truthY, 4, null, new double[4]));
        // Residuals: hypot(0.25, 0.5), hypot(0.5, 0.25), hypot(0.25, 0), hypot(0, 1).
        assertEquals(Math.sqrt(0.3125), d.medianPx(), 1e-15); // sorted 0.25, 0.559, 0.559, 1
        assertEquals(1.0, d.maxPx(), 0);
        assertEquals((-0.25 + 0.5 + 0.25 + 0) / 4, d.biasXPx(), 1e-15);
        assertEquals((0.5 + 0.25 + 0 + 1) / 4, d.biasYPx(), 1e-15);
    }
}

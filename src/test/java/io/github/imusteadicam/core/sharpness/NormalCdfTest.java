package io.github.imusteadicam.core.sharpness;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

public class NormalCdfTest {

    /** erf from the all-positive series 2/sqrt(pi) e^{-x^2} sum 2^n x^{2n+1}/(2n+1)!!: no cancellation. */
    public static double referenceErf(double x) {
        double ax = Math.abs(x);
        double term = ax;
        double sum = ax;
        for (int n = 1; n < 400 && term > 1e-20 * sum; n++) {
            term *= 2 * ax * ax / (2 * n + 1);
            sum += term;
        }
        double v = 2 / Math.sqrt(Math.PI) * Math.exp(-ax * ax) * sum;
        return x < 0 ? -v : v;
    }

    @Test
    void erfMatchesPublishedValues() {
        // Reference values: correctly rounded double erf (C library / mpmath).
        double[][] ref = {
            {0.1, 0.1124629160182849},
            {0.5, 0.5204998778130465},
            {1.0, 0.8427007929497149},
            {1.5, 0.9661051464753108},
            {2.0, 0.9953222650189527},
            {3.0, 0.9999779095030014},
        };
        for (double[] r : ref) {
            assertEquals(r[1], NormalCdf.erf(r[0]), 4e-16, "erf(" + r[0] + ")");
            assertEquals(-r[1], NormalCdf.erf(-r[0]), 4e-16, "erf(-" + r[0] + ")");
        }
        assertEquals(0.0, NormalCdf.erf(0.0), 3e-16);
    }

    @Test
    void cdfMatchesPublishedValuesIncludingTails() {
        double[][] ref = {
            {1.0, 0.8413447460685429},
            {-1.0, 0.15865525393145707},
            {1.96, 0.9750021048517795},
            {0.3, 0.6179114221889526},
            {-3.0, 0.0013498980316300957},
            {-4.0, 3.1671241833119965e-05},
            {-6.0, 9.865876450377012e-10},
            {-8.0, 6.220960574271819e-16},
        };
        for (double[] r : ref) {
            double got = NormalCdf.cdf(r[0]);
            assertEquals(r[1], got, 2e-16, "Phi(" + r[0] + ")");
            // The lower tail keeps relative precision (table summed from the far tail inwards).
            assertEquals(1.0, got / r[1], 1e-12, "relative Phi(" + r[0] + ")");
        }
        assertEquals(0.5, NormalCdf.cdf(0.0), 1e-16);
        assertEquals(0.0, NormalCdf.cdf(-20.0));
        assertEquals(1.0, NormalCdf.cdf(20.0));
        assertTrue(Double.isNaN(NormalCdf.cdf(Double.NaN)));
    }

    /**
     * The double-precision series is itself only good to about 1.5e-15 near |x| = 3.5 (exp(-x^2) amplifies
     * the rounding of x^2), so this bound is looser than the published-value checks above.
     */
    @Test
    void erfMatchesIndependentSeriesOnAFineGrid() {
        double maxErr = 0;
        for (int i = -4000; i <= 4000; i++) {
            double x = i * 0.001; // [-4, 4], covers every node phase
            maxErr = Math.max(maxErr, Math.abs(NormalCdf.erf(x) - referenceErf(x)));
        }
        assertTrue(maxErr < 2e-15, "max |erf - series| = " + maxErr);
    }

    @Test
    void cdfIsSymmetricAndMonotone() {
        double prev = 0;
        for (int i = -9500; i <= 9500; i++) {
            double z = i * 0.001;
            double c = NormalCdf.cdf(z);
            assertTrue(c >= prev, "not monotone at " + z);
            prev = c;
            assertEquals(1.0, c + NormalCdf.cdf(-z), 3e-16, "symmetry at " + z);
        }
    }

    @Test
    void cdfRunMatchesSingleCalls() {
        double[] out = new double[12];
        double[] starts = {-4.0, -3.71, -0.5, -0.0078125, 0.3, 2.9};
        double[] steps = {1.0, 0.5, 2.0, 0.3, 1.0 / 0.7}; // the last two take the per-point path
        for (double u0 : starts) {
            for (double step : steps) {
                int count = (int) Math.min(12, Math.floor((8.9 - Math.abs(u0)) / step));
                NormalCdf.cdfRun(u0, step, count, out);
                for (int j = 0; j < count; j++) {
                    assertEquals(NormalCdf.cdf(u0 + j * step), out[j], 3e-16, "u0 " + u0 + " step " + step + " j " + j);
                }
            }
        }
    }
}

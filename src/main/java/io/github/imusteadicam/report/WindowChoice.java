package io.github.imusteadicam.report;

import io.github.imusteadicam.metrics.GaussianSharpness;
import io.github.imusteadicam.metrics.SharpnessGain;
import io.github.imusteadicam.metrics.SharpnessSeries;
import io.github.imusteadicam.metrics.TimeWindows;
import java.util.Arrays;

/**
 * Where and how long the report's images are: a window long enough for the applied transform to move
 * the image by a few pixels (so a slow pan shows a difference), and the window of that length where
 * stabilization gained the most sharpness.
 */
final class WindowChoice {
    /** Image shift over the window that makes the raw blur visible at a glance. */
    static final double VISIBLE_SHIFT_PX = 5;
    /** Window lengths tried, shortest first. */
    static final long[] CANDIDATE_WINDOWS_US = {50_000, 100_000, 200_000, 300_000, 500_000, 1_000_000};

    private WindowChoice() {}

    /**
     * The shortest candidate window over which the applied transform moves some point of the array by at
     * least {@link #VISIBLE_SHIFT_PX} somewhere in the recording (translation of the centre plus roll at
     * the corners); the longest candidate that fits in half the recording if none does.
     */
    static long autoWindowUs(ReportRecording r) {
        long span = r.events > 0 ? r.t[r.events - 1] - r.t[0] : 0;
        double halfDiagonal = 0.5 * Math.hypot(r.config.camera().widthPx(), r.config.camera().heightPx());
        long chosen = CANDIDATE_WINDOWS_US[0];
        for (long w : CANDIDATE_WINDOWS_US) {
            if (w > span / 2 && w > CANDIDATE_WINDOWS_US[0]) {
                break;
            }
            chosen = w;
            if (maxShiftPx(r, w, halfDiagonal) >= VISIBLE_SHIFT_PX) {
                break;
            }
        }
        return chosen;
    }

    /** The largest change of the applied transform between two IMU samples at most {@code winUs} apart, px. */
    static double maxShiftPx(ReportRecording r, long winUs, double halfDiagonalPx) {
        double best = 0;
        int lo = 0;
        for (int i = 0; i < r.imu; i++) {
            while (r.imuT[i] - r.imuT[lo] > winUs) {
                lo++;
            }
            double dx = r.txPx[i] - r.txPx[lo];
            double dy = r.tyPx[i] - r.tyPx[lo];
            double roll = Math.toRadians(Math.abs(r.rollDeg[i] - r.rollDeg[lo])) * halfDiagonalPx;
            best = Math.max(best, Math.hypot(dx, dy) + roll);
        }
        return best;
    }

    /**
     * Start (us) of the window of {@code winUs}, among windows every half window from the first event,
     * with the largest S_G gain; the first window if no window has a gain.
     */
    static long bestGainStartUs(ReportRecording r, long winUs, GaussianSharpness gs) {
        long first = r.t[0];
        long last = r.t[r.events - 1];
        long step = Math.max(1, winUs / 2);
        long bestStart = first;
        double best = Double.NEGATIVE_INFINITY;
        for (long s = first; s == first || s + winUs <= last; s += step) {
            double g = windowGain(r, gs, s, s + winUs);
            if (g > best) {
                best = g;
                bestStart = s;
            }
        }
        return bestStart;
    }

    /** S_G gain over one window [from, to): one TimeWindows window over the events inside. */
    static double windowGain(ReportRecording r, GaussianSharpness gs, long fromUs, long toUs) {
        int i0 = EventImage.lowerBound(r.t, r.events, fromUs);
        int i1 = EventImage.lowerBound(r.t, r.events, toUs);
        int n = i1 - i0;
        if (n < 2) {
            return Double.NaN;
        }
        long[] t = Arrays.copyOfRange(r.t, i0, i1);
        TimeWindows one = TimeWindows.of(t, n, toUs - fromUs + 1);
        SharpnessSeries raw = gs.compute(one, Arrays.copyOfRange(r.rawX, i0, i1), Arrays.copyOfRange(r.rawY, i0, i1));
        SharpnessSeries out = gs.compute(one, Arrays.copyOfRange(r.subX, i0, i1), Arrays.copyOfRange(r.subY, i0, i1));
        return SharpnessGain.of(out, raw).mean();
    }

    /** Centre of the window with the largest mean gyro rate magnitude (moving average over the window). */
    static long fastestMotionCentreUs(ReportRecording r, long winUs, long fallback) {
        if (r.imu == 0) {
            return fallback;
        }
        double best = -1;
        long bestT = fallback;
        double sum = 0;
        int lo = 0;
        for (int i = 0; i < r.imu; i++) {
            sum += magnitude(r, i);
            while (r.imuT[i] - r.imuT[lo] > winUs) {
                sum -= magnitude(r, lo);
                lo++;
            }
            double mean = sum / (i - lo + 1);
            // only full windows: a few fast samples at the start must not win
            if (mean > best && r.imuT[i] - r.imuT[0] >= winUs) {
                best = mean;
                bestT = (r.imuT[i] + r.imuT[lo]) / 2;
            }
        }
        return bestT;
    }

    private static double magnitude(ReportRecording r, int i) {
        double x = r.rateDegPerS[0][i];
        double y = r.rateDegPerS[1][i];
        double z = r.rateDegPerS[2][i];
        return Math.sqrt(x * x + y * y + z * z);
    }
}

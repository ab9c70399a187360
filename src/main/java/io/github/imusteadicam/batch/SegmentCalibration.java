package io.github.imusteadicam.batch;

import io.github.imusteadicam.core.imu.AxisMapping;
import io.github.imusteadicam.core.imu.GyroCalibration;
import io.github.imusteadicam.core.imu.GyroCalibrator;
import io.github.imusteadicam.core.imu.ImuBatch;
import io.github.imusteadicam.core.imu.ImuSampleCheck;
import io.github.imusteadicam.io.RecordingChunk;
import io.github.imusteadicam.io.RecordingReader;
import java.io.IOException;
import java.util.Arrays;
import java.util.Locale;

/**
 * A stillness-checked gyro calibration over a time segment of a recording: the first pass of
 * {@code stabilize --calibrate-from}. The samples in [start, end) (relative to the first record of the
 * file) go through a {@link GyroCalibrator} in camera axes, so its thresholds decide.
 */
public final class SegmentCalibration {
    private SegmentCalibration() {}

    /** Reads {@code reader} until the segment is over; the reader is left part-way (close it). */
    public static GyroCalibration measure(RecordingReader reader, AxisMapping axes, long startUs, long endUs)
            throws IOException {
        RecordingChunk chunk = new RecordingChunk(1 << 16, 1024);
        double[] rates = new double[3 * 1024];
        int n = 0;
        long t0 = Long.MIN_VALUE;
        double[] cam = new double[3];
        boolean past = false;
        while (!past && reader.read(chunk)) {
            if (t0 == Long.MIN_VALUE) {
                t0 = firstTimestamp(chunk);
            }
            ImuBatch imu = chunk.imu;
            for (int i = 0; i < imu.size; i++) {
                long t = imu.timestampUs[i] - t0;
                if (t >= endUs) {
                    past = true;
                    break;
                }
                // the sanity policy: an unusable sample never reaches the calibrator
                if (t >= startUs && ImuSampleCheck.usable(imu.gyroXDegPerS[i], imu.gyroYDegPerS[i], imu.gyroZDegPerS[i])) {
                    if (3 * n + 3 > rates.length) {
                        rates = Arrays.copyOf(rates, rates.length * 2);
                    }
                    axes.toCamera(imu.gyroXDegPerS[i], imu.gyroYDegPerS[i], imu.gyroZDegPerS[i], cam);
                    rates[3 * n] = cam[0];
                    rates[3 * n + 1] = cam[1];
                    rates[3 * n + 2] = cam[2];
                    n++;
                }
            }
            if (chunk.events.size > 0 && chunk.events.timestampUs[chunk.events.size - 1] - t0 >= endUs && imu.size == 0) {
                past = true;
            }
        }
        if (n < 2) {
            return new GyroCalibration(false, new double[3], new double[3], 0, n, String.format(Locale.ROOT,
                    "calibration refused: the segment %.3f-%.3f s holds %d IMU sample%s (at least 2 needed)",
                    startUs / 1e6, endUs / 1e6, n, n == 1 ? "" : "s"));
        }
        return calibrate(rates, n);
    }

    /** Runs a calibrator over {@code n} camera-frame samples stored as x,y,z triples. */
    public static GyroCalibration calibrate(double[] xyz, int n) {
        GyroCalibrator cal = new GyroCalibrator(n);
        for (int i = 0; i < n; i++) {
            cal.add(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
        }
        return cal.result();
    }

    /** The earliest timestamp of a chunk's first event and first IMU sample (file order). */
    static long firstTimestamp(RecordingChunk c) {
        long t = Long.MAX_VALUE;
        if (c.events.size > 0) {
            t = c.events.timestampUs[0];
        }
        if (c.imu.size > 0) {
            t = Math.min(t, c.imu.timestampUs[0]);
        }
        for (RecordingChunk.PassThrough p : c.passThrough) {
            t = Math.min(t, p.timestampUs());
        }
        return t == Long.MAX_VALUE ? 0 : t;
    }
}

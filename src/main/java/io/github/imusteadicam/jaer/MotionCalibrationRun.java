package io.github.imusteadicam.jaer;

import io.github.imusteadicam.core.StabilizerConfig;
import io.github.imusteadicam.core.calibration.CalibrationCollector;
import io.github.imusteadicam.core.calibration.MotionCalibration;
import io.github.imusteadicam.core.calibration.MotionCalibrator;
import io.github.imusteadicam.core.calibration.OutputSharpness;
import java.util.Locale;
import java.util.concurrent.CancellationException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;

/**
 * One CalibrateFromMotion: a few seconds of events and IMU collected on jAER's filtering thread into a
 * bounded {@link CalibrationCollector}, then estimated on a background thread, never on the filtering
 * thread. The filtering thread feeds it and polls it once per packet; {@link #text()} says where it is.
 *
 * <p>Times are jAER's raw 32-bit microseconds, the same clock for events and IMU; a wrap or a rewind
 * while collecting starts the collection again.
 */
final class MotionCalibrationRun {
    /** Bounds of one collection: 10 s of a busy DAVIS346 fit, and 32 MB is the most it holds. */
    static final int MAX_EVENTS = 2_000_000;
    static final int MAX_IMU_SAMPLES = 20_000;

    private static final ExecutorService ESTIMATOR = Executors.newSingleThreadExecutor(r -> {
        Thread t = new Thread(r, "ImuSteadicam motion calibration");
        t.setDaemon(true);
        t.setPriority(Thread.MIN_PRIORITY);
        return t;
    });

    private final CalibrationCollector collector;
    private final StabilizerConfig start;
    private final long durationUs;
    private long newestUs = Long.MIN_VALUE;
    private Future<Result> future;
    private volatile double estimateProgress;
    private volatile boolean cancelled;

    /**
     * @param start the configuration in force: its camera, axis mapping, bias and delay are where the
     *     estimate starts, and the collector maps the gyro with its axis mapping
     */
    MotionCalibrationRun(StabilizerConfig start, double seconds) {
        this.start = start.copy();
        this.durationUs = Math.round(seconds * 1e6);
        collector = new CalibrationCollector(start.camera().widthPx(), start.camera().heightPx(), start.axisMapping(),
                MAX_EVENTS, MAX_IMU_SAMPLES, durationUs);
    }

    StabilizerConfig start() {
        return start;
    }

    boolean collecting() {
        return future == null;
    }

    /** One DVS event, core pixel (y down). */
    void addEvent(int timestampUs, int xPx, int yPx) {
        if (future == null) {
            restartOnRewind(timestampUs);
            collector.addEvent(timestampUs, xPx, yPx);
        }
    }

    /** One IMU sample: jAER's gyro getters (deg/s) and accelerometer (g). */
    void addImuSample(int timestampUs, double gx, double gy, double gz, double ax, double ay, double az) {
        if (future == null) {
            restartOnRewind(timestampUs);
            collector.addImuSample(timestampUs, gx, gy, gz, ax, ay, az);
        }
    }

    /** A step back by more than jAER's IMU re-delivery (a rewind, a wrap) starts the collection again. */
    private void restartOnRewind(long tUs) {
        if (newestUs != Long.MIN_VALUE && tUs < newestUs - PacketStabilizer.IMU_JUMP_US) {
            collector.clear();
            newestUs = Long.MIN_VALUE;
        }
        newestUs = Math.max(newestUs, tUs);
    }

    /** The estimate, and how sharp the collected events come out with it (null when nothing was estimated). */
    record Result(MotionCalibration calibration, OutputSharpness sharpness) {
    }

    /**
     * Hands a full collection to the background estimator; returns the result once it is there (null
     * before). Call on the filtering thread, once per packet.
     */
    Result poll() {
        if (future == null) {
            if (collector.isFull()) {
                var rec = collector.snapshot();
                future = ESTIMATOR.submit(() -> {
                    MotionCalibration m = new MotionCalibrator(MotionCalibrator.Settings.defaults())
                            .estimate(rec, start, p -> estimateProgress = p, () -> cancelled);
                    return new Result(m, m.ok() ? OutputSharpness.measure(rec, start, m.applyTo(start),
                            OutputSharpness.DEFAULT_WINDOWS_US) : null);
                });
            }
            return null;
        }
        if (!future.isDone()) {
            return null;
        }
        try {
            return future.get();
        } catch (java.util.concurrent.ExecutionException e) {
            Throwable c = e.getCause() == null ? e : e.getCause();
            throw new IllegalStateException("the estimate failed: " + c, c);
        } catch (InterruptedException | CancellationException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("the estimate was interrupted", e);
        }
    }

    /** Stops the estimate, if one runs (it polls the flag between evaluations). */
    void cancel() {
        cancelled = true;
    }

    /** Where the run is, one line for the annotation and the status. */
    String text() {
        if (future == null) {
            return String.format(Locale.ROOT, "calibrating from motion: collecting %.0f %% of %.1f s (keep moving the camera: "
                    + "pan, tilt and roll over a textured scene)", 100 * collector.progress(), durationUs * 1e-6);
        }
        return String.format(Locale.ROOT, "calibrating from motion: estimating %.0f %% (in the background)",
                100 * estimateProgress);
    }
}

package io.github.imusteadicam.bench;

import io.github.imusteadicam.core.EventBatch;
import io.github.imusteadicam.core.Stabilizer;
import io.github.imusteadicam.core.StabilizerConfig;
import io.github.imusteadicam.core.camera.LensDistortion;
import io.github.imusteadicam.core.camera.SensorPreset;
import io.github.imusteadicam.core.kinematics.IntegrationMethod;
import io.github.imusteadicam.core.warp.EventTiming;
import io.github.imusteadicam.core.warp.OutputMode;
import io.github.imusteadicam.core.warp.WarpModel;
import io.github.imusteadicam.eval.SimulatedEvaluation;
import io.github.imusteadicam.sim.SimulatedRecording;
import io.github.imusteadicam.sim.SimulationPresets;
import java.util.Random;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OperationsPerInvocation;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

/**
 * ns per event of the core warp on one thread: a 1 M-event batch with a 1 kHz IMU, warped in place
 * with per-event interpolation. Two workloads: {@code fig5}, the simulator's Fig. 5 scene (black
 * cross, camera shaken at 7 Hz with 200 deg/s peak; 1 M events take about 3.3 s), and {@code uniform},
 * 1 M events in 1 s at uniformly random pixels under the same kind of shake, where about 8 % of the
 * events leave the array (the worst case for the bounds pass). The coordinates are restored before
 * each call, outside the timing. {@code lens=dv} puts the DV fixture's lens in front (undistort by table,
 * warp, distort again).
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
@Warmup(iterations = 5, time = 1)
@Measurement(iterations = 10, time = 1)
@Fork(value = 3)
public class WarpBenchmark {
    static final int EVENTS = 1_000_000;

    @Param({"PAPER", "ROTATION"})
    public String model;

    @Param({"INTERPOLATED", "LATEST_SAMPLE"})
    public String timing;

    @Param({"0.1"})
    public double maxTimingErrorPx;

    @Param({"fig5", "uniform"})
    public String events;

    /** {@code none}: the pinhole camera; {@code dv}: the DV fixture's lens (k1 = -0.35), through LensWarp. */
    @Param({"none", "dv"})
    public String lens;

    private Stabilizer stabilizer;
    private EventBatch batch;
    private int[] pristineX;
    private int[] pristineY;

    @Setup(Level.Trial)
    public void setUp() {
        WarpModel m = WarpModel.valueOf(model);
        StabilizerConfig cfg = new StabilizerConfig(SensorPreset.DAVIS240.withLens(6.0))
                .withWarpModel(m)
                .withIntegration(m == WarpModel.PAPER ? IntegrationMethod.PER_AXIS : IntegrationMethod.QUATERNION)
                .withTiming(EventTiming.valueOf(timing))
                .withMaxTimingErrorPx(maxTimingErrorPx)
                .withLensDistortion(lens.equals("dv") ? new LensDistortion(-0.35, 0.12, 0.0005, -0.0003, 0)
                        : LensDistortion.NONE);
        stabilizer = new Stabilizer(cfg);
        if (events.equals("fig5")) {
            SimulatedRecording rec = SimulationPresets.paperFig5Shake(42, 3_600_000).collect();
            stabilizer.configure(cfg.withCamera(SimulatedEvaluation.geometryOf(rec.camera())).withBiasDegPerS(2, 0, 0));
            stabilizer.addImu(rec.imu);
            batch = new EventBatch(EVENTS);
            for (int i = 0; i < EVENTS; i++) {
                batch.addFrom(rec.events, i);
            }
        } else {
            for (long t = 0; t <= 1_000_000; t += 1000) {
                // rates whose angles oscillate about zero: +-4.5 deg pan, +-3.8 deg tilt, +-0.5 deg roll
                double c = Math.cos(2 * Math.PI * 7 * t * 1e-6);
                stabilizer.addImuSample(t, 150 * Math.sin(2 * Math.PI * 6.3 * t * 1e-6), 200 * c, 20 * c);
            }
            Random rnd = new Random(42);
            batch = new EventBatch(EVENTS);
            for (int i = 0; i < EVENTS; i++) {
                batch.add(i, rnd.nextInt(240), rnd.nextInt(180), rnd.nextBoolean());
            }
        }
        pristineX = batch.xPx.clone();
        pristineY = batch.yPx.clone();
    }

    @Setup(Level.Invocation)
    public void restore() {
        System.arraycopy(pristineX, 0, batch.xPx, 0, EVENTS);
        System.arraycopy(pristineY, 0, batch.yPx, 0, EVENTS);
        batch.size = EVENTS;
    }

    @Benchmark
    @OperationsPerInvocation(EVENTS)
    public int warpInPlace() {
        return stabilizer.warpInPlace(batch, OutputMode.FLAG);
    }

    /**
     * The batch tool's call ({@link OutputMode#COUNT_ONLY}): the same warp, off-array events counted but
     * not flagged (the file writers test the coordinates themselves). The difference to {@link #warpInPlace} is the cost of
     * the flag bytes.
     */
    @Benchmark
    @OperationsPerInvocation(EVENTS)
    public int warpCoordinatesInPlace() {
        return stabilizer.warpInPlace(batch, OutputMode.COUNT_ONLY);
    }

    /**
     * Baseline for the "within 3x of a plain array copy" target: the least memory work of a warp on
     * this batch, the x and y arrays copied whole (from the pristine copies into the batch).
     */
    @Benchmark
    @OperationsPerInvocation(EVENTS)
    public int copyCoordinates() {
        System.arraycopy(pristineX, 0, batch.xPx, 0, EVENTS);
        System.arraycopy(pristineY, 0, batch.yPx, 0, EVENTS);
        return batch.size;
    }

    /**
     * Baseline as above that also reads every timestamp, as the per-event warp does: one loop reading
     * t, x, y and writing x, y.
     */
    @Benchmark
    @OperationsPerInvocation(EVENTS)
    public long copyCoordinatesReadingTimestamps() {
        return CopyBaseline.copyReadingTimestamps(batch.timestampUs, pristineX, pristineY, batch.xPx, batch.yPx, EVENTS);
    }

    /**
     * For scale: a straightforward per-event interpolated homography (the newest IMU interval's
     * coefficients, Math.floor rounding, a division and a branch per event), as a first version would
     * be written. Not the product's code.
     */
    @Benchmark
    @OperationsPerInvocation(EVENTS)
    public int naivePerEventHomography() {
        final long[] ts = batch.timestampUs;
        final int[] xs = batch.xPx;
        final int[] ys = batch.yPx;
        final float[] c = NAIVE_C;
        final float[] d = NAIVE_D;
        int off = 0;
        for (int i = 0; i < EVENTS; i++) {
            float a = (ts[i] % 1000) * 1e-3f;
            float x = xs[i];
            float y = ys[i];
            float w = (c[6] + a * d[6]) * x + (c[7] + a * d[7]) * y + (c[8] + a * d[8]);
            int u = (int) Math.floor(((c[0] + a * d[0]) * x + (c[1] + a * d[1]) * y + (c[2] + a * d[2])) / w + 0.5);
            int v = (int) Math.floor(((c[3] + a * d[3]) * x + (c[4] + a * d[4]) * y + (c[5] + a * d[5])) / w + 0.5);
            if (u < 0 || v < 0 || u >= 240 || v >= 180) {
                batch.flags[i] = 1;
                off++;
            } else {
                batch.xPx[i] = u;
                batch.yPx[i] = v;
            }
        }
        return off;
    }

    private static final float[] NAIVE_C = {1.01f, -0.01f, 2.5f, 0.01f, 0.99f, -1.5f, 1e-5f, -1e-5f, 1f};
    private static final float[] NAIVE_D = {1e-4f, 1e-4f, 0.5f, -1e-4f, 1e-4f, 0.4f, 1e-7f, 1e-7f, 1e-6f};
}

package io.github.imusteadicam.bench;

import io.github.imusteadicam.core.EventBatch;
import io.github.imusteadicam.core.Stabilizer;
import io.github.imusteadicam.core.StabilizerConfig;
import io.github.imusteadicam.core.camera.SensorPreset;
import io.github.imusteadicam.core.kinematics.IntegrationMethod;
import io.github.imusteadicam.core.warp.EventTiming;
import io.github.imusteadicam.core.warp.OffArrayPolicy;
import io.github.imusteadicam.core.warp.WarpModel;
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
 * ns per event of the core warp on one thread: a 1 M-event batch spanning 1 s (1 Mev/s, time
 * ordered, random pixels of a DAVIS240) with a 1 kHz IMU of a camera shaken at 7 Hz, warped in place
 * with per-event interpolation. The coordinates are restored before each call, outside the timing.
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

    private Stabilizer stabilizer;
    private EventBatch batch;
    private int[] pristineX;
    private int[] pristineY;

    @Setup(Level.Trial)
    public void setUp() {
        WarpModel m = WarpModel.valueOf(model);
        StabilizerConfig cfg = new StabilizerConfig(SensorPreset.DAVIS240.withLens(6.0))
                .setWarpModel(m)
                .setIntegration(m == WarpModel.PAPER ? IntegrationMethod.PER_AXIS : IntegrationMethod.QUATERNION)
                .setTiming(EventTiming.valueOf(timing))
                .setOffArrayPolicy(OffArrayPolicy.FLAG);
        stabilizer = new Stabilizer(cfg);
        for (long t = 0; t <= 1_000_000; t += 1000) {
            double s = Math.sin(2 * Math.PI * 7 * t * 1e-6);
            stabilizer.addImuSample(t, 150 * Math.cos(2 * Math.PI * 6.3 * t * 1e-6), 200 * s, 20 * s);
        }
        Random rnd = new Random(42);
        batch = new EventBatch(EVENTS);
        for (int i = 0; i < EVENTS; i++) {
            batch.add(i, rnd.nextInt(240), rnd.nextInt(180), rnd.nextBoolean());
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
        return stabilizer.warpInPlace(batch);
    }
}

package io.github.imusteadicam.bench;

import io.github.imusteadicam.core.EventBatch;
import io.github.imusteadicam.core.Stabilizer;
import io.github.imusteadicam.core.StabilizerConfig;
import io.github.imusteadicam.core.camera.LensDistortion;
import io.github.imusteadicam.core.camera.SensorPreset;
import io.github.imusteadicam.core.kinematics.IntegrationMethod;
import io.github.imusteadicam.core.warp.OutputMode;
import io.github.imusteadicam.core.warp.WarpModel;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.Arrays;
import java.util.Locale;
import java.util.Random;

/**
 * The lens warp's extra cost, paired: WarpBenchmark's uniform workload warped with the pinhole and with
 * the DV fixture's lens in alternation, each call timed in this thread's CPU time (time the thread was
 * not running is left out, which matters on a loaded machine), medians of the per-round differences.
 * {@code java -cp target/benchmarks.jar io.github.imusteadicam.bench.LensCostMain [rounds]}
 */
public final class LensCostMain {
    private static final int EVENTS = 1_000_000;

    private LensCostMain() {}

    public static void main(String[] args) {
        int rounds = args.length > 0 ? Integer.parseInt(args[0]) : 40;
        ThreadMXBean mx = ManagementFactory.getThreadMXBean();
        for (WarpModel model : WarpModel.values()) {
            Stabilizer pinhole = stabilizer(model, LensDistortion.NONE);
            Stabilizer lens = stabilizer(model, new LensDistortion(-0.35, 0.12, 0.0005, -0.0003, 0));
            EventBatch pristine = events();
            EventBatch batch = new EventBatch(EVENTS);
            double[] a = new double[rounds];
            double[] b = new double[rounds];
            double[] d = new double[rounds];
            for (int r = -10; r < rounds; r++) { // 10 rounds of warm-up
                double ta = time(mx, pinhole, pristine, batch);
                double tb = time(mx, lens, pristine, batch);
                if (r >= 0) {
                    a[r] = ta;
                    b[r] = tb;
                    d[r] = tb - ta;
                }
            }
            System.out.printf(Locale.ROOT, "%-8s pinhole %.2f ns/event, lens %.2f ns/event, extra %.2f ns/event "
                    + "(medians of %d paired rounds of %d events, thread CPU time)%n", model, median(a), median(b),
                    median(d), rounds, EVENTS);
        }
    }

    private static double time(ThreadMXBean mx, Stabilizer st, EventBatch pristine, EventBatch batch) {
        System.arraycopy(pristine.xPx, 0, batch.xPx, 0, EVENTS);
        System.arraycopy(pristine.yPx, 0, batch.yPx, 0, EVENTS);
        System.arraycopy(pristine.timestampUs, 0, batch.timestampUs, 0, EVENTS);
        batch.size = EVENTS;
        long t0 = mx.getCurrentThreadCpuTime();
        st.warpInPlace(batch, OutputMode.COUNT_ONLY);
        return (mx.getCurrentThreadCpuTime() - t0) / (double) EVENTS;
    }

    private static double median(double[] v) {
        double[] s = v.clone();
        Arrays.sort(s);
        return s.length % 2 == 1 ? s[s.length / 2] : 0.5 * (s[s.length / 2 - 1] + s[s.length / 2]);
    }

    /** WarpBenchmark's uniform workload: 1 kHz shake of +-4.5 deg pan, +-3.8 tilt, +-0.5 roll. */
    private static Stabilizer stabilizer(WarpModel m, LensDistortion lens) {
        Stabilizer st = new Stabilizer(new StabilizerConfig(SensorPreset.DAVIS240.withLens(6.0)).withWarpModel(m)
                .withIntegration(m == WarpModel.PAPER ? IntegrationMethod.PER_AXIS : IntegrationMethod.QUATERNION)
                .withMaxTimingErrorPx(0.1).withLensDistortion(lens));
        for (long t = 0; t <= 1_000_000; t += 1000) {
            double c = Math.cos(2 * Math.PI * 7 * t * 1e-6);
            st.addImuSample(t, 150 * Math.sin(2 * Math.PI * 6.3 * t * 1e-6), 200 * c, 20 * c);
        }
        return st;
    }

    private static EventBatch events() {
        Random rnd = new Random(42);
        EventBatch b = new EventBatch(EVENTS);
        for (int i = 0; i < EVENTS; i++) {
            b.add(i, rnd.nextInt(240), rnd.nextInt(180), rnd.nextBoolean());
        }
        return b;
    }
}

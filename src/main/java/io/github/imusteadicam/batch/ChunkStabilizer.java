package io.github.imusteadicam.batch;

import io.github.imusteadicam.core.EventBatch;
import io.github.imusteadicam.core.Stabilizer;
import io.github.imusteadicam.core.imu.ImuBatch;
import io.github.imusteadicam.io.RecordingChunk;
import java.util.ArrayList;
import java.util.List;

/**
 * Drives a {@link Stabilizer} with a recording's chunks in file order: each chunk's IMU samples are fed
 * first, then its events are warped. With hold-back on, the records newer than the newest IMU sample
 * (delay-corrected) are kept until the next chunk has brought the IMU that covers them, so that they
 * are interpolated instead of extrapolated; the chunk returned for writing then holds only records up
 * to that time, which keeps every output stream in time order across chunks.
 *
 * <p>Bounded memory: at most {@code maxHeldEvents} events (and the pass-through records beside them)
 * are held; when more would be, or before the first IMU sample, nothing is held back.
 */
public final class ChunkStabilizer {
    /** Called after every IMU sample fed, for plots of the applied transform. */
    @FunctionalInterface
    public interface ImuListener {
        /** The sample as fed (source axes, deg/s), whether it was used, and the stabilizer after it. */
        void imuSample(long timestampUs, double gxDegPerS, double gyDegPerS, double gzDegPerS, boolean used, Stabilizer stabilizer);
    }

    /** Called with each batch just before it is warped in place (for measuring the un-rounded warp). */
    @FunctionalInterface
    public interface BeforeWarp {
        void beforeWarp(EventBatch events, Stabilizer stabilizer);
    }

    public static final int DEFAULT_MAX_HELD_EVENTS = 1 << 18;

    private final Stabilizer stabilizer;
    private final boolean holdBack;
    private final int maxHeldEvents;
    private ImuListener listener;
    private BeforeWarp beforeWarp;
    private RecordingChunk held = new RecordingChunk(1024, 64);
    private RecordingChunk merged = new RecordingChunk(1024, 64);
    private final List<RecordingChunk.PassThrough> keep = new ArrayList<>();

    public ChunkStabilizer(Stabilizer stabilizer, boolean holdBack) {
        this(stabilizer, holdBack, DEFAULT_MAX_HELD_EVENTS);
    }

    public ChunkStabilizer(Stabilizer stabilizer, boolean holdBack, int maxHeldEvents) {
        this.stabilizer = stabilizer;
        this.holdBack = holdBack;
        this.maxHeldEvents = maxHeldEvents;
    }

    public void setImuListener(ImuListener l) {
        this.listener = l;
    }

    public void setBeforeWarp(BeforeWarp b) {
        this.beforeWarp = b;
    }

    public Stabilizer stabilizer() {
        return stabilizer;
    }

    /** Events currently held back for the next chunk. */
    public int heldEvents() {
        return held.events.size;
    }

    /**
     * Feeds {@code in}'s IMU and warps what can be warped. Returns the chunk to write: {@code in} itself
     * (changed in place) or an internal one; valid until the next call.
     */
    public RecordingChunk process(RecordingChunk in) {
        feed(in.imu);
        RecordingChunk work = in;
        if (!isEmpty(held)) {
            merged.clear();
            append(merged, held);
            append(merged, in);
            held.clear();
            work = merged;
        }
        long cut = Long.MAX_VALUE;
        if (holdBack && stabilizer.hasImu()) {
            cut = stabilizer.interpolatedUntilUs();
            if (countAfter(work.events, cut) > maxHeldEvents) {
                cut = Long.MAX_VALUE;
            }
        }
        if (cut != Long.MAX_VALUE) {
            splitAfter(work, cut, held);
        }
        warp(work.events);
        return work;
    }

    /** At the end of the input: warps and returns everything still held (possibly empty). */
    public RecordingChunk flush() {
        RecordingChunk out = held;
        held = merged;
        merged = out;
        held.clear();
        warp(out.events);
        return out;
    }

    private void warp(EventBatch events) {
        if (beforeWarp != null) {
            beforeWarp.beforeWarp(events, stabilizer);
        }
        stabilizer.warpInPlace(events);
    }

    private void feed(ImuBatch imu) {
        for (int i = 0; i < imu.size; i++) {
            boolean used = stabilizer.addImuSample(imu.timestampUs[i], imu.gyroXDegPerS[i], imu.gyroYDegPerS[i],
                    imu.gyroZDegPerS[i]);
            if (listener != null) {
                listener.imuSample(imu.timestampUs[i], imu.gyroXDegPerS[i], imu.gyroYDegPerS[i], imu.gyroZDegPerS[i], used,
                        stabilizer);
            }
        }
    }

    private static boolean isEmpty(RecordingChunk c) {
        return c.events.size == 0 && c.imu.size == 0 && c.passThrough.isEmpty();
    }

    /**
     * Events at or after {@code cut} at the end of the (time-ordered) batch. An event exactly at the
     * newest knot waits too: the next knot makes it an interpolation (same transform, counted honestly).
     */
    private static int countAfter(EventBatch b, long cut) {
        int k = b.size;
        while (k > 0 && b.timestampUs[k - 1] >= cut) {
            k--;
        }
        return b.size - k;
    }

    /**
     * Moves the events and pass-through records at or after {@code cut}, and the IMU samples after it,
     * from the end of {@code c} into {@code dst} (empty): what stays is written now, in time order
     * before everything held.
     */
    private void splitAfter(RecordingChunk c, long cut, RecordingChunk dst) {
        EventBatch e = c.events;
        int k = e.size - countAfter(e, cut);
        copyEvents(e, k, e.size, dst.events);
        e.size = k;
        ImuBatch m = c.imu;
        int j = m.size;
        while (j > 0 && m.timestampUs[j - 1] > cut) {
            j--;
        }
        copyImu(m, j, m.size, dst.imu);
        m.size = j;
        if (!c.passThrough.isEmpty()) {
            keep.clear();
            for (RecordingChunk.PassThrough p : c.passThrough) {
                (p.timestampUs() >= cut ? dst.passThrough : keep).add(p);
            }
            c.passThrough.clear();
            c.passThrough.addAll(keep);
        }
    }

    private static void append(RecordingChunk dst, RecordingChunk src) {
        copyEvents(src.events, 0, src.events.size, dst.events);
        copyImu(src.imu, 0, src.imu.size, dst.imu);
        dst.passThrough.addAll(src.passThrough);
    }

    private static void copyEvents(EventBatch s, int from, int to, EventBatch d) {
        int n = to - from;
        d.ensureCapacity(d.size + n);
        System.arraycopy(s.timestampUs, from, d.timestampUs, d.size, n);
        System.arraycopy(s.xPx, from, d.xPx, d.size, n);
        System.arraycopy(s.yPx, from, d.yPx, d.size, n);
        System.arraycopy(s.polarity, from, d.polarity, d.size, n);
        System.arraycopy(s.flags, from, d.flags, d.size, n);
        d.size += n;
    }

    private static void copyImu(ImuBatch s, int from, int to, ImuBatch d) {
        int n = to - from;
        d.ensureCapacity(d.size + n);
        System.arraycopy(s.timestampUs, from, d.timestampUs, d.size, n);
        System.arraycopy(s.gyroXDegPerS, from, d.gyroXDegPerS, d.size, n);
        System.arraycopy(s.gyroYDegPerS, from, d.gyroYDegPerS, d.size, n);
        System.arraycopy(s.gyroZDegPerS, from, d.gyroZDegPerS, d.size, n);
        System.arraycopy(s.accelXG, from, d.accelXG, d.size, n);
        System.arraycopy(s.accelYG, from, d.accelYG, d.size, n);
        System.arraycopy(s.accelZG, from, d.accelZG, d.size, n);
        System.arraycopy(s.temperatureC, from, d.temperatureC, d.size, n);
        d.size += n;
    }
}

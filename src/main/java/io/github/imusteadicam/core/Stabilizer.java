package io.github.imusteadicam.core;

import io.github.imusteadicam.core.camera.CameraGeometry;
import io.github.imusteadicam.core.imu.AxisMapping;
import io.github.imusteadicam.core.imu.GyroCalibration;
import io.github.imusteadicam.core.imu.GyroCalibrator;
import io.github.imusteadicam.core.imu.ImuBatch;
import io.github.imusteadicam.core.imu.ImuSampleCheck;
import io.github.imusteadicam.core.kinematics.HighPassRelaxation;
import io.github.imusteadicam.core.kinematics.RelaxedOrientation;
import io.github.imusteadicam.core.kinematics.SaccadeReset;
import io.github.imusteadicam.core.warp.ConstantWarp;
import io.github.imusteadicam.core.warp.EventTiming;
import io.github.imusteadicam.core.warp.EventWarper;
import io.github.imusteadicam.core.warp.Homography;
import io.github.imusteadicam.core.warp.LensWarp;
import io.github.imusteadicam.core.warp.OffArrayPolicy;
import io.github.imusteadicam.core.warp.Rounding;
import io.github.imusteadicam.core.warp.TransformSegment;
import io.github.imusteadicam.core.warp.TransformTrack;
import io.github.imusteadicam.core.warp.WarpModel;

/**
 * The one object the edges drive: feed it IMU samples, then warp batches of events in place or into
 * output arrays; read its counts; reset it. Feed the IMU that covers a batch before warping the
 * batch: an event later than the newest IMU sample is extrapolated (up to a limit), not interpolated.
 *
 * <p>Not thread-safe: one thread feeds and warps. Nothing is allocated per event or per IMU sample.
 */
public final class Stabilizer {
    private static final int MODE_ROUNDED = 0;
    private static final int MODE_SUBPIXEL = 1;

    private StabilizerConfig config;
    private CameraGeometry camera;
    private WarpModel model;
    private AxisMapping axes;
    private final double[] biasDegPerS = new double[3];
    private RelaxedOrientation orientation;
    private TransformTrack track;
    private final TransformSegment segment = new TransformSegment();
    private final TransformSegment piece = new TransformSegment();
    private final float[] projectiveU = new float[EventWarper.PROJECTIVE_SCRATCH];
    private final float[] projectiveV = new float[EventWarper.PROJECTIVE_SCRATCH];
    /** The lens warp (null for the pinhole camera) and the piece's rows for it. */
    private LensWarp lens;
    private final float[] lensRows = new float[9];
    private final StabilizerStats stats = new StabilizerStats();
    private final ImuSampleCheck imuCheck = new ImuSampleCheck();

    /**
     * {@link #selectPiece}'s own segment and piece (the batch walk has its own, so that neither
     * disturbs the other), the piece's constant warp and its events not counted yet.
     */
    private final TransformSegment eventSegment = new TransformSegment();
    private final TransformSegment eventPiece = new TransformSegment();
    private final ConstantWarp eventWarp = new ConstantWarp();
    private boolean eventSegmentValid;
    private TransformSegment.Kind eventPieceKind = TransformSegment.Kind.IDENTITY;
    private int eventPieceEvents;
    private int eventPieceOff;

    private boolean haveImu;
    private long lastImuUs;
    private double lastWx;
    private double lastWy;
    private double lastWz;
    private final double[] rEnd = new double[3];
    private final double[] rNow = new double[3];
    private final double[] hEnd = new double[9];
    private final double[] hNow = new double[9];
    private final double[] scratch = new double[9];
    private final double[] cameraRate = new double[3];
    private final double[] currentH = new double[9];

    private GyroCalibrator calibrator;
    private GyroCalibration lastCalibration;
    private long resetsBefore;

    public Stabilizer(StabilizerConfig config) {
        configure(config);
    }

    /** Applies a new configuration (copied) and resets the transform. */
    public void configure(StabilizerConfig newConfig) {
        StabilizerConfig c = newConfig.copy();
        this.config = c;
        this.camera = c.camera();
        this.model = c.warpModel();
        this.axes = c.axisMapping();
        if (!c.lensDistortion().isNone() && c.rounding() == Rounding.TRUNCATE) {
            throw new IllegalArgumentException("truncation (jAER's rounding, for comparisons) is pinhole only: "
                    + "give no lens distortion with it");
        }
        // the tables are built once per calibration: keep them while camera and lens stay the same
        if (lens == null || !lens.matches(camera, c.lensDistortion())) {
            this.lens = LensWarp.of(camera, c.lensDistortion());
        }
        double[] b = c.biasDegPerS();
        System.arraycopy(b, 0, biasDegPerS, 0, 3);
        if (orientation != null) {
            resetsBefore += orientation.resetCount();
        }
        this.orientation = new RelaxedOrientation(c.integration(),
                new HighPassRelaxation(c.tauPanTiltMs(), c.tauRollMs()), new SaccadeReset(c.resetLimitDeg()));
        if (lens == null) {
            this.track = new TransformTrack(c.trackCapacity(), c.maxExtrapolationUs(), camera.widthPx(), camera.heightPx());
        } else {
            float[] r = lens.idealBounds();
            this.track = new TransformTrack(c.trackCapacity(), c.maxExtrapolationUs(), r[0], r[1], r[2], r[3]);
        }
        reset();
    }

    /** A copy of the configuration in force. */
    public StabilizerConfig config() {
        return config.copy();
    }

    /** Back to the reference orientation; forgets the IMU history (not the calibration or the counts). */
    public void reset() {
        orientation.reset();
        track.clear();
        haveImu = false;
        forgetEventPiece();
    }

    // ---- IMU ------------------------------------------------------------------------------------

    /**
     * Adds one gyro sample in the SOURCE's axes (deg/s); the configured axis mapping and bias turn it
     * into a camera-frame rate. A sample whose timestamp is not newer than the last one used is
     * ignored and counted (jAER re-delivers IMU packets). A sample the sanity policy
     * ({@link ImuSampleCheck}: a rate not finite or far beyond any full scale) rejects is skipped before
     * the integration and the calibration see it, and counted.
     *
     * @return true when the sample was used
     */
    public boolean addImuSample(long timestampUs, double gyroXDegPerS, double gyroYDegPerS, double gyroZDegPerS) {
        if (!imuCheck.accept(timestampUs, gyroXDegPerS, gyroYDegPerS, gyroZDegPerS)) {
            stats.imuUnusable++;
            return false;
        }
        if (haveImu && timestampUs <= lastImuUs) {
            stats.imuRepeated++;
            return false;
        }
        axes.toCamera(gyroXDegPerS, gyroYDegPerS, gyroZDegPerS, cameraRate);
        feedCalibration();
        double wx = Math.toRadians(cameraRate[0] - biasDegPerS[0]);
        double wy = Math.toRadians(cameraRate[1] - biasDegPerS[1]);
        double wz = Math.toRadians(cameraRate[2] - biasDegPerS[2]);
        long knotUs = timestampUs - config.imuDelayUs();
        if (!haveImu) {
            orientation.rotationVectorRad(rNow);
            model.transformOf(rNow[0], rNow[1], rNow[2], camera, hNow, scratch);
            track.append(knotUs, hNow, hNow);
        } else {
            long dtUs = timestampUs - lastImuUs;
            boolean reset;
            if (dtUs > config.maxImuGapUs()) {
                stats.imuGaps++;
                orientation.relaxOnly(dtUs, rEnd);
                reset = false;
            } else {
                reset = orientation.advance(dtUs, lastWx, lastWy, lastWz, wx, wy, wz, rEnd);
            }
            model.transformOf(rEnd[0], rEnd[1], rEnd[2], camera, hEnd, scratch);
            if (reset) {
                orientation.rotationVectorRad(rNow);
                model.transformOf(rNow[0], rNow[1], rNow[2], camera, hNow, scratch);
                track.append(knotUs, hEnd, hNow);
            } else {
                track.append(knotUs, hEnd, hEnd);
            }
        }
        haveImu = true;
        forgetEventPiece(); // the new knot may change the segment an event piece came from
        lastImuUs = timestampUs;
        lastWx = wx;
        lastWy = wy;
        lastWz = wz;
        stats.imuUsed++;
        return true;
    }

    /** Adds every sample of a batch (source axes). Returns how many were used. */
    public int addImu(ImuBatch batch) {
        int used = 0;
        for (int i = 0; i < batch.size; i++) {
            if (addImuSample(batch.timestampUs[i], batch.gyroXDegPerS[i], batch.gyroYDegPerS[i], batch.gyroZDegPerS[i])) {
                used++;
            }
        }
        return used;
    }

    private void feedCalibration() {
        if (calibrator == null) {
            return;
        }
        if (calibrator.add(cameraRate[0], cameraRate[1], cameraRate[2])) {
            lastCalibration = calibrator.result();
            calibrator = null;
            if (lastCalibration.accepted()) {
                double[] b = lastCalibration.biasDegPerS();
                config.setBiasDegPerS(b[0], b[1], b[2]);
                System.arraycopy(b, 0, biasDegPerS, 0, 3);
                // The orientation so far was integrated with the old bias: start again from zero.
                orientation.reset();
            }
        }
    }

    /** The IMU samples skipped by the sanity policy: count and time of the first. */
    public ImuSampleCheck imuCheck() {
        return imuCheck;
    }

    // ---- calibration ----------------------------------------------------------------------------

    /** Starts a stillness-checked zero-rate capture over the next {@code samples} IMU samples. */
    public void startCalibration(int samples) {
        calibrator = new GyroCalibrator(samples);
        lastCalibration = null;
    }

    public void cancelCalibration() {
        calibrator = null;
    }

    /** True while a capture is running. */
    public boolean isCalibrating() {
        return calibrator != null;
    }

    /** Progress of the running capture, 0..1 (1 when none is running). */
    public double calibrationProgress() {
        return calibrator == null ? 1.0 : calibrator.progress();
    }

    /** The result of the last finished capture, or null. */
    public GyroCalibration lastCalibration() {
        return lastCalibration;
    }

    /** Sets the gyro bias by hand (camera axes, deg/s). */
    public void setBiasDegPerS(double x, double y, double z) {
        config.setBiasDegPerS(x, y, z);
        biasDegPerS[0] = x;
        biasDegPerS[1] = y;
        biasDegPerS[2] = z;
    }

    public double[] biasDegPerS() {
        return biasDegPerS.clone();
    }

    // ---- events ---------------------------------------------------------------------------------

    /**
     * Warps the batch in place: x and y become stabilized pixel coordinates; events off the array
     * are dropped (the batch is compacted) or flagged, per the policy. Returns the new size.
     */
    public int warpInPlace(EventBatch batch) {
        int n = batch.size;
        int off = walk(batch, MODE_ROUNDED, batch.xPx, batch.yPx, batch.flags, null, null);
        return finish(batch, n, off);
    }

    /**
     * Warps x and y in place as {@link #warpInPlace} does with the FLAG policy, but leaves the flags
     * alone: for consumers that test the coordinates themselves, as the file writers do (they leave
     * events off the array out). Events off the array are counted all the same; returns how many
     * there were. Saves the flag stores, which on a pan with a quarter of the events leaving the array
     * cost a quarter of the warp.
     */
    public int warpCoordinatesInPlace(EventBatch batch) {
        int n = batch.size;
        int off = walk(batch, MODE_ROUNDED, batch.xPx, batch.yPx, null, null, null);
        countEvents(n, off, n);
        return off;
    }

    /** Warps {@code in} into {@code out} (cleared and grown as needed); {@code in} is not changed. */
    public int warp(EventBatch in, EventBatch out) {
        int n = in.size;
        out.clear();
        out.ensureCapacity(n);
        System.arraycopy(in.timestampUs, 0, out.timestampUs, 0, n);
        System.arraycopy(in.polarity, 0, out.polarity, 0, n);
        out.size = n;
        int off = walk(in, MODE_ROUNDED, out.xPx, out.yPx, out.flags, null, null);
        return finish(out, n, off);
    }

    /**
     * Writes the un-rounded stabilized position of every event of {@code in} into outXPx/outYPx
     * (no policy, no counts): for metrics and drawing.
     */
    public void warpSubPixel(EventBatch in, float[] outXPx, float[] outYPx) {
        walk(in, MODE_SUBPIXEL, null, null, null, outXPx, outYPx);
    }

    private int finish(EventBatch b, int n, int off) {
        if (off > 0 && config.offArrayPolicy() == OffArrayPolicy.DROP) {
            compact(b, n);
        }
        countEvents(n, off, b.size);
        return b.size;
    }

    /** Adds n warped events, off of them off the array, out of them kept, to the counts. */
    private void countEvents(int n, int off, int out) {
        stats.eventsIn += n;
        stats.offArray += off;
        stats.eventsOut += out;
    }

    private static void compact(EventBatch b, int n) {
        int k = 0;
        // branch-free (always copy, advance only past kept events): a quarter of the events of a pan
        // leave the array in no predictable order, and the mispredicted branch took twice as long
        for (int i = 0; i < n; i++) {
            int keep = b.flags[i] == 0 ? 1 : 0;
            b.timestampUs[k] = b.timestampUs[i];
            b.xPx[k] = b.xPx[i];
            b.yPx[k] = b.yPx[i];
            b.polarity[k] = b.polarity[i];
            b.flags[k] = 0;
            k += keep;
        }
        b.size = k;
    }

    /**
     * Splits the batch into runs of consecutive events that share one piece of a transform segment
     * and warps each run. A run ends at the first event outside the piece, so any event order is
     * handled (time-ordered batches just make longer runs).
     */
    private int walk(EventBatch in, int mode, int[] outX, int[] outY, byte[] flags, float[] subX, float[] subY) {
        final long[] ts = in.timestampUs;
        final int n = in.size;
        final boolean latest = config.timing() == EventTiming.LATEST_SAMPLE;
        final boolean truncate = config.rounding() == Rounding.TRUNCATE;
        final boolean affine = model == WarpModel.PAPER;
        final double maxErrorPx = config.maxTimingErrorPx();
        final int w = camera.widthPx();
        final int h = camera.heightPx();
        int i = 0;
        boolean located = false;
        boolean pieceValid = false;
        int off = 0;
        int flaggedTo = 0;
        while (i < n) {
            final long t = ts[i];
            if (latest) {
                track.locateNewest(segment);
                pieceValid = false;
            } else if (!located || !segment.contains(t)) {
                track.locate(t, segment);
                pieceValid = false;
            }
            located = true;
            // The sub-pixel path interpolates every event exactly; the rounded path holds the
            // transform over pieces whose error is below maxErrorPx.
            TransformSegment run = segment;
            if (mode != MODE_SUBPIXEL) {
                // In-order events usually continue in the next piece: step to it instead of searching.
                if (!(pieceValid && t >= piece.endUs && segment.advancePiece(piece) && piece.contains(t))) {
                    segment.narrowTo(t, maxErrorPx, piece);
                }
                pieceValid = true;
                run = piece;
            }
            final long s0 = run.startUs;
            final long s1 = run.endUs;
            int j = i + 1;
            while (j < n && ts[j] >= s0 && ts[j] < s1) {
                j++;
            }
            if (mode == MODE_SUBPIXEL) {
                if (lens != null) {
                    lens.warpSubPixel(ts, in.xPx, in.yPx, i, j, segment, subX, subY);
                } else {
                    EventWarper.warpSubPixel(ts, in.xPx, in.yPx, i, j, segment, subX, subY);
                }
            } else {
                count(segment.kind, j - i);
                if (lens != null) {
                    lens.warp(in.xPx, in.yPx, i, j, run.c, outX, outY, lensRows, projectiveU, projectiveV);
                } else if (truncate) {
                    EventWarper.warpTruncated(in.xPx, in.yPx, i, j, run.c, outX, outY);
                } else if (affine) {
                    EventWarper.warpAffine(in.xPx, in.yPx, i, j, run.c, outX, outY);
                } else {
                    EventWarper.warpProjective(in.xPx, in.yPx, i, j, run.c, outX, outY, projectiveU, projectiveV);
                }
            }
            i = j;
            // The bounds pass goes over windows of a few thousand events, while their coordinates are
            // still in the cache: one pass per run would be too short a loop, one over the whole batch
            // read every coordinate back from memory (0.2-0.7 ns/event on batches of 1 M).
            if (mode != MODE_SUBPIXEL && (i - flaggedTo >= BOUNDS_WINDOW || i == n)) {
                off += EventWarper.flagOffArray(flaggedTo, i, w, h, outX, outY, flags);
                flaggedTo = i;
            }
        }
        return off;
    }

    /** Events per bounds pass of {@link #walk}: 36 KiB of coordinates and flags, well inside the L2 cache. */
    private static final int BOUNDS_WINDOW = 4096;

    private void count(TransformSegment.Kind kind, int n) {
        switch (kind) {
            case INTERPOLATED -> stats.interpolated += n;
            case EXTRAPOLATED -> stats.extrapolated += n;
            case HELD -> stats.held += n;
            case IDENTITY -> stats.beforeImu += n;
        }
    }

    // ---- single events ----------------------------------------------------------------------------

    /**
     * For edges that hold events as objects and warp each where it lies, in one pass: the constant
     * warp of the piece that holds time {@code tUs}, valid for events in [{@link ConstantWarp#startUs},
     * {@link ConstantWarp#endUs}). Its {@link ConstantWarp#map} gives exactly the pixel {@link #warpInPlace}
     * would (same pieces, same arithmetic). The edge loops over the events of the piece with the warp
     * in hand (so the JIT keeps its coefficients in registers), then reports them with
     * {@link #countWarped} before it selects the next piece. Events in time order step from piece to
     * piece. The returned object is reused: it is valid until the next call or IMU sample.
     */
    public ConstantWarp selectPiece(long tUs) {
        selectEventPiece(tUs);
        return eventWarp;
    }

    /**
     * Counts the events an edge warped with the piece last returned by {@link #selectPiece}, of which
     * {@code offArray} left the array (the edge applies the off-array policy itself).
     */
    public void countWarped(int events, int offArray) {
        eventPieceEvents += events;
        eventPieceOff += offArray;
    }

    private void selectEventPiece(long t) {
        countEventPiece();
        if (config.timing() == EventTiming.LATEST_SAMPLE) {
            track.locateNewest(eventSegment);
            eventSegment.narrowTo(t, config.maxTimingErrorPx(), eventPiece);
        } else if (eventSegmentValid && eventSegment.contains(t)) {
            // In-order events usually continue in the next piece: step to it instead of searching.
            boolean stepped = t >= eventPiece.endUs && eventSegment.advancePiece(eventPiece) && eventPiece.contains(t);
            if (!stepped) {
                eventSegment.narrowTo(t, config.maxTimingErrorPx(), eventPiece);
            }
        } else {
            track.locate(t, eventSegment);
            eventSegment.narrowTo(t, config.maxTimingErrorPx(), eventPiece);
        }
        eventSegmentValid = true;
        eventPieceKind = eventSegment.kind;
        eventWarp.set(eventPiece, model == WarpModel.PAPER, config.rounding() == Rounding.TRUNCATE,
                camera.widthPx(), camera.heightPx(), lens);
    }

    /** Adds the current event piece's events to the counts. */
    private void countEventPiece() {
        int n = eventPieceEvents;
        if (n == 0) {
            return;
        }
        int off = eventPieceOff;
        countEvents(n, off, config.offArrayPolicy() == OffArrayPolicy.DROP ? n - off : n);
        count(eventPieceKind, n);
        eventPieceEvents = 0;
        eventPieceOff = 0;
    }

    /** Counts the event piece and forgets it: the next event selects its piece afresh. */
    private void forgetEventPiece() {
        countEventPiece();
        eventSegmentValid = false;
        eventWarp.invalidate();
    }

    // ---- state for edges ------------------------------------------------------------------------

    /** True once an IMU sample has been used since the last reset. */
    public boolean hasImu() {
        return haveImu;
    }

    /** Event time up to which events are interpolated (the newest IMU sample, delay-corrected), us. */
    public long interpolatedUntilUs() {
        return track.isEmpty() ? Long.MIN_VALUE : track.newestUs();
    }

    /** Timestamp of the newest IMU sample used (as given, before delay correction), us. */
    public long lastImuUs() {
        return lastImuUs;
    }

    /** The relaxed orientation at the newest IMU sample, rotation vector (rad): x tilt, y pan, z roll. */
    public void currentRotationVectorRad(double[] out) {
        orientation.rotationVectorRad(out);
    }

    /** Maps a sensor point with the transform of the newest IMU sample (for drawing the transform). */
    public void mapWithCurrentTransform(double xPx, double yPx, double[] out) {
        track.newestTransform(currentH);
        Homography.map(currentH, xPx, yPx, out);
    }

    /** Copies the transform of the newest IMU sample (row-major 3x3, see {@link Homography}; identity before any) into h. */
    public void currentTransform(double[] h) {
        track.newestTransform(h);
    }

    public CameraGeometry camera() {
        return camera;
    }

    /** The running counts (live object; resets counted across reconfiguration). */
    public StabilizerStats stats() {
        countEventPiece();
        stats.resets = resetsBefore + orientation.resetCount();
        return stats;
    }
}

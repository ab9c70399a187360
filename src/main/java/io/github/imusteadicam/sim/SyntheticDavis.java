package io.github.imusteadicam.sim;

import java.util.Random;
import java.util.function.Consumer;

/**
 * A deterministic synthetic DAVIS: DVS events, gyro/accelerometer samples and, per event, the ground
 * truth stabilized position, for a rotating camera looking at a {@link PlanarScene}. Same config (incl.
 * seed), scene and motion give bit-identical output.
 *
 * <p>Conventions: camera frame x right, y down, z forward, right-handed; pixel (u, v) with u right,
 * v down, (0, 0) the top-left pixel, centres at integer coordinates; pinhole {@code u = fx X/Z + cx},
 * {@code v = fy Y/Z + cy} ({@link CameraModel}). Orientation R(t) maps camera vectors to the reference
 * frame (the camera at t = 0): {@code d_ref = R(t) d_cam}; body rate w in the camera frame with
 * {@code dR/dt = R [w]x} ({@link CameraMotion}). Ground truth of an event at pixel p and time t:
 * {@code project(K R(t) K^-1 p)} ({@link GroundTruth}), evaluated at the event's timestamp.
 *
 * <p>DVS model, per pixel: log intensity {@code L = ln(I + eps)} sampled at the pixel centre (or the
 * mean intensity of a 2x2 supersample), a reference level Lref and per-pixel ON/OFF thresholds
 * {@code C + N(0, mismatch)} (at least 0.01). Between two simulation steps L is taken as linear in time;
 * each crossing of {@code Lref + C_on} or {@code Lref - C_off} emits an event at the interpolated
 * crossing time (floored to whole microseconds) and moves Lref by +-C, so a step with several crossings
 * gives several events. After an event the pixel is held in reset for the refractory period: it emits
 * nothing and Lref follows L, so at the end of the period Lref = L (changes during the period are
 * lost, as in the real pixel, instead of being emitted late). The first {@code warmupUs} after t0
 * hold every pixel in reset the same way, which initialises Lref without events.
 * Background noise (Poisson, rate per pixel, uniform random pixel, random polarity) and the hot pixel
 * (ON every {@code hotPixelPeriodUs}) are added independently of the pixel state, from t0 + warm-up.
 * The events of a step are sorted by timestamp (stable counting sort) before they are appended.
 *
 * <p>Stepping: the step is chosen so that no pixel moves more than {@code maxShiftPerStepPx}: the image
 * speed is bounded by {@link CameraModel#maxImageSpeedPxPerRad()} times a bound of |w| over the step
 * (|w| now plus the motion's angular-acceleration bound times the longest step), and the step is capped
 * at {@code maxStepUs}. Steps are whole microseconds and do not depend on the chunking.
 *
 * <p>Cost: per step and pixel one 3x3 rotation of the precomputed bearing, one plane intersection and one
 * texture sample; the log and the crossing test only when the intensity leaves the band within which the
 * pixel cannot fire (kept in intensity, so that the log of most samples is never taken). Steps are run in
 * batches, tile row by tile row, so that a row's pixel state and texture stay in the cache. Tiles of 8 x 8
 * pixels that see one uniform intensity now and at the last step ({@link Texture#uniformIntensity},
 * tested on the tile's corner rays, first for blocks of 4 x 4 tiles) cannot change, so they are skipped
 * with the same result bit for bit. Nothing is allocated per event.
 */
public final class SyntheticDavis {
    /** Thresholds are kept above this so that mismatch cannot make a pixel fire without a change. */
    private static final double MIN_THRESHOLD = 0.01;
    /** Side of the square pixel tiles that are skipped while the scene they see is uniform. */
    private static final int TILE_PX = 8;
    /** Side of a block of tiles, in tiles. */
    private static final int BLOCK_TILES = 4;
    /** Steps simulated together, tile row by tile row (see {@code Run.advanceBatch}). */
    private static final int BATCH_STEPS = 8;
    /** Relative margin of the intensity band inside which a pixel cannot fire ({@code Run.setRef}). */
    private static final double QUIET_MARGIN = 1e-9;

    private final SimulationConfig config;
    private final PlanarScene scene;
    private final CameraMotion motion;
    private long lastStepCount;

    public SyntheticDavis(SimulationConfig config, PlanarScene scene, CameraMotion motion) {
        this.config = config;
        this.scene = scene;
        this.motion = motion;
    }

    public SimulationConfig config() {
        return config;
    }

    public PlanarScene scene() {
        return scene;
    }

    public CameraMotion motion() {
        return motion;
    }

    public CameraModel camera() {
        return config.camera();
    }

    /** Number of simulation steps of the last completed run. */
    public long lastStepCount() {
        return lastStepCount;
    }

    /** Runs the whole recording and keeps it in memory (for short recordings and tests). */
    public SimulatedRecording collect() {
        SimulatedRecording.Collector collector = new SimulatedRecording.Collector();
        stream(collector);
        return collector.finish(config, scene, motion);
    }

    /**
     * Runs the whole recording and hands it to {@code consumer} chunk by chunk, in time order. Memory is
     * bounded: a chunk holds about {@code chunkDurationUs} of data or about {@code maxEventsPerChunk}
     * events (plus at most one step's events), and the chunk object is reused — copy what you keep.
     */
    public void stream(Consumer<SimulatedChunk> consumer) {
        new Run(consumer).execute();
    }

    /** SplitMix64 finaliser: independent seeds for the random streams derived from the one seed. */
    static long streamSeed(long seed, long stream) {
        long z = seed + stream * 0x9E3779B97F4A7C15L;
        z = (z ^ (z >>> 30)) * 0xBF58476D1CE4E5B9L;
        z = (z ^ (z >>> 27)) * 0x94D049BB133111EBL;
        return z ^ (z >>> 31);
    }

    /** The state of one run; a fresh one per call keeps runs independent and repeatable. */
    private final class Run {
        private final Consumer<SimulatedChunk> consumer;
        private final CameraModel camera = config.camera();
        private final int width = camera.widthPx();
        private final int height = camera.heightPx();
        private final int tilesX = (width + TILE_PX - 1) / TILE_PX;
        private final int tilesY = (height + TILE_PX - 1) / TILE_PX;
        private final int[] activeTiles = new int[tilesX];
        private final int blocksX = (tilesX + BLOCK_TILES - 1) / BLOCK_TILES;
        private final int blocksY = (tilesY + BLOCK_TILES - 1) / BLOCK_TILES;
        /** Corner bearings of the blocks of tiles tested first: a uniform block makes all its tiles so. */
        private final double[] blockCornerX;
        private final double[] blockCornerY;
        /** Bearings of each tile's four corners, half a pixel beyond its outer pixel centres. */
        private final double[] tileCornerX;
        private final double[] tileCornerY;
        private final double[] tileDirs = new double[12];
        /** Per tile: the uniform intensity it saw at the last step (NaN: not uniform). */
        private final double[] tileValue;
        /** Per tile: it sees the same uniform intensity as at the last step, so its pixels are skipped. */
        private final boolean[] tileUnchanged;
        /** Per tile: the latest hold end of its pixels, us after t0 (holds change only when evaluated). */
        private final double[] tileHoldMaxUs;
        private final int pixels = camera.pixelCount();
        private final int samplesPerPixel = config.supersample() * config.supersample();
        /** Bearings K^-1 (u, v, 1) of every sample point; z is 1. */
        private final double[] bearingX;
        private final double[] bearingY;
        /** Behind a lens: the bearing of every pixel centre, for the ground truth (null for the pinhole). */
        private final double[] pixelBearingX;
        private final double[] pixelBearingY;
        /** Intensity of every pixel at the last step it was evaluated; its log intensity is log(this + eps). */
        private final double[] intensityPrev;
        private final double[] logRef;
        /**
         * Per pixel, intensities strictly between these cannot cross a threshold of the current reference
         * (see {@link #setRef}): such a pixel needs neither a log nor the crossing test.
         */
        private final double[] quietLow;
        private final double[] quietHigh;
        private final double[] thresholdOn;
        private final double[] thresholdOff;
        /** End of the current reset hold (refractory or warm-up), us after t0. */
        private final double[] holdEndUs;
        private final Random noiseRandom;
        private final ImuSimulator imu;
        private final double logEps = config.logEpsilon();
        private final long refractoryUs = config.refractoryUs();
        private final long durationUs = config.durationUs();
        private final long t0Us = config.t0Us();
        private final double noiseRatePerUs;
        private final int hotPixel;
        private final double[] rotation = new double[9];
        /**
         * The elements of {@link #rotation}, as fields: the pixel loops store into double arrays, which
         * could be {@code rotation}, so the JIT would reload its elements for every pixel; fields it keeps
         * in registers.
         */
        private double r0, r1, r2, r3, r4, r5, r6, r7, r8;
        private final double[] rate = new double[3];
        private final double[] truthRotation = new double[9];
        private final double[] truth = new double[2];
        private final SimulatedChunk chunk;
        /** The steps of the batch being simulated: start and end (us after t0), rotation at the end. */
        private final long[] batchStartUs = new long[BATCH_STEPS];
        private final long[] batchEndUs = new long[BATCH_STEPS];
        private final double[] batchRotation = new double[9 * BATCH_STEPS];
        /** Per step of the batch, per tile: {@link #tileUnchanged} of that step. */
        private final boolean[][] batchUnchanged;
        /** Per step of the batch, its events before sorting; {@link #stepEvents} is the one being filled. */
        private final StepEvents[] batchEvents = new StepEvents[BATCH_STEPS];
        private StepEvents stepEvents;
        private final int[] bucket;
        private double nextNoiseUs;
        private long nextHotUs;

        Run(Consumer<SimulatedChunk> consumer) {
            this.consumer = consumer;
            long seed = config.seed();
            int ss = config.supersample();
            bearingX = new double[pixels * samplesPerPixel];
            bearingY = new double[pixels * samplesPerPixel];
            double[] b = new double[3];
            for (int i = 0; i < pixels; i++) {
                int u = i % width;
                int v = i / width;
                for (int s = 0; s < samplesPerPixel; s++) {
                    double du = ss == 1 ? 0 : ((s & 1) == 0 ? -0.25 : 0.25);
                    double dv = ss == 1 ? 0 : ((s & 2) == 0 ? -0.25 : 0.25);
                    camera.bearing(u + du, v + dv, b);
                    bearingX[i * samplesPerPixel + s] = b[0];
                    bearingY[i * samplesPerPixel + s] = b[1];
                }
            }
            if (camera.hasLensDistortion()) {
                pixelBearingX = new double[pixels];
                pixelBearingY = new double[pixels];
                for (int i = 0; i < pixels; i++) {
                    camera.bearing(i % width, i / width, b);
                    pixelBearingX[i] = b[0];
                    pixelBearingY[i] = b[1];
                }
            } else {
                pixelBearingX = null;
                pixelBearingY = null;
            }
            int tiles = tilesX * tilesY;
            tileCornerX = new double[4 * tiles];
            tileCornerY = new double[4 * tiles];
            cornerBearings(TILE_PX, tilesX, tiles, tileCornerX, tileCornerY);
            blockCornerX = new double[4 * blocksX * blocksY];
            blockCornerY = new double[4 * blocksX * blocksY];
            cornerBearings(TILE_PX * BLOCK_TILES, blocksX, blocksX * blocksY, blockCornerX, blockCornerY);
            tileValue = new double[tiles];
            java.util.Arrays.fill(tileValue, Double.NaN);
            tileUnchanged = new boolean[tiles];
            batchUnchanged = new boolean[BATCH_STEPS][tiles];
            for (int k = 0; k < BATCH_STEPS; k++) {
                batchEvents[k] = new StepEvents();
            }
            tileHoldMaxUs = new double[tiles];
            intensityPrev = new double[pixels];
            logRef = new double[pixels];
            quietLow = new double[pixels];
            quietHigh = new double[pixels];
            holdEndUs = new double[pixels];
            thresholdOn = new double[pixels];
            thresholdOff = new double[pixels];
            Random mismatch = new Random(streamSeed(seed, 1));
            double sigma = config.thresholdMismatchSigma();
            for (int i = 0; i < pixels; i++) {
                thresholdOn[i] = Math.max(MIN_THRESHOLD, config.contrastThresholdOn() + sigma * mismatch.nextGaussian());
                thresholdOff[i] = Math.max(MIN_THRESHOLD, config.contrastThresholdOff() + sigma * mismatch.nextGaussian());
            }
            noiseRandom = new Random(streamSeed(seed, 2));
            imu = new ImuSimulator(config, motion, streamSeed(seed, 3));
            Random hot = new Random(streamSeed(seed, 4));
            if (config.hotPixelPeriodUs() <= 0) {
                hotPixel = -1;
            } else if (config.hotPixelXPx() >= 0) {
                hotPixel = config.hotPixelYPx() * width + config.hotPixelXPx();
            } else {
                hotPixel = hot.nextInt(pixels);
            }
            noiseRatePerUs = config.noiseRateHzPerPixel() * pixels * 1e-6;
            bucket = new int[(int) config.maxStepUs() + 1];
            int imuPerChunk = (int) Math.min(1 << 20, config.chunkDurationUs() * config.imuRateHz() * 1e-6 + 8);
            chunk = new SimulatedChunk(Math.min(config.maxEventsPerChunk(), 1 << 16) + 1024, imuPerChunk);
        }

        /** Corner bearings of the squares of {@code side} pixels (clipped to the array), half a pixel out. */
        private void cornerBearings(int side, int perRow, int count, double[] outX, double[] outY) {
            double[] b = new double[3];
            for (int t = 0; t < count; t++) {
                double u0 = (t % perRow) * side - 0.5;
                double v0 = (t / perRow) * side - 0.5;
                double u1 = Math.min(width, (t % perRow + 1) * side) - 0.5;
                double v1 = Math.min(height, (t / perRow + 1) * side) - 0.5;
                for (int c = 0; c < 4; c++) {
                    camera.bearing((c & 1) == 0 ? u0 : u1, (c & 2) == 0 ? v0 : v1, b);
                    outX[4 * t + c] = b[0];
                    outY[4 * t + c] = b[1];
                }
            }
        }

        void execute() {
            long warmupUs = config.warmupUs();
            orient(0);
            for (int i = 0; i < pixels; i++) {
                intensityPrev[i] = intensity(i);
                setRef(i, logOf(intensityPrev[i]));
            }
            java.util.Arrays.fill(holdEndUs, warmupUs);
            nextNoiseUs = noiseRatePerUs > 0 ? warmupUs + exponential() : Double.POSITIVE_INFINITY;
            nextHotUs = hotPixel >= 0 ? warmupUs : Long.MAX_VALUE;

            long steps = 0;
            long tUs = 0;
            long chunkStartUs = 0;
            int chunkIndex = 0;
            double speedPerRad = camera.maxImageSpeedPxPerRad();
            double accelBound = motion.maxAngularAccelerationRadPerS2();
            double maxRate = motion.maxRateRadPerS();
            long maxStepUs = config.maxStepUs();
            while (tUs < durationUs) {
                int n = 0;
                while (n < BATCH_STEPS && tUs < durationUs) {
                    double rateBound = maxRate;
                    if (Double.isFinite(accelBound)) {
                        motion.bodyRateRadPerS(tUs * 1e-6, rate);
                        double now = Math.sqrt(rate[0] * rate[0] + rate[1] * rate[1] + rate[2] * rate[2]);
                        rateBound = Math.min(maxRate, now + accelBound * maxStepUs * 1e-6);
                    }
                    long dtUs = maxStepUs;
                    if (rateBound > 0) {
                        double dtBound = config.maxShiftPerStepPx() / (speedPerRad * rateBound) * 1e6;
                        dtUs = Math.max(1, Math.min(maxStepUs, (long) Math.floor(dtBound)));
                    }
                    long endUs = Math.min(durationUs, tUs + dtUs);
                    batchStartUs[n] = tUs;
                    batchEndUs[n] = endUs;
                    motion.orientation(endUs * 1e-6, rotation);
                    System.arraycopy(rotation, 0, batchRotation, 9 * n, 9);
                    n++;
                    tUs = endUs;
                }
                advanceBatch(n);
                for (int k = 0; k < n; k++) {
                    finishStep(k);
                    steps++;
                    long endUs = batchEndUs[k];
                    if (endUs - chunkStartUs >= config.chunkDurationUs()
                            || chunk.events.size >= config.maxEventsPerChunk() || endUs == durationUs) {
                        imu.fill(chunk.imu, chunkStartUs, endUs);
                        chunk.startUs = t0Us + chunkStartUs;
                        chunk.endUs = t0Us + endUs;
                        chunk.index = chunkIndex++;
                        consumer.accept(chunk);
                        chunk.clear();
                        chunkStartUs = endUs;
                    }
                }
            }
            lastStepCount = steps;
        }

        private double exponential() {
            return -Math.log(1 - noiseRandom.nextDouble()) / noiseRatePerUs;
        }

        /** Log intensity of a linear intensity, the one place it is computed. */
        private double logOf(double intensity) {
            return Math.log(intensity + logEps);
        }

        /**
         * Sets the reference level of pixel {@code i} and the intensity band within which it cannot fire:
         * below {@code exp(ref + on) (1 - 1e-9) - eps}, {@code log(I + eps)} stays below {@code ref + on}
         * (the 1e-9 margin is far above the few ulps of exp, log and the sums), and likewise above the OFF
         * level. Any intensity outside the band takes the exact path, so the band changes no event.
         */
        private void setRef(int i, double ref) {
            logRef[i] = ref;
            quietHigh[i] = Math.exp(ref + thresholdOn[i]) * (1 - QUIET_MARGIN) - logEps;
            quietLow[i] = Math.exp(ref - thresholdOff[i]) * (1 + QUIET_MARGIN) - logEps;
        }

        /** Intensity along the camera bearing (bx, by, 1) rotated by {@link #rotation} (its copy r0..r8). */
        private double intensityAlongBearing(double bx, double by) {
            return scene.intensityAlong(r0 * bx + r1 * by + r2, r3 * bx + r4 * by + r5, r6 * bx + r7 * by + r8);
        }

        /** Sets {@link #rotation} to the orientation at {@code tS} and copies it to r0..r8. */
        private void orient(double tS) {
            motion.orientation(tS, rotation);
            copyRotationToFields();
        }

        /** Sets {@link #rotation} and r0..r8 to the rotation at the end of step {@code k} of the batch. */
        private void useStepRotation(int k) {
            System.arraycopy(batchRotation, 9 * k, rotation, 0, 9);
            copyRotationToFields();
        }

        private void copyRotationToFields() {
            double[] r = rotation;
            r0 = r[0];
            r1 = r[1];
            r2 = r[2];
            r3 = r[3];
            r4 = r[4];
            r5 = r[5];
            r6 = r[6];
            r7 = r[7];
            r8 = r[8];
        }

        /** Linear intensity of pixel {@code pixel} (mean over its sample points) for {@link #rotation}. */
        private double intensity(int pixel) {
            int base = pixel * samplesPerPixel;
            if (samplesPerPixel == 1) {
                return intensityAlongBearing(bearingX[base], bearingY[base]);
            }
            double sum = 0;
            for (int s = 0; s < samplesPerPixel; s++) {
                sum += intensityAlongBearing(bearingX[base + s], bearingY[base + s]);
            }
            return sum / samplesPerPixel;
        }

        /**
         * Advances every pixel over the first {@code n} steps of the batch, tile row by tile row and, in
         * each, step by step: a row's pixels and the texture they see stay in the cache over the batch.
         * Every pixel and tile evolves on its own, so the order changes nothing; each step's events are
         * kept apart, in the pixel order of a full-frame pass.
         */
        private void advanceBatch(int n) {
            for (int k = 0; k < n; k++) {
                useStepRotation(k);
                markUnchangedTiles();
                System.arraycopy(tileUnchanged, 0, batchUnchanged[k], 0, tileUnchanged.length);
                batchEvents[k].count = 0;
            }
            int[] active = activeTiles;
            for (int ty = 0; ty < tilesY; ty++) {
                for (int k = 0; k < n; k++) {
                    useStepRotation(k);
                    stepEvents = batchEvents[k];
                    boolean[] unchanged = batchUnchanged[k];
                    long endUs = batchEndUs[k];
                    double start = batchStartUs[k];
                    double end = endUs;
                    double span = end - start;
                    int activeCount = 0;
                    for (int tx = 0; tx < tilesX; tx++) {
                        int tile = ty * tilesX + tx;
                        if (!unchanged[tile]) {
                            active[activeCount++] = tx;
                            tileHoldMaxUs[tile] = Double.NEGATIVE_INFINITY;
                        } else if (tileHoldMaxUs[tile] > start) {
                            holdUnchanged(tx, ty, start);
                        }
                    }
                    if (activeCount == 0) {
                        continue;
                    }
                    // Row by row, so that the events come in the same pixel order as from a full-frame pass.
                    int rowEnd = Math.min(height, (ty + 1) * TILE_PX);
                    for (int v = ty * TILE_PX; v < rowEnd; v++) {
                        for (int a = 0; a < activeCount; a++) {
                            int tx = active[a];
                            int tile = ty * tilesX + tx;
                            int from = v * width + tx * TILE_PX;
                            int to = v * width + Math.min(width, (tx + 1) * TILE_PX);
                            tileHoldMaxUs[tile] = Math.max(tileHoldMaxUs[tile], advance(from, to, start, end, endUs, span));
                        }
                    }
                }
            }
        }

        /** Adds the noise and hot-pixel events of step {@code k} of the batch and appends its events, sorted. */
        private void finishStep(int k) {
            stepEvents = batchEvents[k];
            long startUs = batchStartUs[k];
            long endUs = batchEndUs[k];
            double end = endUs;
            while (nextNoiseUs < end) {
                long ts = (long) Math.floor(nextNoiseUs);
                int pixel = noiseRandom.nextInt(pixels);
                boolean on = noiseRandom.nextBoolean();
                addStepEvent(ts, pixel, on, EventKind.NOISE);
                nextNoiseUs += exponential();
            }
            while (nextHotUs < endUs) {
                addStepEvent(nextHotUs, hotPixel, true, EventKind.HOT_PIXEL);
                nextHotUs += config.hotPixelPeriodUs();
            }
            appendSorted(startUs, endUs);
        }

        /**
         * Advances pixels [firstPixel, endPixel) (one row of one tile) over the step; returns the latest
         * hold end among them (us after t0).
         */
        private double advance(int firstPixel, int endPixel, double start, double end, long endUs, double span) {
            double holdMax = Double.NEGATIVE_INFINITY;
            for (int i = firstPixel; i < endPixel; i++) {
                double intensity = intensity(i);
                double previous = intensityPrev[i];
                intensityPrev[i] = intensity;
                double hold = holdEndUs[i];
                if (hold <= start && intensity > quietLow[i] && intensity < quietHigh[i]) {
                    // Out of reset and inside the band: no crossing, nothing changes but the intensity.
                    holdMax = Math.max(holdMax, hold);
                    continue;
                }
                double l0 = logOf(previous);
                // Flat areas (most of the Fig. 5 paper) give the same intensity again: skip the log.
                double l1 = intensity == previous ? l0 : logOf(intensity);
                if (hold >= end) {
                    setRef(i, l1);
                    holdMax = Math.max(holdMax, hold);
                    continue;
                }
                double ref = logRef[i];
                double slope = (l1 - l0) / span;
                double from = start;
                if (hold > start) {
                    ref = l0 + slope * (hold - start);
                    from = hold;
                }
                double on = thresholdOn[i];
                double off = thresholdOff[i];
                while (true) {
                    boolean isOn;
                    double level;
                    if (l1 > ref + on) {
                        isOn = true;
                        level = ref + on;
                    } else if (l1 < ref - off) {
                        isOn = false;
                        level = ref - off;
                    } else {
                        break;
                    }
                    double tc = slope != 0 ? start + (level - l0) / slope : from;
                    if (tc < from) {
                        tc = from;
                    }
                    long ts = (long) Math.floor(tc);
                    if (ts >= endUs) {
                        ts = endUs - 1;
                    }
                    addStepEvent(ts, i, isOn, EventKind.SIGNAL);
                    ref = level;
                    if (refractoryUs > 0) {
                        hold = Math.max(ts + refractoryUs, tc);
                        if (hold >= end) {
                            ref = l1;
                            break;
                        }
                        ref = l0 + slope * (hold - start);
                        from = hold;
                    } else {
                        from = tc;
                    }
                }
                setRef(i, ref);
                holdEndUs[i] = hold;
                holdMax = Math.max(holdMax, hold);
            }
            return holdMax;
        }

        /**
         * The step for the pixels of tile (tx, ty), whose intensity is unchanged (the same double as
         * before): no level crossing; a pixel in reset (hold after {@code start}) gets Lref = L, as
         * {@link #advance} would set it.
         */
        private void holdUnchanged(int tx, int ty, double start) {
            int rowEnd = Math.min(height, (ty + 1) * TILE_PX);
            int colEnd = Math.min(width, (tx + 1) * TILE_PX);
            for (int v = ty * TILE_PX; v < rowEnd; v++) {
                for (int i = v * width + tx * TILE_PX; i < v * width + colEnd; i++) {
                    if (holdEndUs[i] > start) {
                        setRef(i, logOf(intensityPrev[i]));
                    }
                }
            }
        }

        /**
         * Marks the tiles that see one and the same intensity now as at the last step (the scene says so
         * for the cone of the tile's rays, half a pixel beyond its outer pixel centres): their pixels
         * cannot change or emit. A tile is skipped only from its second uniform step on, so its pixels'
         * stored intensities were computed from that same value (every sample point sees it).
         */
        private void markUnchangedTiles() {
            for (int by = 0; by < blocksY; by++) {
                for (int bx = 0; bx < blocksX; bx++) {
                    double blockValue = uniformSeen(blockCornerX, blockCornerY, by * blocksX + bx);
                    int tyEnd = Math.min(tilesY, (by + 1) * BLOCK_TILES);
                    int txEnd = Math.min(tilesX, (bx + 1) * BLOCK_TILES);
                    for (int ty = by * BLOCK_TILES; ty < tyEnd; ty++) {
                        for (int tx = bx * BLOCK_TILES; tx < txEnd; tx++) {
                            int t = ty * tilesX + tx;
                            double value = blockValue == blockValue ? blockValue : uniformSeen(tileCornerX, tileCornerY, t);
                            tileUnchanged[t] = value == tileValue[t];
                            tileValue[t] = value;
                        }
                    }
                }
            }
        }

        /** The uniform intensity seen by the rectangle with corner bearings {@code 4 k .. 4 k + 3}, or NaN. */
        private double uniformSeen(double[] cornerX, double[] cornerY, int k) {
            double[] r = rotation;
            double[] dirs = tileDirs;
            for (int c = 0; c < 4; c++) {
                double bx = cornerX[4 * k + c];
                double by = cornerY[4 * k + c];
                dirs[3 * c] = r[0] * bx + r[1] * by + r[2];
                dirs[3 * c + 1] = r[3] * bx + r[4] * by + r[5];
                dirs[3 * c + 2] = r[6] * bx + r[7] * by + r[8];
            }
            return scene.uniformIntensityWithin(dirs);
        }

        private void addStepEvent(long tsUs, int pixel, boolean on, byte kind) {
            stepEvents.add(tsUs, pixel, on, kind);
        }

        /** Stable counting sort of the step's events by timestamp, into the chunk, with their truth. */
        private void appendSorted(long startUs, long endUs) {
            StepEvents e = stepEvents;
            long[] stepTsUs = e.tsUs;
            int[] stepPixel = e.pixel;
            byte[] stepPolarity = e.polarity;
            byte[] stepKind = e.kind;
            int n = e.count;
            if (n == 0) {
                return;
            }
            int span = (int) (endUs - startUs);
            java.util.Arrays.fill(bucket, 0, span + 1, 0);
            for (int k = 0; k < n; k++) {
                bucket[(int) (stepTsUs[k] - startUs) + 1]++;
            }
            for (int b = 1; b <= span; b++) {
                bucket[b] += bucket[b - 1];
            }
            int base = chunk.events.size;
            chunk.ensureEventCapacity(base + n);
            long[] outTs = chunk.events.timestampUs;
            int[] outX = chunk.events.xPx;
            int[] outY = chunk.events.yPx;
            byte[] outPol = chunk.events.polarity;
            byte[] outFlags = chunk.events.flags;
            for (int k = 0; k < n; k++) {
                int j = base + bucket[(int) (stepTsUs[k] - startUs)]++;
                int p = stepPixel[k];
                outTs[j] = t0Us + stepTsUs[k];
                outX[j] = p % width;
                outY[j] = p / width;
                outPol[j] = stepPolarity[k];
                outFlags[j] = 0;
                chunk.kind[j] = stepKind[k];
            }
            long lastTs = Long.MIN_VALUE;
            for (int j = base; j < base + n; j++) {
                if (outTs[j] != lastTs) {
                    lastTs = outTs[j];
                    motion.orientation((lastTs - t0Us) * 1e-6, truthRotation);
                }
                if (pixelBearingX != null) {
                    int p = outY[j] * width + outX[j];
                    GroundTruth.fromBearing(camera, truthRotation, pixelBearingX[p], pixelBearingY[p], truth);
                } else {
                    GroundTruth.stabilizedPositionPx(camera, truthRotation, outX[j], outY[j], truth);
                }
                chunk.truthXPx[j] = truth[0];
                chunk.truthYPx[j] = truth[1];
            }
            chunk.events.size = base + n;
        }
    }

    /** The events of one step before sorting (grown when needed, reused from batch to batch). */
    private static final class StepEvents {
        long[] tsUs = new long[1024];
        int[] pixel = new int[1024];
        byte[] polarity = new byte[1024];
        byte[] kind = new byte[1024];
        int count;

        void add(long ts, int p, boolean on, byte k) {
            if (count == tsUs.length) {
                int c = count * 2;
                tsUs = java.util.Arrays.copyOf(tsUs, c);
                pixel = java.util.Arrays.copyOf(pixel, c);
                polarity = java.util.Arrays.copyOf(polarity, c);
                kind = java.util.Arrays.copyOf(kind, c);
            }
            int i = count++;
            tsUs[i] = ts;
            pixel[i] = p;
            polarity[i] = (byte) (on ? 1 : 0);
            kind[i] = k;
        }
    }
}

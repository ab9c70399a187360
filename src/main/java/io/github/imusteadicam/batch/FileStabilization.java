package io.github.imusteadicam.batch;

import io.github.imusteadicam.core.Stabilizer;
import io.github.imusteadicam.core.StabilizerConfig;
import io.github.imusteadicam.core.calibration.MotionCalibrator;
import io.github.imusteadicam.core.calibration.ParameterEstimate;
import io.github.imusteadicam.core.warp.OffArrayPolicy;
import io.github.imusteadicam.core.imu.GyroCalibration;
import io.github.imusteadicam.io.Aedat2Reader;
import io.github.imusteadicam.io.RecordingChunk;
import io.github.imusteadicam.io.RecordingFiles;
import io.github.imusteadicam.io.RecordingInfo;
import io.github.imusteadicam.io.RecordingReader;
import io.github.imusteadicam.io.RecordingWriter;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.function.Function;
import java.util.function.LongConsumer;

/**
 * Stabilizes one recording into one output file, chunk by chunk in bounded memory: an optional first
 * pass for the calibration segment, then read, feed the IMU, warp, write. The output keeps the IMU and
 * the pass-through records; it is written to a temporary file beside the output and renamed only when
 * complete, and deleted on any failure.
 */
public final class FileStabilization {

    /**
     * How to run.
     *
     * @param outputFormat a format name for {@link RecordingFiles#create}, or null for the output's extension
     * @param configFor the stabilizer configuration for the recording's header
     * @param calibrationSegmentUs {start, end} relative to the first record, or null for none
     * @param passThroughWithoutImu copy the events unchanged when the recording has no IMU samples
     * @param holdBack keep events newer than the newest IMU sample until the next chunk (see {@link ChunkStabilizer})
     * @param progressBytes told the reader's byte position after each chunk, or null
     * @param autoCalibrate self-calibrate from the recording first (then stabilize with the estimate when it
     *     does not make the output less sharp), or null for no self-calibration
     */
    public record Settings(
            String outputFormat,
            Function<RecordingInfo, StabilizerConfig> configFor,
            long[] calibrationSegmentUs,
            boolean passThroughWithoutImu,
            boolean holdBack,
            LongConsumer progressBytes,
            MotionCalibrator.Settings autoCalibrate) {}

    private FileStabilization() {}

    public static StabilizationSummary run(Path in, Path out, Settings s)
            throws IOException, StabilizationRefusedException {
        long start = System.nanoTime();
        List<String> notes = new ArrayList<>();
        String inFormat = RecordingFiles.detectFormat(in);
        String outFormat = s.outputFormat() != null ? RecordingFiles.normalizeFormat(s.outputFormat())
                : RecordingFiles.formatForExtension(out);
        long inBytes = Files.size(in);
        StabilizerConfig config;
        try (RecordingReader r = RecordingFiles.open(in)) {
            RecordingInfo info = r.info();
            checkStreams(in, info, s.passThroughWithoutImu());
            config = s.configFor().apply(info);
        }
        if (s.calibrationSegmentUs() != null) {
            notes.add(calibrateFrom(in, config, s.calibrationSegmentUs()));
        }
        if (s.autoCalibrate() != null && info0Imu(in)) {
            RecordingCalibration.Result cal = RecordingCalibration.run(in, config, RecordingCalibration.DEFAULT_SECONDS,
                    s.autoCalibrate(), null);
            notes.add("--auto-calibrate: " + cal.calibration().message());
            for (ParameterEstimate e : cal.calibration().estimates()) {
                notes.add("  " + e.describe());
            }
            notes.add("  " + cal.calibration().gravityCheck());
            notes.add("  " + cal.sharpness().describe());
            notes.add("  estimate " + cal.decision());
            config = cal.chosen();
        }
        Path temp = OutputFiles.createTemp(out);
        try {
            StabilizationSummary summary = stabilize(in, temp, out, inFormat, outFormat, inBytes, config, s, notes, start);
            OutputFiles.commit(temp, out);
            return summary;
        } catch (IOException | StabilizationRefusedException | RuntimeException | Error e) {
            OutputFiles.discard(temp, e);
            throw e;
        }
    }

    /**
     * The first pass of --calibrate-from: measures the bias over {@code segmentUs} (relative to the first
     * record) and sets it in {@code config}; returns the calibrator's sentence.
     *
     * @throws StabilizationRefusedException with the calibrator's message when the camera moved
     */
    public static String calibrateFrom(Path in, StabilizerConfig config, long[] segmentUs)
            throws IOException, StabilizationRefusedException {
        GyroCalibration cal;
        try (RecordingReader r = RecordingFiles.open(in)) {
            cal = SegmentCalibration.measure(r, config, segmentUs[0], segmentUs[1]);
        }
        String seg = String.format(Locale.ROOT, "--calibrate-from %.3f:%.3f", segmentUs[0] / 1e6, segmentUs[1] / 1e6);
        if (!cal.accepted()) {
            throw new StabilizationRefusedException(in + ": " + seg + ": " + cal.message());
        }
        double[] b = cal.biasDegPerS();
        config.setBiasDegPerS(b[0], b[1], b[2]);
        return seg + ": " + cal.message();
    }

    /** True when the recording has an IMU stream to calibrate with. */
    private static boolean info0Imu(Path in) throws IOException {
        try (RecordingReader r = RecordingFiles.open(in)) {
            return r.info().hasImu();
        }
    }

    /** Refuses a recording without an event stream, or without IMU unless allowed. */
    public static void checkStreams(Path in, RecordingInfo info, boolean passThroughWithoutImu)
            throws StabilizationRefusedException {
        if (info.widthPx() <= 0 || info.heightPx() <= 0) {
            throw new StabilizationRefusedException(in + ": the recording has no event stream with a sensor size");
        }
        if (!info.hasImu() && !passThroughWithoutImu) {
            throw new StabilizationRefusedException(in + ": the recording has no IMU stream, so there is nothing to "
                    + "stabilize with; give --pass-through-without-imu to copy its events unchanged");
        }
    }

    private static StabilizationSummary stabilize(Path in, Path temp, Path out, String inFormat, String outFormat,
            long inBytes, StabilizerConfig config, Settings s, List<String> notes, long start)
            throws IOException, StabilizationRefusedException {
        // Every writer leaves events off the array out (a file cannot hold them), so the core neither
        // compacts the chunks (about 2 ns per event) nor sets their flags (a quarter of the warp on a
        // pan that moves a quarter of the events off the array): it only counts them.
        Stabilizer st = new Stabilizer(config.copy().setOffArrayPolicy(OffArrayPolicy.FLAG));
        ChunkStabilizer feeder = new ChunkStabilizer(st, s.holdBack());
        feeder.setFlagOffArray(false);
        RecordingChunk chunk = new RecordingChunk(1 << 16, 1024);
        long readNs = 0;
        long warpNs = 0;
        // warp, write: added to by writeAll
        long[] timing = new long[2];
        long passThrough = 0;
        long skipped;
        try (RecordingReader r = RecordingFiles.open(in)) {
            RecordingWriter w = RecordingFiles.create(temp, r.info(), outFormat);
            try {
                while (true) {
                    long t0 = System.nanoTime();
                    boolean more = r.read(chunk);
                    long t1 = System.nanoTime();
                    readNs += t1 - t0;
                    if (!more) {
                        break;
                    }
                    feeder.process(chunk);
                    long t2 = System.nanoTime();
                    warpNs += t2 - t1;
                    passThrough += writeAll(feeder, w, timing);
                    if (s.progressBytes() != null) {
                        s.progressBytes().accept(r.position());
                    }
                }
                feeder.flush();
                passThrough += writeAll(feeder, w, timing);
            } finally {
                long t = System.nanoTime();
                w.close();
                timing[1] += System.nanoTime() - t;
            }
            skipped = w.skippedPassThrough();
            if (r instanceof Aedat2Reader a2 && a2.droppedIncompleteImuSamples() > 0) {
                notes.add(a2.droppedIncompleteImuSamples() + " incomplete IMU sample(s) dropped by the reader ("
                        + a2.strayImuWords() + " stray IMU words)");
            }
        }
        if (st.stats().imuUsed == 0) {
            if (!s.passThroughWithoutImu()) {
                throw new StabilizationRefusedException(in + ": the recording holds no IMU samples, so there is nothing "
                        + "to stabilize with; give --pass-through-without-imu to copy its events unchanged");
            }
            notes.add("no IMU samples: the events were copied unchanged (--pass-through-without-imu)");
        }
        if (skipped > 0) {
            notes.add(skipped + " pass-through record(s) of " + inFormat + " cannot be written as " + outFormat + " and were left out");
        }
        return new StabilizationSummary(in, out, inFormat, outFormat, inBytes, copy(st), passThrough - skipped, skipped,
                readNs, warpNs + timing[0], timing[1], System.nanoTime() - start, notes);
    }

    /** Warps and writes the chunks the feeder has ready; returns their pass-through records; times into {warp, write}. */
    private static int writeAll(ChunkStabilizer feeder, RecordingWriter w, long[] timing) throws IOException {
        int passThrough = 0;
        while (true) {
            long t0 = System.nanoTime();
            RecordingChunk done = feeder.next();
            long t1 = System.nanoTime();
            timing[0] += t1 - t0;
            if (done == null) {
                return passThrough;
            }
            passThrough += done.passThrough.size();
            w.write(done);
            timing[1] += System.nanoTime() - t1;
        }
    }

    private static io.github.imusteadicam.core.StabilizerStats copy(Stabilizer st) {
        io.github.imusteadicam.core.StabilizerStats c = new io.github.imusteadicam.core.StabilizerStats();
        c.add(st.stats());
        c.eventsOut = c.eventsIn - c.offArray; // flagged events are not written
        return c;
    }
}

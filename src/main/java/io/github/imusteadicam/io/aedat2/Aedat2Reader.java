package io.github.imusteadicam.io.aedat2;

import io.github.imusteadicam.core.EventBatch;
import io.github.imusteadicam.core.camera.SensorPreset;
import io.github.imusteadicam.core.imu.AxisMapping;
import io.github.imusteadicam.core.imu.ImuBatch;
import io.github.imusteadicam.io.ByteViews;
import io.github.imusteadicam.io.ChannelInput;
import io.github.imusteadicam.io.ReaderOptions;
import io.github.imusteadicam.io.RecordingChunk;
import io.github.imusteadicam.io.RecordingFormat;
import io.github.imusteadicam.io.RecordingFormatException;
import io.github.imusteadicam.io.RecordingInfo;
import io.github.imusteadicam.io.RecordingReader;
import io.github.imusteadicam.io.TimestampOrderException;
import io.github.imusteadicam.io.TruncatedRecordingException;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Streaming reader for jAER AEDAT 2.0: '#' header lines, then big-endian records of int32 address and
 * int32 timestamp (us). Decodes DAVIS addresses (DVS events, 7-word IMU samples; APS and special words
 * pass through) and DVS128 addresses.
 *
 * <p>Coordinates: camera frame x = sizeX-1-rawx, y = sizeY-1-rawy ((0,0) top-left; jAER itself shows
 * x = sizeX-1-rawx with y up). IMU: raw words / LSB scale in the DAVIS chip axes, no sign flips
 * ({@link AxisMapping#DAVIS_RAW}); temperature raw/340 + 35 C.
 *
 * <p>Timestamps are unsigned 32-bit and unwrapped to a monotonic long by these rules (all record kinds
 * take part):
 * <ul>
 *   <li>a wrap (add 2^32) is a step from within 2^30 us of 2^32 to within 2^30 us of 0 that the
 *       following records (up to {@value #WRAP_CONFIRM_RECORDS}) confirm by going on forward from there,
 *       still near 0;</li>
 *   <li>an isolated spike is one record whose time leaves the line of its neighbours: a step back that
 *       the next record undoes, or a forward step of more than 2^24 us after which the next record lies
 *       between the two;</li>
 *   <li>any other decrease is a backward run.</li>
 * </ul>
 * Spikes and backward runs are errors ({@link TimestampOrderException}, with the record's offset)
 * unless {@link ReaderOptions#lenientTimestamps()} is set; then the record gets the previous record's
 * time (clamped) and is counted ({@link #nonMonotonicTimestamps()}, {@link #timestampSpikes()},
 * {@link #notes()}). A record that stays behind for more than {@value #MAX_REPAIRED_RUN} records is an
 * error even then: that is not a glitch (two recordings joined, a clock reset).
 *
 * <p>IMU samples: seven consecutive words with codes 0..6; the sample takes the timestamp of its code-0
 * word. A sample interrupted by another record, out of sequence, or cut by the end of the file is
 * dropped and counted ({@link #droppedIncompleteImuSamples()}, {@link #strayImuWords()}), as jAER does.
 *
 * <p>Errors (wrong magic, truncated last record, bad timestamps) are raised after every complete record
 * before them was delivered: the read that meets one returns what it has, the next read throws.
 */
public final class Aedat2Reader implements RecordingReader {
    public static final String MAGIC = "#!AER-DAT2.0";

    /** The MPU-6150 scales selectable in jAER (ImuGyroScale, ImuAccelScale). */
    static final int[] GYRO_FULL_SCALES_DEG_PER_S = {250, 500, 1000, 2000};
    /** LSB per deg/s; the MPU-6150 datasheet value 65.5 for 500 deg/s (jAER's enum says 63.5, a typo). */
    static final double[] GYRO_LSB_PER_DEG_PER_S = {131.0, 65.5, 32.8, 16.4};
    static final int[] ACCEL_FULL_SCALES_G = {2, 4, 8, 16};
    static final double[] ACCEL_LSB_PER_G = {16384.0, 8192.0, 4096.0, 2048.0};
    static final double DEFAULT_GYRO_LSB_PER_DEG_PER_S = 32.8;
    static final double DEFAULT_ACCEL_LSB_PER_G = 4096.0;
    static final double TEMPERATURE_LSB_PER_C = 340.0;
    static final double TEMPERATURE_OFFSET_C = 35.0;

    static final String KIND_APS = "aps";
    static final String KIND_SPECIAL = "special";

    private static final long WRAP_US = 1L << 32;
    /** A wrap goes from within this of 2^32 to within this of 0. */
    private static final long NEAR_WRAP_US = 1L << 30;
    /** A forward step larger than this is checked against the next record for a spike. */
    private static final long FORWARD_CHECK_US = 1L << 24;
    static final int WRAP_CONFIRM_RECORDS = 4;
    static final int MAX_REPAIRED_RUN = 4096;
    /** What the slow path of the timestamp check tells the decode loop. */
    private static final int ACCEPT = 0;
    private static final int WRAP = 1;
    private static final int CLAMP = 2;
    private static final int STOP = 3;
    private static final int IMU_BITS = 0x80000C00;
    private static final int DVS_SPECIAL_BIT = 0x400;
    private static final int DVS128_SPECIAL_BITS = 0x80008000;
    private static final int MAX_RUN_BYTES = 1 << 20;

    private static final Pattern GYRO_SCALE = Pattern.compile("key=\"(?:[\\w.]*\\.)?ImuGyroScale\"\\s+value=\"GyroFullScaleDegPerSec(\\d{1,9})\"");
    private static final Pattern ACCEL_SCALE = Pattern.compile("key=\"(?:[\\w.]*\\.)?ImuAccelScale\"\\s+value=\"ImuAccelScaleG(\\d{1,9})\"");
    private static final Pattern GYRO_CONFIG = Pattern.compile("key=\"(?:[\\w.]*\\.)?imu3_GYRO_CONFIG\"\\s+value=\"(\\d{1,9})\"");
    private static final Pattern ACCEL_CONFIG = Pattern.compile("key=\"(?:[\\w.]*\\.)?imu4_ACCEL_CONFIG\"\\s+value=\"(\\d{1,9})\"");

    private final ChannelInput in;
    private final RecordingInfo info;
    private final String imuScaleSource;
    private final int chunkRecords;
    private final boolean lenient;
    private final boolean salvage;
    private String salvageNote;
    private final boolean dvs128;
    private final int xMax;
    private final int yMax;
    private final double gyroLsb;
    private final double accelLsb;

    private long lastRawTs = -1;
    private long wrapOffsetUs;
    private final int[] imuRaw = new int[7];
    private int imuNext;
    private long imuTsUs;
    private byte[] runBytes = new byte[256];
    private int runLen;
    private String runKind;
    private long runTsUs;
    private RecordingFormatException pending;
    private boolean done;

    private long droppedIncompleteImuSamples;
    private long strayImuWords;
    private long nonMonotonicTimestamps;
    private long timestampSpikes;
    private long firstRepairOffset = -1;
    private long lastRepairOffset = -1;
    private int repairedRun;
    private int lookaheadBytes = 8;
    private long timestampWraps;

    private Aedat2Reader(ChannelInput in, ReaderOptions options) throws IOException {
        this.in = in;
        this.chunkRecords = options.chunkRecords();
        this.lenient = options.lenientTimestamps();
        this.salvage = options.salvage();
        Path file = in.file;
        if (in.size() == 0) {
            throw new RecordingFormatException(file, 0, "empty file (expected an '" + MAGIC + "' header)");
        }
        String first = ChannelInput.firstLine(file).trim();
        if (!first.equals(MAGIC)) {
            throw new RecordingFormatException(file, 0, "not an AEDAT 2.0 file: first line is '" + ChannelInput.abbreviate(first)
                    + "', expected '" + MAGIC + "'");
        }
        List<String> lines = in.readHeaderLines(null);
        String header = String.join("\n", lines);
        String chip = null;
        for (String line : lines) {
            String l = line.substring(1).trim();
            if (l.startsWith("AEChip:")) {
                chip = l.substring("AEChip:".length()).trim();
                break;
            }
        }
        if (chip == null) {
            throw new RecordingFormatException(file, 0, "the header has no '# AEChip:' line, so the address layout is unknown");
        }
        SensorPreset model = SensorPreset.aedatByName(chip);
        if (model == null) {
            throw new RecordingFormatException(file, 0, "unsupported AEChip '" + chip
                    + "' (known: DVS128, DAVIS240*, DVS240, DAVIS346*, Davis128, Davis208*, Davis640*)");
        }
        dvs128 = model.dvs128Addresses;
        xMax = model.widthPx - 1;
        yMax = model.heightPx - 1;

        double g = 0;
        double a = 0;
        String src = "none (no IMU)";
        if (model.hasImu) {
            Matcher m = GYRO_SCALE.matcher(header);
            int gi = m.find() ? indexOf(GYRO_FULL_SCALES_DEG_PER_S, Integer.parseInt(m.group(1))) : -1;
            Matcher ma = ACCEL_SCALE.matcher(header);
            int ai = ma.find() ? indexOf(ACCEL_FULL_SCALES_G, Integer.parseInt(ma.group(1))) : -1;
            String gsrc = "header ImuGyroScale";
            String asrc = "header ImuAccelScale";
            if (gi < 0) {
                // the MPU register written by jAER: FS_SEL in bits 4:3
                Matcher c = GYRO_CONFIG.matcher(header);
                gi = c.find() ? (Integer.parseInt(c.group(1)) >> 3) & 3 : -1;
                gsrc = gi < 0 ? "default" : "header imu3_GYRO_CONFIG";
            }
            if (ai < 0) {
                Matcher c = ACCEL_CONFIG.matcher(header);
                ai = c.find() ? (Integer.parseInt(c.group(1)) >> 3) & 3 : -1;
                asrc = ai < 0 ? "default" : "header imu4_ACCEL_CONFIG";
            }
            g = gi < 0 ? DEFAULT_GYRO_LSB_PER_DEG_PER_S : GYRO_LSB_PER_DEG_PER_S[gi];
            a = ai < 0 ? DEFAULT_ACCEL_LSB_PER_G : ACCEL_LSB_PER_G[ai];
            src = "gyro " + g + " LSB/(deg/s) from " + gsrc + ", accel " + a + " LSB/g from " + asrc;
        }
        gyroLsb = g;
        accelLsb = a;
        imuScaleSource = src;
        String simpleName = chip.substring(chip.lastIndexOf('.') + 1);
        info = new RecordingInfo(RecordingFormat.AEDAT2, simpleName, model.widthPx, model.heightPx, model.hasImu,
                AxisMapping.DAVIS_RAW, g, a, header);
    }

    public static Aedat2Reader open(Path file) throws IOException {
        return open(file, ReaderOptions.DEFAULT);
    }

    public static Aedat2Reader open(Path file, ReaderOptions options) throws IOException {
        ChannelInput in = new ChannelInput(file, ByteOrder.BIG_ENDIAN);
        try {
            return new Aedat2Reader(in, options);
        } catch (IOException | RuntimeException e) {
            in.close();
            throw e;
        }
    }

    @Override
    public RecordingInfo info() {
        return info;
    }

    /** Where the IMU scales came from (header entry, MPU register value, or the 1000 deg/s / 8 g default). */
    public String imuScaleSource() {
        return imuScaleSource;
    }

    @Override
    public long droppedIncompleteImuSamples() {
        return droppedIncompleteImuSamples;
    }

    /** IMU words that did not end up in a complete sample. */
    public long strayImuWords() {
        return strayImuWords;
    }

    /** Records whose timestamp a lenient read clamped to the previous record's (spikes and backward runs). */
    public long nonMonotonicTimestamps() {
        return nonMonotonicTimestamps;
    }

    /** Of {@link #nonMonotonicTimestamps()}, the isolated spikes. */
    public long timestampSpikes() {
        return timestampSpikes;
    }

    /** Byte offset of the first record whose timestamp was repaired, or -1. */
    public long firstTimestampRepairOffset() {
        return firstRepairOffset;
    }

    @Override
    public List<String> notes() {
        List<String> notes = new java.util.ArrayList<>();
        if (droppedIncompleteImuSamples > 0) {
            notes.add(droppedIncompleteImuSamples + " incomplete IMU sample(s) dropped by the reader (" + strayImuWords
                    + " stray IMU words)");
        }
        if (salvageNote != null) {
            notes.add(salvageNote);
        }
        if (nonMonotonicTimestamps > 0) {
            notes.add(String.format(java.util.Locale.ROOT, "%,d timestamp(s) repaired (clamped to the previous record's):"
                    + " %,d isolated spike(s), %,d in backward runs; the first at byte %,d", nonMonotonicTimestamps,
                    timestampSpikes, nonMonotonicTimestamps - timestampSpikes, firstRepairOffset));
        }
        return notes;
    }

    /** 32-bit timestamp wraps unwrapped so far. */
    public long timestampWraps() {
        return timestampWraps;
    }

    @Override
    public long position() {
        return in.offset();
    }

    @Override
    public boolean read(RecordingChunk chunk) throws IOException {
        chunk.clear();
        if (pending != null) {
            throw pending;
        }
        if (done) {
            return false;
        }
        chunk.events.ensureCapacity(chunkRecords);
        chunk.imu.ensureCapacity(chunkRecords / 7 + 1);
        int records = 0;
        while (records < chunkRecords && pending == null) {
            int need = lookaheadBytes;
            lookaheadBytes = 8;
            // a timestamp check may ask for the records after the current one (it gets what the file has)
            if (!in.ensure(need) && !in.ensure(8)) {
                atEnd();
                break;
            }
            records += dvs128 ? decodeDvs128(chunk, chunkRecords - records) : decodeDavis(chunk, chunkRecords - records);
        }
        flushRun(chunk);
        if (chunk.events.size == 0 && chunk.imu.size == 0 && chunk.passThrough.isEmpty()) {
            if (pending != null) {
                throw pending;
            }
            return false;
        }
        return true;
    }

    private void atEnd() {
        done = true;
        if (imuNext != 0) {
            dropPartialImu();
        }
        int rest = in.buf.remaining();
        if (rest > 0) {
            TruncatedRecordingException e = new TruncatedRecordingException(in.file, in.offset(), "truncated record: the"
                    + " file ends " + rest + " bytes into an 8-byte record", rest);
            if (salvage) {
                salvageNote = e.salvageNote();
            } else {
                pending = e;
            }
        }
    }

    /** Decodes up to {@code maxRecords} buffered DAVIS records; returns how many were consumed. */
    private int decodeDavis(RecordingChunk chunk, int maxRecords) {
        ByteBuffer b = in.buf;
        final byte[] raw = b.array(); // heap buffer, offset 0 (ChannelInput): plain array reads are cheaper
        int p = b.position();
        final int start = p;
        final int end = p + Math.min(b.remaining() >>> 3, maxRecords) * 8;
        EventBatch ev = chunk.events;
        final long[] ets = ev.timestampUs;
        final int[] ex = ev.xPx;
        final int[] ey = ev.yPx;
        final byte[] ep = ev.polarity;
        final byte[] ef = ev.flags;
        int n = ev.size;
        final int xm = xMax;
        final int ym = yMax;
        long last = lastRawTs;
        long offset = wrapOffsetUs;
        for (; p < end; p += 8) {
            final int a = (int) ByteViews.INT_BE.get(raw, p);
            long u = (int) ByteViews.INT_BE.get(raw, p + 4) & 0xFFFFFFFFL;
            if (u < last || (u - last > FORWARD_CHECK_US && last >= 0)) {
                int act = irregularTimestamp(p, last, u);
                if (act == STOP) {
                    break;
                } else if (act == WRAP) {
                    offset += WRAP_US;
                } else if (act == CLAMP) {
                    u = last;
                }
            }
            last = u;
            final long t = offset + u;
            if ((a & (0x80000000 | DVS_SPECIAL_BIT)) == 0) {
                if ((imuNext | runLen) != 0) {
                    interrupt(chunk);
                }
                ets[n] = t;
                ex[n] = xm - ((a >>> 12) & 0x3FF);
                ey[n] = ym - ((a >>> 22) & 0x1FF);
                ep[n] = (byte) ((a >>> 11) & 1);
                ef[n] = 0;
                n++;
            } else if ((a & IMU_BITS) == IMU_BITS) {
                if (runLen != 0) {
                    flushRun(chunk);
                }
                imuWord(chunk.imu, a, t);
            } else {
                if (imuNext != 0) {
                    dropPartialImu();
                }
                appendRun(chunk, a < 0 ? KIND_APS : KIND_SPECIAL, t, a, (int) u);
            }
        }
        ev.size = n;
        lastRawTs = last;
        wrapOffsetUs = offset;
        b.position(p);
        return (p - start) >>> 3;
    }

    /** DVS128 layout: x bits 1..7, y bits 8..14, bit 0 = 1 means OFF (jAER's DVS128 extractor flips it). */
    private int decodeDvs128(RecordingChunk chunk, int maxRecords) {
        ByteBuffer b = in.buf;
        final byte[] raw = b.array(); // heap buffer, offset 0 (ChannelInput): plain array reads are cheaper
        int p = b.position();
        final int start = p;
        final int end = p + Math.min(b.remaining() >>> 3, maxRecords) * 8;
        EventBatch ev = chunk.events;
        final long[] ets = ev.timestampUs;
        final int[] ex = ev.xPx;
        final int[] ey = ev.yPx;
        final byte[] ep = ev.polarity;
        final byte[] ef = ev.flags;
        int n = ev.size;
        final int xm = xMax;
        final int ym = yMax;
        long last = lastRawTs;
        long offset = wrapOffsetUs;
        for (; p < end; p += 8) {
            final int a = (int) ByteViews.INT_BE.get(raw, p);
            long u = (int) ByteViews.INT_BE.get(raw, p + 4) & 0xFFFFFFFFL;
            if (u < last || (u - last > FORWARD_CHECK_US && last >= 0)) {
                int act = irregularTimestamp(p, last, u);
                if (act == STOP) {
                    break;
                } else if (act == WRAP) {
                    offset += WRAP_US;
                } else if (act == CLAMP) {
                    u = last;
                }
            }
            last = u;
            final long t = offset + u;
            if ((a & DVS128_SPECIAL_BITS) == 0) {
                if (runLen != 0) {
                    flushRun(chunk);
                }
                ets[n] = t;
                ex[n] = xm - ((a >>> 1) & 0x7F);
                ey[n] = ym - ((a >>> 8) & 0x7F);
                ep[n] = (byte) (~a & 1);
                ef[n] = 0;
                n++;
            } else {
                appendRun(chunk, KIND_SPECIAL, t, a, (int) u);
            }
        }
        ev.size = n;
        lastRawTs = last;
        wrapOffsetUs = offset;
        b.position(p);
        return (p - start) >>> 3;
    }

    /**
     * The slow path of the timestamp rules (class comment) for the record at buffer index {@code p}, raw
     * time {@code u} after {@code last}: a confirmed wrap, a forward gap, or a spike or backward run to
     * repair (lenient) or to fail on; STOP when it set {@link #pending} or needs the following records read.
     */
    private int irregularTimestamp(int p, long last, long u) {
        ByteBuffer b = in.buf;
        int after = Math.max(0, (b.limit() - p - 8) >>> 3);
        if (u < last && last >= WRAP_US - NEAR_WRAP_US && u < NEAR_WRAP_US) {
            if (after < WRAP_CONFIRM_RECORDS && !in.atEof()) {
                return needRecordsAfter(WRAP_CONFIRM_RECORDS);
            }
            long prev = u;
            int k = 0;
            for (; k < Math.min(after, WRAP_CONFIRM_RECORDS); k++) {
                long v = rawTimestamp(p + 8 * (k + 1));
                if (v < prev || v >= NEAR_WRAP_US) {
                    break;
                }
                prev = v;
            }
            if (k == Math.min(after, WRAP_CONFIRM_RECORDS)) {
                timestampWraps++;
                return WRAP;
            }
            return repairOrFail(p, last, u, true, String.format(java.util.Locale.ROOT,
                    "timestamp goes backwards from %d to %d us (raw 32-bit) for one record, and the record %d after it"
                    + " is back at %d us: not a 32-bit wrap (a wrap goes from near 2^32 to near 0 and the records"
                    + " after it go on from there)", last, u, k + 1, rawTimestamp(p + 8 * (k + 1))));
        }
        if (after < 1 && !in.atEof()) {
            return needRecordsAfter(1);
        }
        long next = after >= 1 ? rawTimestamp(p + 8) : -1;
        if (u < last) {
            boolean isolated = next >= last;
            return repairOrFail(p, last, u, isolated, isolated
                    ? String.format(java.util.Locale.ROOT, "timestamp goes backwards from %d to %d us (raw 32-bit) for one"
                            + " record, the next is at %d us: an isolated spike, not a 32-bit wrap", last, u, next)
                    : String.format(java.util.Locale.ROOT, "timestamp goes backwards from %d to %d us (raw 32-bit), and"
                            + " the next record does not return: not a 32-bit wrap (a wrap goes from near 2^32 to near 0)",
                            last, u));
        }
        if (next >= last && next < u) {
            return repairOrFail(p, last, u, true, String.format(java.util.Locale.ROOT, "timestamp jumps from %d to %d us"
                    + " (raw 32-bit) for one record and the next is back at %d us: an isolated spike", last, u, next));
        }
        return ACCEPT;
    }

    private int needRecordsAfter(int records) {
        lookaheadBytes = 8 * (records + 1);
        return STOP;
    }

    private long rawTimestamp(int p) {
        return in.buf.getInt(p + 4) & 0xFFFFFFFFL;
    }

    private int repairOrFail(int p, long last, long u, boolean spike, String what) {
        long at = in.offsetOf(p);
        if (!lenient) {
            pending = new TimestampOrderException(in.file, at, what);
            return STOP;
        }
        repairedRun = at == lastRepairOffset + 8 ? repairedRun + 1 : 1;
        lastRepairOffset = at;
        if (repairedRun > MAX_REPAIRED_RUN) {
            pending = new RecordingFormatException(in.file, at, "timestamps stay behind " + last + " us (raw 32-bit) for more"
                    + " than " + MAX_REPAIRED_RUN + " records: not a glitch a lenient read repairs (two recordings"
                    + " joined, or a clock reset?)");
            return STOP;
        }
        if (firstRepairOffset < 0) {
            firstRepairOffset = at;
        }
        nonMonotonicTimestamps++;
        if (spike) {
            timestampSpikes++;
        }
        return CLAMP;
    }

    private void interrupt(RecordingChunk chunk) {
        if (imuNext != 0) {
            dropPartialImu();
        }
        if (runLen != 0) {
            flushRun(chunk);
        }
    }

    private void imuWord(ImuBatch imu, int a, long t) {
        int code = (a >>> 28) & 7;
        int v = (short) (a >>> 12);
        if (code == 0) {
            if (imuNext != 0) {
                dropPartialImu();
            }
            imuRaw[0] = v;
            imuTsUs = t;
            imuNext = 1;
        } else if (code == imuNext) {
            imuRaw[code] = v;
            if (++imuNext == 7) {
                emitImu(imu);
                imuNext = 0;
            }
        } else {
            if (imuNext != 0) {
                dropPartialImu();
            }
            strayImuWords++;
        }
    }

    private void emitImu(ImuBatch imu) {
        int i = imu.size;
        if (i == imu.capacity()) {
            imu.ensureCapacity(i + 1);
        }
        int[] r = imuRaw;
        imu.timestampUs[i] = imuTsUs;
        imu.accelXG[i] = (float) (r[0] / accelLsb);
        imu.accelYG[i] = (float) (r[1] / accelLsb);
        imu.accelZG[i] = (float) (r[2] / accelLsb);
        imu.temperatureC[i] = (float) (r[3] / TEMPERATURE_LSB_PER_C + TEMPERATURE_OFFSET_C);
        imu.gyroXDegPerS[i] = (float) (r[4] / gyroLsb);
        imu.gyroYDegPerS[i] = (float) (r[5] / gyroLsb);
        imu.gyroZDegPerS[i] = (float) (r[6] / gyroLsb);
        imu.size = i + 1;
    }

    private void dropPartialImu() {
        strayImuWords += imuNext;
        droppedIncompleteImuSamples++;
        imuNext = 0;
    }

    /** Collects consecutive pass-through records of one kind into one payload (one allocation per run). */
    private void appendRun(RecordingChunk chunk, String kind, long t, int address, int rawTs) {
        if (runLen != 0 && (kind != runKind || runLen >= MAX_RUN_BYTES)) {
            flushRun(chunk);
        }
        if (runLen == 0) {
            runKind = kind;
            runTsUs = t;
        }
        if (runLen + 8 > runBytes.length) {
            runBytes = Arrays.copyOf(runBytes, runBytes.length * 2);
        }
        putIntBE(runBytes, runLen, address);
        putIntBE(runBytes, runLen + 4, rawTs);
        runLen += 8;
    }

    private void flushRun(RecordingChunk chunk) {
        if (runLen != 0) {
            chunk.passThrough.add(new RecordingChunk.PassThrough(RecordingFormat.AEDAT2, runKind, 0, runTsUs,
                    Arrays.copyOf(runBytes, runLen)));
            runLen = 0;
        }
    }

    static void putIntBE(byte[] b, int i, int v) {
        b[i] = (byte) (v >>> 24);
        b[i + 1] = (byte) (v >>> 16);
        b[i + 2] = (byte) (v >>> 8);
        b[i + 3] = (byte) v;
    }

    private static int indexOf(int[] values, int v) {
        for (int i = 0; i < values.length; i++) {
            if (values[i] == v) {
                return i;
            }
        }
        return -1;
    }

    @Override
    public void close() throws IOException {
        in.close();
    }
}

package io.github.imusteadicam.jaer;

import eu.seebetter.ini.chips.davis.imu.IMUSample;
import io.github.imusteadicam.core.HoldBack;
import io.github.imusteadicam.core.Stabilizer;
import io.github.imusteadicam.core.warp.ConstantWarp;
import io.github.imusteadicam.core.warp.OutputMode;
import java.util.Arrays;
import java.util.Iterator;
import java.util.Locale;
import net.sf.jaer.chip.EventExtractor2D;
import net.sf.jaer.event.ApsDvsEvent;
import net.sf.jaer.event.ApsDvsEventPacket;
import net.sf.jaer.event.BasicEvent;
import net.sf.jaer.event.EventPacket;
import net.sf.jaer.event.ImuPacket;

/**
 * Drives a core {@link Stabilizer} with jAER packets: IMU samples from ImuPackets (typed path) or from
 * the IMU events of a mixed ApsDvsEventPacket (legacy path); DVS events warped where they lie in the
 * packet (y flipped to the core's y-down pixels, timestamps unwrapped), with recomputed addresses.
 * Applies the off-array policy and the late-event policy on the jAER events, and resets the
 * stabilizer on a large backward timestamp jump.
 *
 * <p>One thread only (jAER's filtering thread). Nothing here allocates per event.
 */
@SuppressWarnings({"rawtypes", "unchecked"})
final class PacketStabilizer {
    /** Events never step back by more than a DAVIS's few-us disorder: 100 ms back is a rewind or reset. */
    static final int EVENT_JUMP_US = 100_000;
    /** IMU packets are re-delivered by AEDAT-4 playback (tens of ms back): only 1 s back is a jump. */
    static final int IMU_JUMP_US = 1_000_000;

    private final Stabilizer stabilizer;
    /** The calibration in progress (Calibrate Gyro or From Motion), fed with the raw events and IMU; null when none runs. */
    CalibrationRun<?> calibrationRun;
    final TimestampUnwrapper eventClock = new TimestampUnwrapper(EVENT_JUMP_US);
    final TimestampUnwrapper imuClock = new TimestampUnwrapper(IMU_JUMP_US);
    /** The IMU stream already reset for a jump: the event stream's jump in the same slice is the same one. */
    private boolean imuJumpedFirst;
    private boolean eventsJumpedFirst;
    final ImuPresenceMonitor presence = new ImuPresenceMonitor();
    private final HeldEvents held = new HeldEvents();

    /** Unwrapped times of the packet's DVS events (not filtered out), in packet order ({@link #unwrapTimes}). */
    private long[] timesUs = new long[1 << 16];
    /** The newest of {@link #timesUs}; Long.MIN_VALUE when the packet has no DVS event. */
    private long packetNewestUs;
    /** Event objects moved to the front of the packet for the held events released ({@link #buffered}). */
    private BasicEvent[] frontObjects = new BasicEvent[1024];
    /** The released held events: their index in the held store, and their warped pixel (or OFF_ARRAY). */
    private int[] releasedHeld = new int[1024];
    private int[] releasedHeldPx = new int[1024];

    private int sizeYm1;
    private EventExtractor2D extractor;
    private OutputMode offArrayPolicy = OutputMode.FLAG;
    private LateEventPolicy latePolicy = LateEventPolicy.AUTO;
    /**
     * IMU that comes this much later than events it covers means the source delivers IMU after the
     * events (AEDAT-4 playback); IMU-first sources are late by at most about one IMU interval.
     */
    static final long LATE_IMU_US = 3000;
    /** AUTO has seen late IMU since the last reset. */
    private boolean imuArrivesLate;
    /** Unwrapped timestamp of the newest event warped (or passed) so far; Long.MIN_VALUE before any. */
    private long newestEventUs = Long.MIN_VALUE;
    private long bufferLimitUs = 100_000;

    long eventsIn;
    long eventsOut;
    long offArrayFlagged;
    long offArrayDropped;
    long passedThrough;
    long jumpResets;
    long imuSamplesIn;
    boolean noImuDecidedNow;

    PacketStabilizer(Stabilizer stabilizer) {
        this.stabilizer = stabilizer;
    }

    Stabilizer stabilizer() {
        return stabilizer;
    }

    void setChip(int sizeYPx, EventExtractor2D extractor) {
        this.sizeYm1 = sizeYPx - 1;
        this.extractor = extractor;
    }

    void setPolicies(OutputMode offArray, LateEventPolicy late, long bufferLimitUs) {
        this.offArrayPolicy = offArray;
        this.latePolicy = late;
        this.bufferLimitUs = bufferLimitUs;
    }

    int heldEvents() {
        return held.size();
    }

    /** Back to the reference: stabilizer, clocks and IMU detection; held events go out unchanged. */
    void reset() {
        stabilizer.reset();
        eventClock.clear();
        imuClock.clear();
        imuJumpedFirst = false;
        eventsJumpedFirst = false;
        presence.clear();
        held.markReleaseUnwarped();
        imuArrivesLate = false;
        newestEventUs = Long.MIN_VALUE;
    }

    /** Whether AUTO currently buffers (it has seen IMU arrive after the events it covers). */
    boolean imuArrivesLate() {
        return imuArrivesLate;
    }

    // ---- IMU --------------------------------------------------------------------------------------

    void addImu(ImuPacket p) {
        int n = p.getSize();
        for (int i = 0; i < n; i++) {
            addImuSample(p.get(i));
        }
        eventsJumpedFirst = false;
    }

    /** Adds one sample (jAER's getters: tilt, pan, roll in deg/s). */
    void addImuSample(IMUSample s) {
        imuSamplesIn++;
        long t = imuClock.unwrap(s.getTimestampUs());
        if (imuClock.jumped()) {
            if (eventsJumpedFirst) {
                t = imuClock.alignTo(eventClock);
                eventsJumpedFirst = false;
            } else {
                jumpReset();
                eventClock.restartOn(imuClock);
                imuJumpedFirst = true;
            }
        }
        presence.imuSample();
        CalibrationRun<?> run = calibrationRun;
        if (run != null) {
            run.addImuSample(s.getTimestampUs(), s.getGyroTiltX(), s.getGyroYawY(), s.getGyroRollZ(),
                    s.getAccelX(), s.getAccelY(), s.getAccelZ());
        }
        if (stabilizer.addImuSample(t, s.getGyroTiltX(), s.getGyroYawY(), s.getGyroRollZ())
                && newestEventUs != Long.MIN_VALUE && t < newestEventUs - LATE_IMU_US) {
            imuArrivesLate = true;
        }
    }

    private void jumpReset() {
        jumpResets++;
        newestEventUs = Long.MIN_VALUE; // a new timeline: lateness is judged afresh
        stabilizer.reset();
        held.markReleaseUnwarped();
    }

    /** The unwrapped time of an event whose step was a backward jump. */
    private long eventJump() {
        if (imuJumpedFirst) {
            imuJumpedFirst = false;
            return eventClock.alignTo(imuClock);
        }
        jumpReset();
        imuClock.restartOn(eventClock);
        eventsJumpedFirst = true;
        return eventClock.lastUs();
    }

    private void addLegacyImu(ApsDvsEventPacket<?> in) {
        Iterator<?> it = in.fullIterator();
        while (it.hasNext()) {
            ApsDvsEvent e = (ApsDvsEvent) it.next();
            if (e.isImuSample() && e.getImuSample() != null) {
                addImuSample(e.getImuSample());
            }
        }
        eventsJumpedFirst = false;
    }

    // ---- events -----------------------------------------------------------------------------------

    /** Stabilizes one packet, in place: returns {@code in}, its events warped, held back or released. */
    EventPacket<? extends BasicEvent> stabilize(EventPacket<? extends BasicEvent> in) {
        noImuDecidedNow = false;
        boolean legacy = in instanceof ApsDvsEventPacket;
        if (legacy) {
            addLegacyImu((ApsDvsEventPacket<?>) in);
        }
        if (calibrationRun != null && calibrationRun.collecting()) {
            collectForCalibration(in, legacy);
        }
        try {
            boolean buffer = latePolicy == LateEventPolicy.BUFFER
                    || (latePolicy == LateEventPolicy.AUTO && imuArrivesLate);
            if (buffer || held.size() > 0) {
                return buffered(in, legacy, !buffer);
            }
            return inPlace(in, legacy);
        } finally {
            imuJumpedFirst = false;
        }
    }

    /** Hands the packet's DVS events, as they came (core pixels, raw times), to the running calibration. */
    private void collectForCalibration(EventPacket<? extends BasicEvent> in, boolean legacy) {
        final BasicEvent[] el = in.getElementData();
        final int size = in.getSize();
        for (int i = nextDvs(el, legacy, 0, size); i < size; i = nextDvs(el, legacy, i + 1, size)) {
            BasicEvent e = el[i];
            calibrationRun.addEvent(e.timestamp, e.x, sizeYm1 - e.y);
        }
    }

    /**
     * Unwraps the times of the packet's DVS events (not filtered out) into {@link #timesUs}, in packet
     * order, resetting on a jump as the walk would; returns how many there are. Their newest time goes
     * to {@link #packetNewestUs}.
     */
    private int unwrapTimes(EventPacket<? extends BasicEvent> in, boolean legacy) {
        final int size = in.getSize();
        if (timesUs.length < size) {
            timesUs = new long[Math.max(size, timesUs.length * 2)];
        }
        final BasicEvent[] el = in.getElementData();
        final long[] ts = timesUs;
        final TimestampUnwrapper clock = eventClock;
        long newest = Long.MIN_VALUE;
        int n = 0;
        int i = nextDvs(el, legacy, 0, size);
        while (i < size) {
            long t = clock.unwrap(el[i].timestamp); // the first event, or one after a jump, through the clock
            if (clock.jumped()) {
                t = eventJump();
            }
            ts[n++] = t;
            newest = Math.max(newest, t);
            // then up to the next jump with the clock's state in registers, moved once at the end
            int last = clock.lastRawUs();
            long us = clock.lastUs();
            for (i = nextDvs(el, legacy, i + 1, size); i < size; i = nextDvs(el, legacy, i + 1, size)) {
                int raw = el[i].timestamp;
                if (clock.isJump(last, raw)) {
                    break;
                }
                us = TimestampUnwrapper.step(us, last, raw);
                last = raw;
                ts[n++] = us;
                newest = Math.max(newest, us);
            }
            clock.advanceTo(last, us);
        }
        if (n > 0) {
            newestEventUs = Math.max(newestEventUs, ts[n - 1]);
        }
        packetNewestUs = newest;
        return n;
    }

    /** Tells the no-IMU detector about the packet's n events (in {@link #timesUs}); true when events must pass unchanged. */
    private boolean passThrough(int n) {
        if (n > 0 && presence.events(n, timesUs[0], timesUs[n - 1])) {
            noImuDecidedNow = true;
        }
        return presence.noImu();
    }

    /**
     * The usual path (IMU first, or no IMU): one pass over the event objects, each warped where it
     * lies with the transform at its own time; no copy into a batch and back, which cost as much as
     * the warp itself.
     */
    private EventPacket<? extends BasicEvent> inPlace(EventPacket<? extends BasicEvent> in, boolean legacy) {
        if (!stabilizer.hasImu()) {
            return passUnchanged(in, legacy);
        }
        final BasicEvent[] el = in.getElementData();
        final int size = in.getSize();
        final TimestampUnwrapper clock = eventClock;
        final Stabilizer st = stabilizer;
        final int ym1 = sizeYm1;
        final EventExtractor2D ex = extractor;
        long newest = newestEventUs;
        int n = 0;
        int off = 0;
        int i = nextDvs(el, legacy, 0, size);
        long t = 0;
        boolean haveT = false; // el[i]'s time is already unwrapped into t
        boolean jumped = false;
        while (i < size) {
            if (!haveT) {
                t = clock.unwrap(el[i].timestamp);
                jumped = clock.jumped();
            }
            if (jumped) {
                t = eventJump(); // may reset the stabilizer: the piece below is selected afresh
            }
            newest = Math.max(newest, t);
            // One piece at a time: its warp stays in registers while its events go by.
            final ConstantWarp w = st.selectPiece(t);
            final long s0 = w.startUs();
            final long s1 = w.endUs();
            // No step between two times of a piece shorter than the jump threshold can be a jump, so
            // the piece's events are unwrapped against its first one and the clock moves once, at the end.
            final boolean near = s0 != Long.MIN_VALUE && s1 != Long.MAX_VALUE && s1 - s0 <= clock.jumpThresholdUs();
            final int baseRaw = clock.lastRawUs();
            final long baseUs = clock.lastUs();
            int lastRaw = baseRaw;
            long lastUs = baseUs;
            int pieceN = 0;
            int pieceOff = 0;
            haveT = false;
            while (true) {
                BasicEvent e = el[i];
                pieceN++;
                int p = w.map(e.x, ym1 - e.y);
                if (p == ConstantWarp.OFF_ARRAY) {
                    e.setFilteredOut(true); // coordinates stay on the array for anything that ignores the flag
                    pieceOff++;
                } else {
                    moveTo(e, ConstantWarp.xOf(p), ConstantWarp.yOf(p), ym1, ex);
                }
                i = nextDvs(el, legacy, i + 1, size);
                if (i >= size) {
                    break;
                }
                if (near) {
                    int raw = el[i].timestamp;
                    t = TimestampUnwrapper.step(baseUs, baseRaw, raw);
                    if (t < s0 || t >= s1) {
                        break; // the clock unwraps this one above, after it has caught up
                    }
                    lastRaw = raw;
                    lastUs = t;
                } else {
                    t = clock.unwrap(el[i].timestamp);
                    jumped = clock.jumped();
                    if (jumped || t < s0 || t >= s1) {
                        haveT = true;
                        break;
                    }
                }
                newest = Math.max(newest, t);
            }
            if (near) {
                clock.advanceTo(lastRaw, lastUs);
            }
            // counted in the core as flagged, as the buffered path warps them; DROP is the packet's, below
            st.countWarped(pieceN, pieceOff, OutputMode.FLAG);
            n += pieceN;
            off += pieceOff;
        }
        newestEventUs = newest;
        eventsIn += n;
        eventsOut += n - off;
        if (offArrayPolicy == OutputMode.DROP) {
            offArrayDropped += off;
            if (off > 0) {
                compactInPlace(in);
            }
        } else {
            offArrayFlagged += off;
        }
        return in;
    }

    /**
     * Puts event e at the stabilized core pixel (xPx, yPx; y down) in jAER's coordinates (y up) and
     * recomputes its raw address with the chip's extractor. Unconditionally: a test whether the event
     * moved is a branch the processor cannot predict while the camera slows and turns.
     */
    private static void moveTo(BasicEvent e, int xPx, int yPx, int sizeYm1, EventExtractor2D ex) {
        short x = (short) xPx;
        short y = (short) (sizeYm1 - yPx);
        e.x = x;
        e.y = y;
        if (ex != null) {
            e.address = ex.getAddressFromCell(x, y, e.getType());
        }
    }

    /** Index of the first event in [from, size) to warp: not filtered out, and a DVS event on the legacy path. */
    private static int nextDvs(BasicEvent[] el, boolean legacy, int from, int size) {
        int i = from;
        while (i < size && (el[i].isFilteredOut() || (legacy && !((ApsDvsEvent) el[i]).isDVSEvent()))) {
            i++;
        }
        return i;
    }

    /** Before any IMU: events pass unchanged, but their times still feed the clock and the no-IMU detector. */
    private EventPacket<? extends BasicEvent> passUnchanged(EventPacket<? extends BasicEvent> in, boolean legacy) {
        int n = unwrapTimes(in, legacy);
        eventsIn += n;
        passThrough(n);
        passedThrough += n;
        eventsOut += n;
        return in;
    }

    /** Removes the filtered-out events by moving the kept event objects forward (no object is lost). */
    private static void compactInPlace(EventPacket<? extends BasicEvent> in) {
        BasicEvent[] el = in.getElementData();
        int size = in.getSize();
        int w = 0;
        for (int r = 0; r < size; r++) {
            BasicEvent e = el[r];
            if (!e.isFilteredOut()) {
                if (w != r) {
                    BasicEvent tmp = el[w];
                    el[w] = e;
                    el[r] = tmp;
                }
                w++;
            }
        }
        in.setSize(w);
    }

    /**
     * BUFFER policy (or a flush after switching back to EXTRAPOLATE), in place: held events plus this
     * packet's are released when the IMU covers them (or they are older than the bound), the others
     * wait. The packet's released events are warped where they lie; those that wait are copied into
     * {@link HeldEvents} and their objects, with the events dropped, compacted out; the held events
     * released go in front, copied into the freed objects (the packet grows only if they are more).
     */
    private EventPacket<? extends BasicEvent> buffered(EventPacket<? extends BasicEvent> in, boolean legacy, boolean flushAll) {
        final int h = held.size();
        final boolean unwarpHeld = held.releaseUnwarpedPending();
        final int hc = unwarpHeld ? 0 : h; // held events that are candidates (after a reset all go out unchanged)
        final int n = unwrapTimes(in, legacy);
        eventsIn += n;
        final boolean noImu = passThrough(n);
        if (noImu && h == 0) {
            passedThrough += n;
            eventsOut += n;
            return in;
        }

        // decide: release when covered by IMU, older than the bound, or beyond the memory bound
        final long[] ts = timesUs;
        long newestUs = Long.MIN_VALUE;
        for (int k = 0; k < hc; k++) {
            newestUs = Math.max(newestUs, held.timestampUs(k));
        }
        newestUs = Math.max(newestUs, packetNewestUs);
        final long coveredUs = stabilizer.hasImu() ? stabilizer.interpolatedUntilUs() : Long.MIN_VALUE;
        final long untilUs = (flushAll || noImu) ? Long.MAX_VALUE : Math.max(coveredUs, newestUs - bufferLimitUs);
        final int forced = hc + n - HoldBack.MAX_HELD_EVENTS; // the oldest beyond the cap go on (held first, then the packet's)
        final boolean warp = !noImu && stabilizer.hasImu();
        final boolean drop = offArrayPolicy == OutputMode.DROP;
        final int ym1 = sizeYm1;
        held.beginRehold(in);

        // the held events first, in their order: they wait again, or are released (warped, not yet written)
        int front = 0;
        int released = 0;
        if (unwarpHeld) {
            ensureReleased(h);
            for (int k = 0; k < h; k++) {
                releasedHeld[k] = k;
            }
            front = h;
            eventsOut += h;
        }
        // the piece and its counts in locals, written out in both walks below: as fields (one shared method) they cost more
        ConstantWarp piece = null;
        long s0 = 0;
        long s1 = 0;
        int pieceN = 0;
        int pieceOff = 0;
        ensureReleased(hc);
        for (int k = 0; k < hc; k++) {
            BasicEvent e = held.event(k);
            long t = held.timestampUs(k);
            if (k >= forced && HoldBack.waits(t, untilUs)) {
                held.rehold(e, t);
                continue;
            }
            released++;
            int p = 0;
            if (warp) {
                if (piece == null || t < s0 || t >= s1) {
                    if (piece != null) {
                        stabilizer.countWarped(pieceN, pieceOff, OutputMode.FLAG);
                    }
                    piece = stabilizer.selectPiece(t);
                    s0 = piece.startUs();
                    s1 = piece.endUs();
                    pieceN = 0;
                    pieceOff = 0;
                }
                pieceN++;
                p = piece.map(e.x, ym1 - e.y);
                if (p == ConstantWarp.OFF_ARRAY) {
                    pieceOff++;
                    if (drop) {
                        offArrayDropped++;
                        continue;
                    }
                    offArrayFlagged++;
                } else {
                    eventsOut++;
                }
            } else {
                eventsOut++;
            }
            releasedHeld[front] = k;
            releasedHeldPx[front] = p;
            front++;
        }

        // then the packet's events where they lie: kept ones compacted forward (reference moves only)
        final BasicEvent[] el = in.getElementData();
        final int size = in.getSize();
        final EventExtractor2D ex = extractor;
        int kept = 0;
        int j = 0;
        for (int i = 0; i < size; i++) {
            BasicEvent e = el[i];
            if (e.isFilteredOut()) {
                continue; // filtered out before: not passed on (the objects stay in the packet, behind)
            }
            if (!legacy || ((ApsDvsEvent) e).isDVSEvent()) {
                long t = ts[j];
                if (hc + j++ >= forced && HoldBack.waits(t, untilUs)) {
                    held.rehold(e, t);
                    continue;
                }
                released++;
                if (warp) {
                    if (piece == null || t < s0 || t >= s1) {
                        if (piece != null) {
                            stabilizer.countWarped(pieceN, pieceOff, OutputMode.FLAG);
                        }
                        piece = stabilizer.selectPiece(t);
                        s0 = piece.startUs();
                        s1 = piece.endUs();
                        pieceN = 0;
                        pieceOff = 0;
                    }
                    pieceN++;
                    int p = piece.map(e.x, ym1 - e.y);
                    if (p == ConstantWarp.OFF_ARRAY) {
                        pieceOff++;
                        if (drop) {
                            offArrayDropped++;
                            continue;
                        }
                        e.setFilteredOut(true);
                        offArrayFlagged++;
                    } else {
                        moveTo(e, ConstantWarp.xOf(p), ConstantWarp.yOf(p), ym1, ex);
                        eventsOut++;
                    }
                } else {
                    eventsOut++;
                }
            } // legacy IMU/APS events stay, in their place among the DVS events
            if (kept != i) {
                el[i] = el[kept];
                el[kept] = e;
            }
            kept++;
        }
        if (piece != null) {
            stabilizer.countWarped(pieceN, pieceOff, OutputMode.FLAG);
        }
        if (!warp) {
            passedThrough += released;
        }
        if (front > 0) {
            releaseInFront(in, kept, front, warp && !unwarpHeld);
        } else {
            in.setSize(kept);
        }
        held.endRehold();
        return in;
    }

    private void ensureReleased(int n) {
        if (releasedHeld.length < n) {
            releasedHeld = new int[Math.max(n, releasedHeld.length * 2)];
            releasedHeldPx = new int[releasedHeld.length];
        }
    }

    /**
     * Puts the {@code front} released held events before the packet's {@code kept} events: the kept
     * references move right, the objects after them (freed, or the packet's spare ones) come to the
     * front and take the held events' fields, warped to the pixels found when they were released.
     */
    private void releaseInFront(EventPacket<? extends BasicEvent> in, int kept, int front, boolean warped) {
        BasicEvent[] el = in.getElementData();
        if (el.length < kept + front) {
            in.allocate(kept + front); // keeps the packet's objects (its size is still the input's)
            el = in.getElementData();
        }
        if (frontObjects.length < front) {
            frontObjects = new BasicEvent[Math.max(front, frontObjects.length * 2)];
        }
        final BasicEvent[] fo = frontObjects;
        System.arraycopy(el, kept, fo, 0, front);
        System.arraycopy(el, 0, el, front, kept);
        System.arraycopy(fo, 0, el, 0, front);
        Arrays.fill(fo, 0, front, null);
        final int ym1 = sizeYm1;
        final EventExtractor2D ex = extractor;
        for (int q = 0; q < front; q++) {
            BasicEvent d = el[q];
            HeldEvents.copyEvent(d, held.event(releasedHeld[q]));
            if (warped) {
                int p = releasedHeldPx[q];
                if (p == ConstantWarp.OFF_ARRAY) {
                    d.setFilteredOut(true);
                } else {
                    moveTo(d, ConstantWarp.xOf(p), ConstantWarp.yOf(p), ym1, ex);
                }
            }
        }
        in.setSize(kept + front);
    }

    String summary() {
        return String.format(Locale.ROOT,
                "events in %,d out %,d, off-array %,d flagged %,d dropped, passed through %,d, held %,d; IMU samples %,d"
                        + " (%,d unusable, skipped); timestamp jumps %d",
                eventsIn, eventsOut, offArrayFlagged, offArrayDropped, passedThrough, held.size(), imuSamplesIn,
                stabilizer.imuCheck().unusable(), jumpResets);
    }
}

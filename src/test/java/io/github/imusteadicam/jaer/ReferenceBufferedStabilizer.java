package io.github.imusteadicam.jaer;

import eu.seebetter.ini.chips.davis.imu.IMUSample;
import io.github.imusteadicam.core.EventBatch;
import io.github.imusteadicam.core.HoldBack;
import io.github.imusteadicam.core.Stabilizer;
import io.github.imusteadicam.core.warp.ConstantWarp;
import io.github.imusteadicam.core.warp.OutputMode;
import java.util.Arrays;
import java.util.Iterator;
import java.util.Locale;
import java.util.function.Function;
import net.sf.jaer.chip.EventExtractor2D;
import net.sf.jaer.event.ApsDvsEvent;
import net.sf.jaer.event.ApsDvsEventPacket;
import net.sf.jaer.event.BasicEvent;
import net.sf.jaer.event.EventPacket;
import net.sf.jaer.event.ImuPacket;
import net.sf.jaer.event.OutputEventIterator;
import net.sf.jaer.event.PolarityEvent;

/**
 * The jAER packet engine as it was before BUFFER warped in place: a frozen copy of PacketStabilizer whose
 * BUFFER path copies every released event into the filter's output packet, kept only as the reference the
 * in-place BUFFER path must match event for event (PacketStabilizerDifferentialTest). Calibration is left out.
 */
@SuppressWarnings({"rawtypes", "unchecked"})
final class ReferenceBufferedStabilizer {
    /** Events never step back by more than a DAVIS's few-us disorder: 100 ms back is a rewind or reset. */
    static final int EVENT_JUMP_US = 100_000;
    /** IMU packets are re-delivered by AEDAT-4 playback (tens of ms back): only 1 s back is a jump. */
    static final int IMU_JUMP_US = 1_000_000;

    private final Stabilizer stabilizer;
    final TimestampUnwrapper eventClock = new TimestampUnwrapper(EVENT_JUMP_US);
    final TimestampUnwrapper imuClock = new TimestampUnwrapper(IMU_JUMP_US);
    /** The IMU stream already reset for a jump: the event stream's jump in the same slice is the same one. */
    private boolean imuJumpedFirst;
    private boolean eventsJumpedFirst;
    final ImuPresenceMonitor presence = new ImuPresenceMonitor();
    private final Held held = new Held();

    private final EventBatch batch = new EventBatch(1 << 16);
    private int[] source = new int[1 << 16];
    /** Raw event times of the events in {@link #batch} before they are unwrapped. */
    private int[] rawUs = new int[1 << 16];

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

    ReferenceBufferedStabilizer(Stabilizer stabilizer) {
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

    /**
     * Stabilizes one packet. Returns {@code in} (changed in place) or, when events are buffered, the
     * packet {@code outputFor} gives (the filter's own output packet).
     */
    EventPacket<? extends BasicEvent> stabilize(EventPacket<? extends BasicEvent> in,
            Function<EventPacket<? extends BasicEvent>, EventPacket<? extends BasicEvent>> outputFor) {
        noImuDecidedNow = false;
        boolean legacy = in instanceof ApsDvsEventPacket;
        if (legacy) {
            addLegacyImu((ApsDvsEventPacket<?>) in);
        }
        try {
            boolean buffer = latePolicy == LateEventPolicy.BUFFER
                    || (latePolicy == LateEventPolicy.AUTO && imuArrivesLate);
            if (buffer || held.size() > 0) {
                return buffered(in, legacy, outputFor, !buffer);
            }
            return inPlace(in, legacy);
        } finally {
            imuJumpedFirst = false;
        }
    }

    /** Copies the packet's DVS events (not filtered out) into the batch after {@code base}; returns how many. */
    private int copyIn(EventPacket<? extends BasicEvent> in, boolean legacy, int base) {
        final int size = in.getSize();
        batch.ensureCapacity(base + size);
        if (source.length < base + size) {
            source = Arrays.copyOf(source, Math.max(base + size, source.length * 2));
        }
        final BasicEvent[] el = in.getElementData();
        final long[] ts = batch.timestampUs;
        final int[] xs = batch.xPx;
        final int[] ys = batch.yPx;
        final int[] src = source;
        final int ym1 = sizeYm1;
        if (rawUs.length < base + size) {
            rawUs = Arrays.copyOf(rawUs, Math.max(base + size, rawUs.length * 2));
        }
        final int[] raw = rawUs;
        int n = base;
        for (int i = nextDvs(el, legacy, 0, size); i < size; i = nextDvs(el, legacy, i + 1, size)) {
            BasicEvent e = el[i];
            raw[n] = e.timestamp;
            xs[n] = e.x;
            ys[n] = ym1 - e.y;
            src[n] = i;
            n++;
        }
        // then the times in one run (one call per jump): unwrapped one by one, the clock's state made
        // a store-to-load chain through memory
        for (int k = base; k < n; ) {
            k = eventClock.unwrapRun(raw, ts, k, n);
            if (eventClock.jumped()) {
                ts[k - 1] = eventJump();
            }
        }
        batch.size = n;
        if (n > base) {
            newestEventUs = Math.max(newestEventUs, ts[n - 1]);
        }
        return n - base;
    }

    /** Tells the no-IMU detector about the batch's last n events; true when events must pass unchanged. */
    private boolean passThrough(int n) {
        if (n > 0 && presence.events(n, batch.timestampUs[batch.size - n], batch.timestampUs[batch.size - 1])) {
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
        int n = copyIn(in, legacy, 0);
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
     * BUFFER policy (or a flush after switching back to EXTRAPOLATE): held events plus this packet's
     * are released when the IMU covers them (or they are older than the bound), warped straight into
     * the output packet piece by piece (as {@link #inPlace} does), and the others are held for the next
     * packet. Each released event is copied once, from where it lies into its output event.
     */
    private EventPacket<? extends BasicEvent> buffered(EventPacket<? extends BasicEvent> in, boolean legacy,
            Function<EventPacket<? extends BasicEvent>, EventPacket<? extends BasicEvent>> outputFor, boolean flushAll) {
        final int h = held.size();
        final boolean unwarpHeld = held.releaseUnwarpedPending();
        // candidate times: held events first, then the packet's DVS events (their indices in source)
        final int hc = unwarpHeld ? 0 : h;
        batch.ensureCapacity(hc);
        for (int j = 0; j < hc; j++) {
            batch.timestampUs[j] = held.timestampUs(j);
        }
        int n = copyIn(in, legacy, hc);
        eventsIn += n;
        boolean noImu = passThrough(n);
        final int m = batch.size;
        if (noImu && h == 0) {
            passedThrough += n;
            eventsOut += n;
            return in;
        }

        // decide: release when covered by IMU, older than the bound, or beyond the memory bound
        final long[] ts = batch.timestampUs;
        long newestUs = Long.MIN_VALUE;
        for (int k = 0; k < m; k++) {
            newestUs = Math.max(newestUs, ts[k]);
        }
        long coveredUs = stabilizer.hasImu() ? stabilizer.interpolatedUntilUs() : Long.MIN_VALUE;
        long untilUs = (flushAll || noImu) ? Long.MAX_VALUE : Math.max(coveredUs, newestUs - bufferLimitUs);
        int forced = m - HoldBack.MAX_HELD_EVENTS; // the oldest beyond the cap go on
        boolean warp = !noImu && stabilizer.hasImu();

        EventPacket<? extends BasicEvent> out = outputFor.apply(in);
        OutputEventIterator oi = out.outputIterator();
        held.beginRehold(in);
        if (unwarpHeld) {
            for (int j = 0; j < h; j++) {
                Held.copyEvent((BasicEvent) oi.nextOutput(), held.event(j));
                eventsOut++;
            }
        }
        piece = null;
        int released = 0;
        int k = 0;
        for (; k < hc; k++) {
            BasicEvent e = held.event(k);
            if (k < forced || !HoldBack.waits(ts[k], untilUs)) {
                release(oi, e, ts[k], warp);
                released++;
            } else {
                held.rehold(e, ts[k]);
            }
        }
        final BasicEvent[] el = in.getElementData();
        final int size = in.getSize();
        final int[] src = source;
        for (int i = 0; i < size; i++) {
            BasicEvent e = el[i];
            if (e.isFilteredOut()) {
                continue;
            }
            if (k < m && src[k] == i) {
                if (k < forced || !HoldBack.waits(ts[k], untilUs)) {
                    release(oi, e, ts[k], warp);
                    released++;
                } else {
                    held.rehold(e, ts[k]);
                }
                k++;
            } else {
                Held.copyEvent((BasicEvent) oi.nextOutput(), e); // legacy IMU/APS events go straight on
            }
        }
        if (piece != null) {
            stabilizer.countWarped(pieceEvents, pieceOff, OutputMode.FLAG);
            piece = null;
        }
        if (!warp) {
            passedThrough += released;
        }
        held.endRehold();
        return out;
    }

    /** The piece {@link #release} warps with, its bounds and its counts; null between packets. */
    private ConstantWarp piece;
    private long pieceStartUs;
    private long pieceEndUs;
    private int pieceEvents;
    private int pieceOff;

    /** Copies src (at unwrapped time t) into the next output event, warped when {@code warp}, per the off-array policy. */
    private void release(OutputEventIterator oi, BasicEvent src, long t, boolean warp) {
        if (!warp) {
            Held.copyEvent((BasicEvent) oi.nextOutput(), src);
            eventsOut++;
            return;
        }
        if (piece == null || t < pieceStartUs || t >= pieceEndUs) {
            if (piece != null) {
                stabilizer.countWarped(pieceEvents, pieceOff, OutputMode.FLAG);
            }
            piece = stabilizer.selectPiece(t);
            pieceStartUs = piece.startUs();
            pieceEndUs = piece.endUs();
            pieceEvents = 0;
            pieceOff = 0;
        }
        pieceEvents++;
        int p = piece.map(src.x, sizeYm1 - src.y);
        if (p == ConstantWarp.OFF_ARRAY) {
            pieceOff++;
            if (offArrayPolicy == OutputMode.DROP) {
                offArrayDropped++;
                return;
            }
            BasicEvent d = (BasicEvent) oi.nextOutput();
            Held.copyEvent(d, src);
            d.setFilteredOut(true);
            offArrayFlagged++;
            return;
        }
        BasicEvent d = (BasicEvent) oi.nextOutput();
        Held.copyEvent(d, src);
        eventsOut++;
        moveTo(d, ConstantWarp.xOf(p), ConstantWarp.yOf(p), sizeYm1, extractor);
    }

    String summary() {
        return String.format(Locale.ROOT,
                "events in %,d out %,d, off-array %,d flagged %,d dropped, passed through %,d, held %,d; IMU samples %,d"
                        + " (%,d unusable, skipped); timestamp jumps %d",
                eventsIn, eventsOut, offArrayFlagged, offArrayDropped, passedThrough, held.size(), imuSamplesIn,
                stabilizer.imuCheck().unusable(), jumpResets);
    }

    /** HeldEvents as it was: copies of the held events in a packet of the input's class, two used in turn. */
    @SuppressWarnings({"rawtypes", "unchecked"})
    static final class Held {
        private EventPacket store;
        private EventPacket spare;
        private long[] tsUs = new long[1024];
        private long[] spareTsUs = new long[1024];
        private int size;
        private int spareSize;
        private OutputEventIterator spareOut;
        private boolean releaseUnwarped;

        int size() {
            return size;
        }

        BasicEvent event(int h) {
            return (BasicEvent) store.getElementData()[h];
        }

        long timestampUs(int h) {
            return tsUs[h];
        }

        /** After a reset the held events belong to the old timeline: output them unchanged next time. */
        void markReleaseUnwarped() {
            if (size > 0) {
                releaseUnwarped = true;
            }
        }

        boolean releaseUnwarpedPending() {
            return releaseUnwarped;
        }

        /** Starts collecting the events to keep; {@code like} gives the packet class to hold them in. */
        void beginRehold(EventPacket like) {
            if (spare == null || spare.getEventClass() != like.getEventClass() || spare.getClass() != like.getClass()) {
                spare = like.constructNewPacket();
            }
            spareOut = spare.outputIterator();
            spareSize = 0;
        }

        void rehold(BasicEvent e, long timestampUs) {
            copyEvent((BasicEvent) spareOut.nextOutput(), e);
            if (spareSize == spareTsUs.length) {
                spareTsUs = Arrays.copyOf(spareTsUs, spareSize * 2);
            }
            spareTsUs[spareSize++] = timestampUs;
        }

        /** The collected events become the held ones. */
        void endRehold() {
            EventPacket p = store;
            store = spare;
            spare = p;
            long[] t = tsUs;
            tsUs = spareTsUs;
            spareTsUs = t;
            size = spareSize;
            spareSize = 0;
            spareOut = null;
            releaseUnwarped = false;
        }

        void clear() {
            size = 0;
            releaseUnwarped = false;
            if (store != null) {
                store.clear();
            }
        }

        /**
         * Copies every field of {@code src} into {@code dst}; across event classes (a PolarityEvent packet
         * and an ApsDvsEvent packet) the shared fields and the polarity.
         */
        static void copyEvent(BasicEvent dst, BasicEvent src) {
            if (dst.getClass() == src.getClass()) {
                dst.copyFrom(src);
                return;
            }
            dst.timestamp = src.timestamp;
            dst.address = src.address;
            dst.x = src.x;
            dst.y = src.y;
            dst.source = src.source;
            dst.setFilteredOut(src.isFilteredOut());
            if (dst instanceof PolarityEvent && src instanceof PolarityEvent) {
                ((PolarityEvent) dst).setPolarity(((PolarityEvent) src).getPolarity());
            }
            if (dst instanceof ApsDvsEvent && !(src instanceof ApsDvsEvent)) {
                ((ApsDvsEvent) dst).setDvsType(); // a DVS event, or the DVS-only iterators would skip it
            }
        }
    }
}

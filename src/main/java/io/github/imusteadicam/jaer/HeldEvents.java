package io.github.imusteadicam.jaer;

import java.util.Arrays;
import net.sf.jaer.event.ApsDvsEvent;
import net.sf.jaer.event.BasicEvent;
import net.sf.jaer.event.EventPacket;
import net.sf.jaer.event.OutputEventIterator;
import net.sf.jaer.event.PolarityEvent;

/**
 * Events held back by the BUFFER late-event policy until the IMU covering them has arrived: copies of
 * the jAER events (all their fields, so polarity, type, timestamp and address survive) in a packet of
 * the input's own class, with their unwrapped timestamps. Two packets are used in turn: the events
 * kept from one slice are copied from the current store into the other.
 */
@SuppressWarnings({"rawtypes", "unchecked"})
final class HeldEvents {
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

package net.sf.jaer.event;

import java.util.Iterator;

/**
 * Stand-in for jAER 3.3 {@code net.sf.jaer.event.ApsDvsEventPacket}: the mixed DAVIS packet of the legacy path.
 * {@link #iterator()} / {@link #inputIterator()} return DVS events only (APS and IMU events are skipped and
 * counted as filtered out); {@link #fullIterator()} returns every non-filtered-out event, IMU and APS included.
 */
public class ApsDvsEventPacket<E extends ApsDvsEvent> extends EventPacket<E> {

    public ApsDvsEventPacket(Class<? extends ApsDvsEvent> eventClass) {
        super(eventClass);
    }

    @Override
    public EventPacket<E> constructNewPacket() {
        return new ApsDvsEventPacket<>(getEventClass());
    }

    @Override
    public Iterator<E> inputIterator() {
        if (!(inputIterator instanceof ApsDvsEventPacket.InDvsItr)) {
            inputIterator = new InDvsItr();
        } else {
            inputIterator.reset();
        }
        return inputIterator;
    }

    public Iterator<E> fullIterator() {
        return super.inputIterator();
    }

    @Override
    public Iterator<E> iterator() {
        return inputIterator();
    }

    /** DVS-only input iterator. */
    public class InDvsItr extends InItr {
        protected InDvsItr() {
            super();
        }

        @Override
        public boolean hasNext() {
            while (cursor < size && (elementData[cursor].isFilteredOut() || !elementData[cursor].isDVSEvent())) {
                filteredOutCount++;
                cursor++;
            }
            return cursor < size;
        }
    }
}

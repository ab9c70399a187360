package net.sf.jaer.event;

import java.lang.reflect.Array;
import java.lang.reflect.Constructor;
import java.util.Iterator;
import java.util.NoSuchElementException;

/**
 * Stand-in for jAER 3.3 {@code net.sf.jaer.event.EventPacket}: a reusable array of preallocated events
 * ({@code DEFAULT_INITIAL_CAPACITY} = 65536 objects made with the event class's no-arg constructor).
 * <ul>
 * <li>{@link #iterator()} / {@link #inputIterator()} skip events flagged {@code setFilteredOut(true)} and count
 * them, so {@link #getSizeNotFilteredOut()} is only valid after a complete iterator pass.</li>
 * <li>{@link #outputIterator()} resets the size to 0; each {@code nextOutput()} hands out the next preallocated
 * event (with filteredOut cleared), doubling capacity up to {@link #MAX_CAPACITY}.</li>
 * <li>{@code InItr.remove()} is not supported here (it is broken in jAER; do not use it).</li>
 * </ul>
 */
@SuppressWarnings("unchecked")
public class EventPacket<E extends BasicEvent> implements Cloneable, Iterable<E>, TypedDataPacket {

    public static final int MAX_CAPACITY = 8_388_608;

    public final int DEFAULT_INITIAL_CAPACITY = 1 << 16;

    public int size;
    public transient E[] elementData;
    public EventPacket<E>.InItr inputIterator;
    protected Constructor<E> eventConstructor;
    protected int filteredOutCount;
    public long systemModificationTimeNs;

    private Class<E> eventClass;
    private E eventPrototype;
    private int capacity;
    private OutItr outputIterator;

    public EventPacket() {
        this(BasicEvent.class);
    }

    public EventPacket(Class<? extends BasicEvent> eventClass) {
        if (!BasicEvent.class.isAssignableFrom(eventClass)) {
            throw new Error("EventPacket can only hold BasicEvent subclasses, not " + eventClass);
        }
        setEventClass(eventClass);
    }

    public final void setEventClass(Class<? extends BasicEvent> eventClass) {
        this.eventClass = (Class<E>) eventClass;
        try {
            eventConstructor = (Constructor<E>) eventClass.getConstructor();
        } catch (NoSuchMethodException e) {
            throw new IllegalArgumentException(eventClass + " needs a public no-arg constructor", e);
        }
        elementData = (E[]) Array.newInstance(eventClass, DEFAULT_INITIAL_CAPACITY);
        capacity = DEFAULT_INITIAL_CAPACITY;
        fillWithNewEvents(0, capacity);
        size = 0;
    }

    private void fillWithNewEvents(int from, int to) {
        try {
            for (int i = from; i < to; i++) {
                elementData[i] = eventConstructor.newInstance();
            }
            if (to > 0) {
                eventPrototype = elementData[to - 1];
            }
        } catch (ReflectiveOperationException e) {
            throw new IllegalStateException("cannot instantiate " + eventClass, e);
        }
    }

    private boolean grow() {
        if (capacity >= MAX_CAPACITY) {
            return false;
        }
        int n = (int) Math.min(2L * capacity, MAX_CAPACITY);
        E[] bigger = (E[]) Array.newInstance(eventClass, n);
        System.arraycopy(elementData, 0, bigger, 0, capacity);
        elementData = bigger;
        int old = capacity;
        capacity = n;
        fillWithNewEvents(old, n);
        return true;
    }

    /** Ensures room for n events (keeps the first size events). */
    public void allocate(int n) {
        n = Math.min(n, MAX_CAPACITY);
        if (n <= capacity) {
            return;
        }
        E[] bigger = (E[]) Array.newInstance(eventClass, n);
        System.arraycopy(elementData, 0, bigger, 0, capacity);
        elementData = bigger;
        int old = capacity;
        capacity = n;
        fillWithNewEvents(old, n);
    }

    public int getDurationUs() {
        return size < 2 ? 0 : getLastTimestamp() - getFirstTimestamp();
    }

    public String getDescription() {
        return "";
    }

    /** Sets size to 0; the event objects are kept for reuse. */
    public void clear() {
        size = 0;
    }

    public void setSize(int n) {
        size = n;
    }

    public E getFirstEvent() {
        return size == 0 ? null : elementData[0];
    }

    public E getLastEvent() {
        return size == 0 ? null : elementData[size - 1];
    }

    public int getFirstTimestamp() {
        return elementData[0].timestamp;
    }

    public int getLastTimestamp() {
        return size == 0 ? 0 : elementData[size - 1].timestamp;
    }

    public final E getEvent(int k) {
        if (k >= size) {
            throw new ArrayIndexOutOfBoundsException(k);
        }
        return elementData[k];
    }

    /** A new empty packet of the same kind and event class. */
    public EventPacket<E> constructNewPacket() {
        return new EventPacket<>(getEventClass());
    }

    public Iterator<E> inputIterator() {
        if (inputIterator == null || inputIterator.getClass() != InItr.class) {
            inputIterator = new InItr();
        } else {
            inputIterator.reset();
        }
        return inputIterator;
    }

    @Override
    public Iterator<E> iterator() {
        return inputIterator();
    }

    /** Resets this packet's size to 0 and returns the iterator that appends to it. */
    public final OutputEventIterator<E> outputIterator() {
        if (outputIterator == null) {
            outputIterator = new OutItr();
        }
        size = 0;
        return outputIterator;
    }

    /** The output iterator without resetting the size (appends after the current events). */
    public OutputEventIterator<E> getOutputIterator() {
        if (outputIterator == null) {
            outputIterator = new OutItr();
        }
        return outputIterator;
    }

    public int getFilteredOutCount() {
        return filteredOutCount;
    }

    /** Appends a copy (copyFrom) of the event with filteredOut cleared on the source. */
    public void appendCopyOfEvent(E event) {
        event.setFilteredOut(false);
        if (size >= capacity && !grow()) {
            elementData[capacity - 1].copyFrom(event);
            return;
        }
        elementData[size++].copyFrom(event);
    }

    public final int getSize() {
        return size;
    }

    /** size minus the events skipped as filtered out by the last input iterator pass. */
    public int getSizeNotFilteredOut() {
        return getSize() - getFilteredOutCount();
    }

    @Override
    public boolean isEmpty() {
        return size == 0;
    }

    public final int getNumCellTypes() {
        return eventPrototype.getNumCellTypes();
    }

    public final E getEventPrototype() {
        return eventPrototype;
    }

    public final void setEventPrototype(E e) {
        eventPrototype = e;
    }

    public final Class<E> getEventClass() {
        return eventClass;
    }

    /** POLARITY for PolarityEvent (and, as in jAER, for other BasicEvent classes); EAR for cochlea events. */
    @Override
    public PacketType getPacketType() {
        if (eventClass == null || PolarityEvent.class.isAssignableFrom(eventClass)) {
            return PacketType.POLARITY;
        }
        String n = eventClass.getName();
        if (n.contains("Ear") || n.contains("Cochlea")) {
            return PacketType.EAR;
        }
        return PacketType.POLARITY;
    }

    @Override
    public long getFirstTimestampUs() {
        return size == 0 ? 0 : getFirstTimestamp();
    }

    @Override
    public long getLastTimestampUs() {
        return size == 0 ? 0 : getLastTimestamp();
    }

    public E[] getElementData() {
        return elementData;
    }

    public void setElementData(E[] elementData) {
        this.elementData = elementData;
    }

    @Override
    public String toString() {
        return "EventPacket holding " + (eventClass == null ? null : eventClass.getSimpleName()) + " with size=" + size
                + " capacity=" + capacity + " filteredOutCount=" + filteredOutCount;
    }

    /** Input iterator: skips (and counts) filtered-out events. */
    public class InItr implements Iterator<E> {
        protected int cursor;

        protected InItr() {
            reset();
        }

        @Override
        public boolean hasNext() {
            while (cursor < size && elementData[cursor].isFilteredOut()) {
                filteredOutCount++;
                cursor++;
            }
            return cursor < size;
        }

        @Override
        public E next() {
            if (cursor >= size) {
                throw new NoSuchElementException();
            }
            return elementData[cursor++];
        }

        public void reset() {
            cursor = 0;
            filteredOutCount = 0;
        }

        public int getCursor() {
            return cursor;
        }
    }

    final class OutItr implements OutputEventIterator<E> {
        @Override
        public E nextOutput() {
            if (size >= capacity && !grow()) {
                E e = elementData[capacity - 1];
                e.setFilteredOut(false);
                return e;
            }
            E e = elementData[size++];
            e.setFilteredOut(false);
            return e;
        }

        @Override
        public void writeToNextOutput(E event) {
            event.setFilteredOut(false);
            if (size >= capacity && !grow()) {
                elementData[capacity - 1] = event;
                return;
            }
            elementData[size++] = event;
        }
    }
}

package net.sf.jaer.event;

/** Stand-in for jAER 3.3 {@code net.sf.jaer.event.OutputEventIterator}: appends to an output packet. */
public interface OutputEventIterator<T extends BasicEvent> {
    /** Returns the next preallocated event (filteredOut cleared) and grows the packet size by one. */
    T nextOutput();

    /** Stores the given object itself (not a copy) as the next event. */
    void writeToNextOutput(T event);
}

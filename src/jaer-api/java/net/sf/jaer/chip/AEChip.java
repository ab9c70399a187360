package net.sf.jaer.chip;

import java.util.ArrayList;
import net.sf.jaer.event.BasicEvent;
import net.sf.jaer.eventprocessing.EventFilter;
import net.sf.jaer.eventprocessing.FilterChain;

/**
 * Stand-in for jAER 3.3 {@code net.sf.jaer.chip.AEChip}. Unlike the real class it builds no renderer or OpenGL
 * canvas and starts no thread, has no default filters and no event extractor (null until
 * {@link #setEventExtractor}). Like the real one, the constructor creates the {@link FilterChain} and calls
 * {@link FilterChain#contructPreferredFilters()}.
 */
@SuppressWarnings("rawtypes")
public class AEChip extends Chip2D {

    protected EventExtractor2D eventExtractor;
    protected FilterChain filterChain;
    protected ArrayList<Class> defaultEventFilters = new ArrayList<>();
    private Class<? extends BasicEvent> eventClass = BasicEvent.class;

    public AEChip() {
        filterChain = new FilterChain(this);
        filterChain.contructPreferredFilters();
    }

    /** The viewer showing this chip; null here, as for a chip in a chain without a viewer. */
    public net.sf.jaer.graphics.AEViewer getAeViewer() {
        return null;
    }

    public ArrayList<Class> getDefaultEventFilterClasses() {
        return defaultEventFilters;
    }

    public ArrayList<String> getDefaultEventFilterClassNames() {
        ArrayList<String> names = new ArrayList<>();
        for (Class c : defaultEventFilters) {
            names.add(c.getName());
        }
        return names;
    }

    public void addDefaultEventFilter(Class<? extends EventFilter> filterClass) {
        if (!defaultEventFilters.contains(filterClass)) {
            defaultEventFilters.add(filterClass);
        }
    }

    public void removeDefaultEventFilter(Class<? extends EventFilter> filterClass) {
        defaultEventFilters.remove(filterClass);
    }

    @Override
    public void cleanup() {
        super.cleanup();
        if (filterChain != null) {
            filterChain.cleanup();
        }
    }

    public EventExtractor2D getEventExtractor() {
        return eventExtractor;
    }

    public void setEventExtractor(EventExtractor2D eventExtractor) {
        this.eventExtractor = eventExtractor;
    }

    public int getNumCellTypes() {
        return numCellTypes;
    }

    public void setNumCellTypes(int numCellTypes) {
        int old = sizeX * sizeY * this.numCellTypes;
        this.numCellTypes = numCellTypes;
        fireSizeSet(old);
    }

    public FilterChain getFilterChain() {
        return filterChain;
    }

    public void setFilterChain(FilterChain filterChain) {
        this.filterChain = filterChain;
    }

    public Class<? extends BasicEvent> getEventClass() {
        return eventClass;
    }

    public void setEventClass(Class<? extends BasicEvent> eventClass) {
        this.eventClass = eventClass;
    }

    @Override
    public String toString() {
        return getClass().getSimpleName() + " sizeX=" + sizeX + " sizeY=" + sizeY + " eventClass="
                + (eventClass == null ? null : eventClass.getSimpleName());
    }
}

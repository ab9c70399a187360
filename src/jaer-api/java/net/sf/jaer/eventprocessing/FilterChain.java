package net.sf.jaer.eventprocessing;

import java.beans.PropertyChangeSupport;
import java.io.ByteArrayInputStream;
import java.io.ObjectInputStream;
import java.lang.reflect.Constructor;
import java.util.ArrayList;
import java.util.LinkedList;
import java.util.List;
import java.util.logging.Level;
import java.util.logging.Logger;
import net.sf.jaer.chip.AEChip;
import net.sf.jaer.event.EventPacket;
import net.sf.jaer.event.PacketBundle;
import net.sf.jaer.event.TypedDataPacket;

/**
 * Stand-in for jAER 3.3 {@code net.sf.jaer.eventprocessing.FilterChain}: the chip's ordered list of filters.
 * <ul>
 * <li>{@link #filterBundle}: for every packet of the bundle, in order, passes it through
 * {@code processTyped} of every enabled filter (the result of one is the input of the next; a null result stops
 * that packet); a filter that throws is logged and disabled. Returns a new bundle of the results (empty packets
 * kept).</li>
 * <li>{@link #filterPacket}: the legacy path, {@code filterPacket} of every enabled filter in turn.</li>
 * <li>{@link #contructPreferredFilters}: instantiates the class names stored under the chip preference
 * {@code FilterFrame.filters} (a serialized {@code ArrayList<String>}), or the chip's default filters, each via
 * {@code getConstructor(AEChip.class).newInstance(chip)}. Real jAER additionally refuses (and removes from the
 * saved list) any class not in its build-time allowlist inside jAER.jar; the stand-in has no allowlist.</li>
 * </ul>
 */
@SuppressWarnings({"rawtypes", "unchecked"})
public class FilterChain extends LinkedList<EventFilter2D> {

    private static final long serialVersionUID = 1L;
    static final Logger log = Logger.getLogger("net.sf.jaer");
    static final Class[] filterConstructorParams = {AEChip.class};

    AEChip chip;
    protected float updateIntervalMs;
    private boolean filteringEnabled = true;
    private boolean enclosed;
    private EventFilter enclosingFilter;
    private final transient PropertyChangeSupport support = new PropertyChangeSupport(this);

    public FilterChain(AEChip chip) {
        this.chip = chip;
        updateIntervalMs = chip.getPrefs().getFloat("FilterChain.updateIntervalMs", 10);
    }

    /** Calls resetFilter() of every filter. */
    public void reset() {
        for (EventFilter2D f : this) {
            f.resetFilter();
        }
    }

    public void cleanup() {
        for (EventFilter f : this) {
            f.cleanup();
        }
    }

    public EventPacket filterPacket(EventPacket in) {
        if (!filteringEnabled || isEmpty()) {
            return in;
        }
        for (EventFilter2D f : this) {
            if (f.isFilterEnabled()) {
                in = f.filterPacket(in);
            }
        }
        return in;
    }

    public PacketBundle filterBundle(PacketBundle in) {
        if (in == null || !filteringEnabled || isEmpty() || in.isEmpty()) {
            return in;
        }
        PacketBundle result = new PacketBundle();
        for (TypedDataPacket p : in) {
            TypedDataPacket cur = p;
            for (EventFilter2D f : this) {
                if (!f.isFilterEnabled()) {
                    continue;
                }
                try {
                    cur = f.processTyped(cur);
                    if (cur == null) {
                        break;
                    }
                } catch (Exception e) {
                    log.log(Level.WARNING, "Filter " + f + " threw in processTyped", e);
                    f.setFilterEnabled(false);
                }
            }
            if (cur != null) {
                result.addAllowEmpty(cur);
            }
        }
        return result;
    }

    /** First filter of exactly this class, or null. */
    public EventFilter2D findFilter(Class filterClass) {
        for (EventFilter2D f : this) {
            if (f.getClass() == filterClass) {
                return f;
            }
        }
        return null;
    }

    @Override
    public boolean add(EventFilter2D filter) {
        boolean added = super.add(filter);
        filter.setControlsVisible(false);
        return added;
    }

    public boolean remove(EventFilter2D filter) {
        return super.remove(filter);
    }

    public boolean isAnyFilterEnabled() {
        for (EventFilter2D f : this) {
            if (f.isFilterEnabled()) {
                return true;
            }
        }
        return false;
    }

    public void setFilteringEnabled(boolean b) {
        filteringEnabled = b;
    }

    public boolean isFilteringEnabled() {
        return filteringEnabled;
    }

    String prefsKey() {
        return "FilterFrame.filters";
    }

    public synchronized void contructPreferredFilters() {
        clear();
        List<String> names;
        try {
            byte[] bytes = chip.getPrefs().getByteArray(prefsKey(), null);
            if (bytes != null) {
                try (ObjectInputStream in = new ObjectInputStream(new ByteArrayInputStream(bytes))) {
                    names = (ArrayList<String>) in.readObject();
                }
            } else {
                names = chip.getDefaultEventFilterClassNames();
            }
        } catch (Exception e) {
            log.warning("cannot read preferred filters: " + e);
            return;
        }
        for (String name : names) {
            try {
                Class<?> c = Class.forName(name);
                if (findFilter(c) != null) {
                    continue;
                }
                Constructor<?> co = c.getConstructor(filterConstructorParams);
                add((EventFilter2D) co.newInstance(chip));
            } catch (Exception | LinkageError e) {
                log.warning("couldn't construct filter " + name + ": " + e);
            }
        }
    }

    /** Calls initFilter() of every filter (and of their enclosed chains); exceptions are logged. */
    public void initFilters() {
        for (EventFilter f : this) {
            try {
                f.initFilter();
                FilterChain efc = f.getEnclosedFilterChain();
                if (efc != null && !efc.isEmpty()) {
                    efc.initFilters();
                }
            } catch (Exception e) {
                log.log(Level.WARNING, "Exception initializing filter " + f, e);
            }
        }
    }

    public boolean isEnclosed() {
        return enclosed;
    }

    public void setEnclosed(boolean enclosed, EventFilter enclosingFilter) {
        this.enclosed = enclosed;
        this.enclosingFilter = enclosingFilter;
    }

    public PropertyChangeSupport getSupport() {
        return support;
    }

    public float getUpdateIntervalMs() {
        return updateIntervalMs;
    }

    public void setUpdateIntervalMs(float updateIntervalMs) {
        this.updateIntervalMs = updateIntervalMs;
    }
}

package net.sf.jaer.eventprocessing;

import java.beans.PropertyChangeEvent;
import java.beans.PropertyChangeListener;
import java.beans.PropertyChangeSupport;
import java.lang.reflect.Modifier;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.Locale;
import java.util.Set;
import java.util.logging.Logger;
import java.util.prefs.Preferences;
import net.sf.jaer.Description;
import net.sf.jaer.Help;
import net.sf.jaer.chip.AEChip;
import net.sf.jaer.graphics.FrameAnnotater;

/**
 * Stand-in for jAER 3.3 {@code net.sf.jaer.eventprocessing.EventFilter}, with jAER's documented behaviour for what a
 * plugin filter relies on:
 * <ul>
 * <li>Preferences: the filter's node is the chip's node plus one child per concrete EventFilter whose constructor
 * is running (outermost first), i.e. {@code <chipNode>/<SimpleClassName>} for a top-level filter and
 * {@code <chipNode>/<Outer>/<Inner>} for an enclosed one. Keys are {@code "<SimpleClassName>.<key>"}. Every getX
 * records key, type, value and default in {@link #preferencesMap} (used by {@link #restoreDefaultPreferences()}).</li>
 * <li>Tooltips and groups are kept in maps with lower-cased property names.</li>
 * <li>{@link #getSupport()} is a PropertyChangeSupport whose source is the filter; {@link #setFilterEnabled} fires
 * "filterEnabled" and stores {@code "<SimpleClassName>.filterEnabled"} unless enclosed.</li>
 * <li>Filters start disabled. The annotation flag starts true, but {@link #isAnnotationEnabled()} is true only
 * for an enabled {@link FrameAnnotater}.</li>
 * </ul>
 * jAER's EventFilter extends the deprecated {@code java.util.Observable}; the stand-in leaves that out.
 */
@SuppressWarnings("rawtypes")
public abstract class EventFilter implements PropertyChangeListener {

    public static final String TOOLTIP_GROUP_GLOBAL = "Global";

    public static final Logger log = Logger.getLogger("net.sf.jaer");

    /** One recorded preference: property name, value type, value read and default. */
    public record PrefsKeyClassValueDefault(String key, Class type, Object value, Object defaultValue) {
    }

    protected HashMap<String, PrefsKeyClassValueDefault> preferencesMap = new HashMap<>();
    protected HashMap<String, PrefsKeyClassValueDefault> clearedProperties = new HashMap<>();
    protected PropertyChangeSupport support = new PropertyChangeSupport(this);
    protected EventFilter enclosedFilter;
    protected FilterChain enclosedFilterChain;
    protected boolean annotationEnabled = true;
    protected boolean filterEnabled = false;
    protected boolean controlsVisible = false;
    public boolean selected = false;
    protected AEChip chip;
    protected ArrayList<String> hiddenProperties = new ArrayList<>();

    private Preferences prefs;
    private boolean enclosed;
    private EventFilter enclosingFilter;
    private final HashMap<String, String> tooltips = new HashMap<>();
    private HashMap<String, String> property2Group;
    private HashMap<String, ArrayList<String>> group2Properties;
    private final HashSet<String> preferredProperties = new HashSet<>();

    public EventFilter(AEChip chip) {
        this.chip = chip;
        prefs = buildPrefsNode();
        hideProperty("hideNonEnabledEnclosedFilters");
    }

    private Preferences buildPrefsNode() {
        if (chip == null) {
            return Preferences.userNodeForPackage(getClass());
        }
        Preferences p = chip.getPrefs();
        StackTraceElement[] trace = Thread.currentThread().getStackTrace();
        for (int i = trace.length - 1; i >= 0; i--) {
            if (!"<init>".equals(trace[i].getMethodName())) {
                continue;
            }
            Class<?> c;
            try {
                c = Class.forName(trace[i].getClassName(), false, getClass().getClassLoader());
            } catch (ClassNotFoundException | LinkageError e) {
                continue;
            }
            if (!Modifier.isAbstract(c.getModifiers()) && EventFilter.class.isAssignableFrom(c)) {
                p = p.node(c.getSimpleName());
                if (c == getClass()) {
                    return p;
                }
            }
        }
        return p.node(getClass().getSimpleName());
    }

    public abstract void resetFilter();

    public abstract void initFilter();

    public void initGUI() {
    }

    public synchronized void cleanup() {
        if (getEnclosedFilter() != null) {
            getEnclosedFilter().cleanup();
        }
        if (getEnclosedFilterChain() != null) {
            getEnclosedFilterChain().cleanup();
        }
    }

    public boolean isFilterEnabled() {
        return filterEnabled;
    }

    public synchronized void setFilterEnabled(boolean enabled) {
        boolean was = filterEnabled;
        filterEnabled = enabled;
        if (getEnclosedFilter() != null) {
            getEnclosedFilter().setFilterEnabled(enabled);
        }
        if (getEnclosedFilterChain() != null) {
            for (EventFilter f : getEnclosedFilterChain()) {
                f.setFilterEnabled(enabled);
            }
        }
        if (!isEnclosed()) {
            prefs.putBoolean(prefsEnabledKey(), enabled);
        }
        support.firePropertyChange("filterEnabled", was, enabled);
    }

    public void setControlsVisible(boolean yes) {
        controlsVisible = yes;
    }

    public boolean isControlsVisible() {
        return controlsVisible;
    }

    public AEChip getChip() {
        return chip;
    }

    public void setChip(AEChip chip) {
        this.chip = chip;
    }

    public EventFilter getEnclosedFilter() {
        return enclosedFilter;
    }

    public void setEnclosedFilter(EventFilter enclosedFilter, EventFilter enclosingFilter) {
        this.enclosedFilter = enclosedFilter;
        this.enclosingFilter = enclosingFilter;
        if (enclosedFilter != null) {
            enclosedFilter.setEnclosed(true, enclosingFilter);
        }
    }

    /**
     * True only for a {@link FrameAnnotater} whose annotation flag is set and which is enabled (and, when enclosed,
     * whose enclosing filter is enabled), as in jAER.
     */
    public boolean isAnnotationEnabled() {
        if (!(this instanceof FrameAnnotater) || !annotationEnabled || !isFilterEnabled()) {
            return false;
        }
        return !isEnclosed() || (getEnclosingFilter() != null && getEnclosingFilter().isFilterEnabled());
    }

    public void setAnnotationEnabled(boolean annotationEnabled) {
        this.annotationEnabled = annotationEnabled;
    }

    public boolean isEnclosed() {
        return enclosed;
    }

    public void setEnclosed(boolean enclosed, EventFilter enclosingFilter) {
        this.enclosed = enclosed;
        this.enclosingFilter = enclosingFilter;
    }

    public FilterChain getEnclosedFilterChain() {
        return enclosedFilterChain;
    }

    public void setEnclosedFilterChain(FilterChain enclosedFilterChain) {
        this.enclosedFilterChain = enclosedFilterChain;
        if (enclosedFilterChain != null) {
            for (EventFilter f : enclosedFilterChain) {
                f.setEnclosed(true, this);
            }
        }
    }

    public EventFilter getEnclosingFilter() {
        return enclosingFilter;
    }

    public void setEnclosingFilter(EventFilter enclosingFilter) {
        this.enclosingFilter = enclosingFilter;
    }

    public boolean isSelected() {
        return selected;
    }

    public void setSelected(boolean selected) {
        this.selected = selected;
    }

    public PropertyChangeSupport getSupport() {
        return support;
    }

    protected boolean preferenceExists(String key) {
        return prefs.get(prefsKeyHeader() + key, null) != null;
    }

    /**
     * jAER registers the filter for the viewer's property changes (file open, timestamps reset) when the chip has a
     * viewer. The stand-in chip never has a viewer, so this does nothing.
     */
    protected void maybeAddListeners(AEChip chip) {
    }

    /** jAER's EventFilter reacts to viewer/file events here (only while enabled); the stand-in ignores them. */
    @Override
    public void propertyChange(PropertyChangeEvent evt) {
    }

    public String getShortName() {
        return getClass().getSimpleName();
    }

    public Preferences getPrefs() {
        return prefs;
    }

    public Preferences prefs() {
        return prefs;
    }

    public void setPrefs(Preferences prefs) {
        this.prefs = prefs;
    }

    public void setPreferredEnabledState() {
        setFilterEnabled(prefs.getBoolean(prefsEnabledKey(), filterEnabled));
    }

    /** {@code "<SimpleClassName>.filterEnabled"}. */
    public String prefsEnabledKey() {
        return getClass().getSimpleName() + ".filterEnabled";
    }

    public boolean isPreferenceStored(String key) {
        return getString(key, null) != null;
    }

    /** {@code "<SimpleClassName>."}. */
    protected String prefsKeyHeader() {
        return getClass().getSimpleName() + ".";
    }

    /** Removes every stored preference that a getX call recorded; returns them (by property name) with their defaults. */
    public HashMap<String, PrefsKeyClassValueDefault> restoreDefaultPreferences() {
        clearedProperties.clear();
        for (String k : preferencesMap.keySet()) {
            if (prefs.get(k, null) != null) {
                clearedProperties.put(k.substring(prefsKeyHeader().length()), preferencesMap.get(k));
                prefs.remove(k);
            }
        }
        return clearedProperties;
    }

    private void record(String key, Class type, Object value, Object def) {
        preferencesMap.put(prefsKeyHeader() + key, new PrefsKeyClassValueDefault(key, type, value, def));
    }

    public void putLong(String key, long value) {
        prefs.putLong(prefsKeyHeader() + key, value);
    }

    public void putInt(String key, int value) {
        prefs.putInt(prefsKeyHeader() + key, value);
    }

    public void putFloat(String key, float value) {
        prefs.putFloat(prefsKeyHeader() + key, value);
    }

    public void putDouble(String key, double value) {
        prefs.putDouble(prefsKeyHeader() + key, value);
    }

    public void putBoolean(String key, boolean value) {
        prefs.putBoolean(prefsKeyHeader() + key, value);
    }

    public void putString(String key, String value) {
        prefs.put(prefsKeyHeader() + key, value);
    }

    public long getLong(String key, long def) {
        long v = prefs.getLong(prefsKeyHeader() + key, def);
        record(key, Long.TYPE, v, def);
        return v;
    }

    public int getInt(String key, int def) {
        int v = prefs.getInt(prefsKeyHeader() + key, def);
        record(key, Integer.TYPE, v, def);
        return v;
    }

    public float getFloat(String key, float def) {
        float v = prefs.getFloat(prefsKeyHeader() + key, def);
        record(key, Float.TYPE, v, def);
        return v;
    }

    public double getDouble(String key, double def) {
        double v = prefs.getDouble(prefsKeyHeader() + key, def);
        record(key, Double.TYPE, v, def);
        return v;
    }

    public boolean getBoolean(String key, boolean def) {
        boolean v = prefs.getBoolean(prefsKeyHeader() + key, def);
        record(key, Boolean.TYPE, v, def);
        return v;
    }

    public String getString(String key, String def) {
        String v = prefs.get(prefsKeyHeader() + key, def);
        record(key, String.class, v, def);
        return v;
    }

    /** The class's {@link Description} value, or null. */
    public String getDescription() {
        Description d = getClass().getAnnotation(Description.class);
        return d == null ? null : d.value();
    }

    /** The class's {@link Help} HTML, or null when absent or blank. */
    public String getHelp() {
        Help h = getClass().getAnnotation(Help.class);
        if (h == null || h.value() == null || h.value().trim().isEmpty()) {
            return null;
        }
        return h.value();
    }

    public boolean hasHelp() {
        return getHelp() != null;
    }

    private static String lc(String s) {
        return s.toLowerCase(Locale.ROOT);
    }

    public void addPropertyToGroup(String groupName, String propertyName) {
        if (property2Group == null) {
            property2Group = new HashMap<>();
            group2Properties = new HashMap<>();
        }
        property2Group.put(lc(propertyName), groupName);
        group2Properties.computeIfAbsent(groupName, g -> new ArrayList<>(2)).add(lc(propertyName));
    }

    public final void setPropertyTooltip(String propertyName, String tooltip) {
        tooltips.put(lc(propertyName), tooltip);
    }

    public final void setPropertyTooltip(String groupName, String propertyName, String tooltip) {
        setPropertyTooltip(propertyName, tooltip);
        addPropertyToGroup(groupName, propertyName);
    }

    public final void setPropertyTooltipBold(String groupName, String propertyName, String tooltip) {
        setPropertyTooltip(groupName, propertyName, tooltip);
        markPropertyAsPreferred(propertyName);
    }

    public final void markPropertyAsPreferred(String propertyName) {
        preferredProperties.add(propertyName);
    }

    /** Tooltip for the property (case-insensitive), falling back to the tooltip of its "do" button. */
    public final String getPropertyTooltip(String propertyName) {
        String s = tooltips.get(lc(propertyName));
        return s != null ? s : tooltips.get("do" + lc(propertyName));
    }

    /** True when marked preferred, or when no property at all is marked (then everything counts as preferred). */
    public boolean isPropertyPreferred(String propertyName) {
        return preferredProperties.isEmpty() || preferredProperties.contains(propertyName);
    }

    public String getPropertyGroup(String propertyName) {
        return property2Group == null ? null : property2Group.get(lc(propertyName));
    }

    public ArrayList<String> getPropertyGroupList(String groupName) {
        return group2Properties == null ? null : group2Properties.get(groupName);
    }

    public Set<String> getPropertyGroupSet() {
        return group2Properties == null ? null : group2Properties.keySet();
    }

    public HashMap<String, String> getPropertyGroupMap() {
        return property2Group;
    }

    public boolean hasPropertyGroups() {
        return property2Group != null;
    }

    protected void hideProperty(String propertyName) {
        if (!hiddenProperties.contains(propertyName)) {
            hiddenProperties.add(propertyName);
        }
    }

    public boolean isPropertyHidden(String propertyName) {
        return hiddenProperties.contains(propertyName);
    }
}

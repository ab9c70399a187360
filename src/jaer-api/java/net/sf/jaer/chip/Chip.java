package net.sf.jaer.chip;

import java.beans.PropertyChangeSupport;
import java.util.prefs.Preferences;

/**
 * Stand-in for jAER 3.3 {@code net.sf.jaer.chip.Chip}. Preferences: like jAER 3.3, every chip uses the user node
 * {@code /jaer/chips/<SimpleClassName>} (tests may replace it with {@link #setPrefs} before constructing filters).
 * jAER's Chip extends the deprecated {@code java.util.Observable}; the stand-in leaves that out (the filter does
 * not use it; binary compatibility is unaffected).
 */
public class Chip {

    protected String name;
    protected PropertyChangeSupport support = new PropertyChangeSupport(this);
    private Preferences prefs;

    public Chip() {
        prefs = Preferences.userRoot().node(prefsNodeName());
    }

    /** {@code /jaer/chips/<SimpleClassName>}. */
    public String prefsNodeName() {
        return "/jaer/chips/" + getClass().getSimpleName();
    }

    public void cleanup() {
    }

    public String getName() {
        return name;
    }

    public void setName(String name) {
        this.name = name;
    }

    public Preferences getPrefs() {
        return prefs;
    }

    public void setPrefs(Preferences prefs) {
        this.prefs = prefs;
    }

    public PropertyChangeSupport getSupport() {
        return support;
    }

    public void setSupport(PropertyChangeSupport support) {
        this.support = support;
    }
}

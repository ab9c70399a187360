package io.github.imusteadicam.jaer;

import java.util.prefs.BackingStoreException;
import net.sf.jaer.chip.AEChip;
import net.sf.jaer.chip.TypedEventExtractor;
import net.sf.jaer.event.PolarityEvent;

/**
 * Chips for the filter's unit tests (stand-in and real jAER alike): own classes, so that their
 * preferences live in their own nodes (/jaer/chips/&lt;SimpleName&gt;), with the DAVIS address layout
 * (x &lt;&lt; 12 | y &lt;&lt; 22 | type) from a plain TypedEventExtractor.
 */
final class SteadicamTestChips {
    private SteadicamTestChips() {
    }

    /** A DAVIS240-sized chip: 240 x 180 pixels of 18.5 um. */
    public static class Davis240TestChip extends AEChip {
        public Davis240TestChip() {
            setSizeX(240);
            setSizeY(180);
            setNumCellTypes(2);
            setPixelWidthUm(18.5f);
            setPixelHeightUm(18.5f);
            setEventExtractor(davisLayout(this));
        }
    }

    /** Another DAVIS240-sized chip with its own preferences node. */
    public static class Davis240PrefsTestChip extends Davis240TestChip {
    }

    /** A DVS128-like chip: 128 x 128 pixels of 40 um, no IMU. */
    public static class Dvs128TestChip extends AEChip {
        public Dvs128TestChip() {
            setSizeX(128);
            setSizeY(128);
            setNumCellTypes(2);
            setPixelWidthUm(40f);
            setPixelHeightUm(40f);
            setEventExtractor(davisLayout(this));
        }
    }

    static TypedEventExtractor<PolarityEvent> davisLayout(AEChip chip) {
        TypedEventExtractor<PolarityEvent> ex = new TypedEventExtractor<PolarityEvent>(chip) {
        };
        ex.setXshift((byte) 12);
        ex.setYshift((byte) 22);
        ex.setXmask(0x3FF << 12);
        ex.setYmask(0x1FF << 22);
        ex.setTypemask(1);
        return ex;
    }

    /** A filter on the chip with default settings (its stored preferences cleared first). */
    static ImuSteadicam freshFilter(AEChip chip) {
        try {
            new ImuSteadicam(chip).getPrefs().clear();
        } catch (BackingStoreException e) {
            throw new IllegalStateException(e);
        }
        return new ImuSteadicam(chip);
    }

    static void removePrefs(AEChip chip) {
        try {
            chip.getPrefs().removeNode();
        } catch (BackingStoreException | IllegalStateException e) {
            // already gone
        }
    }
}

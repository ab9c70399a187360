package io.github.imusteadicam.jaer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.imusteadicam.core.warp.WarpModel;
import java.beans.Introspector;
import java.beans.PropertyChangeEvent;
import java.beans.PropertyChangeListener;
import java.beans.PropertyDescriptor;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JTextField;
import net.sf.jaer.Help;
import net.sf.jaer.eventprocessing.EventFilter;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * What the filter shows in jAER's filter window: wrapped tooltips, the status field, the help text,
 * the overlay switches and what the Defaults button does (jAER's EventFilter.restoreDefaultPreferences).
 */
class ImuSteadicamPanelTest {
    /** A chip of its own, so that its preferences node is this test's. */
    public static class PanelTestChip extends SteadicamTestChips.Davis240TestChip {
    }

    static PanelTestChip chip;

    @BeforeAll
    static void chip() {
        chip = new PanelTestChip();
    }

    @AfterAll
    static void dropPrefs() {
        SteadicamTestChips.removePrefs(chip);
    }

    @Test
    void everyTooltipIsHtmlWrappedToAReadableWidth() throws Exception {
        ImuSteadicam f = SteadicamTestChips.freshFilter(chip);
        Set<String> names = new HashSet<>();
        for (PropertyDescriptor p : Introspector.getBeanInfo(ImuSteadicam.class, net.sf.jaer.eventprocessing.EventFilter2D.class)
                .getPropertyDescriptors()) {
            if (p.getReadMethod() != null && p.getWriteMethod() != null) {
                names.add(p.getName());
            }
        }
        names.addAll(List.of("calibrateGyro", "eraseCalibration", "resetTransform"));
        for (String n : names) {
            String tip = f.getPropertyTooltip(n);
            assertNotNull(tip, n);
            assertTrue(tip.startsWith("<html>") && tip.endsWith("</html>"), n + ": " + tip);
            String body = tip.substring("<html>".length(), tip.length() - "</html>".length());
            for (String line : body.split("<br>")) {
                String plain = line.replace("&lt;", "<").replace("&gt;", ">").replace("&amp;", "&");
                assertTrue(plain.length() <= WrappedText.TOOLTIP_CHARS, n + ": line of " + plain.length() + " chars: " + plain);
            }
        }
        assertTrue(f.getPropertyTooltip("lateEvents").split("<br>").length >= 4, "the long lateEvents tooltip is several lines");
    }

    @Test
    void wrappingKeepsEveryWordAndEveryLineWithinTheWidth() {
        String text = "calibration refused: the camera moved during the capture (standard deviation 3.2 deg/s, "
                + "largest deviation 9.1 deg/s); keep it still and press CalibrateGyro again";
        List<String> lines = WrappedText.wrap(text, String::length, 30);
        assertTrue(lines.size() >= 5, lines.toString());
        lines.forEach(l -> assertTrue(l.length() <= 30, l));
        assertEquals(text, String.join(" ", lines));
        assertEquals(List.of("abcde", "fghij", "k"), WrappedText.wrap("abcdefghijk", String::length, 5), "a long word is broken");
        List<String> fitted = WrappedText.fit(new String[] {text, "second paragraph"}, String::length, 30, 3);
        assertEquals(3, fitted.size());
        assertTrue(fitted.get(2).endsWith(WrappedText.CUT) && fitted.get(2).length() <= 30, fitted.toString());
        assertEquals(List.of("short", "text"), WrappedText.fit(new String[] {"short", null, " ", "text"}, String::length, 30, 3));
        assertEquals("<html>a &lt;b&gt; &amp; c</html>", WrappedText.tooltip("a <b> & c"));
    }

    /** A stand-in for jAER's FilterPanel: a Swing container listening to the filter, with a control named "status". */
    static final class FakePanel extends JPanel implements PropertyChangeListener {
        final JTextField field = new JTextField("status");
        int events;

        FakePanel() {
            JPanel control = new JPanel();
            control.setName("status");
            control.add(new JLabel("status"));
            control.add(field);
            JPanel group = new JPanel();
            group.add(control);
            add(group);
        }

        @Override
        public void propertyChange(PropertyChangeEvent evt) {
            events++;
        }
    }

    @Test
    void theStatusIsAPropertyJaerShowsReadOnlyAndKeptCurrentWithoutPropertyEvents() throws Exception {
        ImuSteadicam f = SteadicamTestChips.freshFilter(chip);
        PropertyDescriptor status = null;
        for (PropertyDescriptor p : Introspector.getBeanInfo(ImuSteadicam.class).getPropertyDescriptors()) {
            if (p.getName().equals("status")) {
                status = p;
            }
        }
        assertNotNull(status);
        assertEquals(String.class, status.getPropertyType());
        assertNotNull(status.getWriteMethod(), "jAER's FilterPanel shows only properties with a setter");
        String before = f.getStatus();
        f.setStatus("typed by the user");
        assertEquals(before, f.getStatus(), "the setter ignores what it is given");

        FakePanel panel = new FakePanel();
        f.getSupport().addPropertyChangeListener(panel);
        PanelStatusField field = new PanelStatusField(f);
        field.show("stabilizing: events in 1,234");
        assertEquals("stabilizing: events in 1,234", panel.field.getText());
        assertFalse(panel.field.isEditable());
        assertTrue(panel.field.getToolTipText().contains("events in 1,234"), panel.field.getToolTipText());
        assertEquals(0, panel.events, "no property-change events (jAER would record each as an undoable edit)");
        assertEquals(null, PanelStatusField.field(new JPanel()), "no status control, nothing to write");
    }

    @Test
    void theHelpStandsOnItsOwn() {
        String help = ImuSteadicam.class.getAnnotation(Help.class).value();
        assertFalse(help.contains("docs/jaer.md"), "a jAER user does not have the project's docs folder");
        for (String needed : new String[] {"Delbruck", "Villanueva", "Longinotti", "ISCAS 2014", "Calibrate", "still",
                "Erase Calibration", ImuSteadicam.PROJECT_URL}) {
            assertTrue(help.contains(needed), needed);
        }
    }

    @Test
    void theOverlaySwitchesPersist() {
        ImuSteadicam f = SteadicamTestChips.freshFilter(chip);
        assertTrue(f.isShowOverlay());
        assertTrue(f.isShowOverlayText());
        f.setShowOverlay(false);
        f.setShowOverlayText(false);
        ImuSteadicam g = new ImuSteadicam(chip);
        assertFalse(g.isShowOverlay());
        assertFalse(g.isShowOverlayText());
    }

    @Test
    void defaultsResetsTheSettingsOfTheRunningFilterButKeepsTheGyroCalibration() {
        ImuSteadicam fresh = SteadicamTestChips.freshFilter(chip);
        String header = "ImuSteadicam.";
        fresh.getPrefs().putFloat(header + "gyroBiasXDegPerS", 1.5f);
        fresh.getPrefs().putFloat(header + "gyroBiasYDegPerS", -0.5f);
        fresh.getPrefs().putFloat(header + "gyroBiasZDegPerS", 0.25f);
        ImuSteadicam f = new ImuSteadicam(chip);
        SimJaerPackets packets = new SimJaerPackets(ImuSteadicamSettingsTest.still(20_000), 180, 10_000, 0);
        f.filterPacket(packets.polarityPacket(0, chip));
        assertEquals(1.5, f.engine().stabilizer().biasDegPerS()[0], 1e-6);
        f.setWarpModel(WarpModel.PAPER);
        f.setLensFocalLengthMm(12);
        f.setShowOverlayText(false);
        Set<String> fired = new HashSet<>();
        f.getSupport().addPropertyChangeListener(e -> fired.add(e.getPropertyName()));

        HashMap<String, EventFilter.PrefsKeyClassValueDefault> cleared = f.restoreDefaultPreferences();
        assertTrue(cleared.keySet().containsAll(Set.of("warpModel", "lensFocalLengthMm", "showOverlayText")), cleared.keySet().toString());
        assertTrue(cleared.keySet().stream().noneMatch(k -> k.startsWith("gyroBias")), "the calibration is not a setting: " + cleared.keySet());
        SteadicamSettings d = new SteadicamSettings();
        assertEquals(d.warpModel(), f.getWarpModel(), "the running filter is on the default too (jAER's panel cannot set enums)");
        assertEquals(d.lensFocalLengthMm(), f.getLensFocalLengthMm());
        assertTrue(f.isShowOverlayText());
        assertTrue(fired.containsAll(Set.of("warpModel", "lensFocalLengthMm", "showOverlayText")), "the panel is told: " + fired);
        assertEquals(null, f.getPrefs().get(header + "warpModel", null));
        assertEquals(1.5f, f.getPrefs().getFloat(header + "gyroBiasXDegPerS", 0f), "the stored calibration stays");
        f.filterPacket(packets.polarityPacket(1, chip));
        assertEquals(0.25, f.engine().stabilizer().biasDegPerS()[2], 1e-6, "and the running filter keeps using it");
        assertTrue(f.snapshot().lines()[1].contains("gyro calibration kept"), f.snapshot().lines()[1]);
        assertEquals(-0.5f, new ImuSteadicam(chip).getGyroBiasDegPerS()[1]);
    }
}

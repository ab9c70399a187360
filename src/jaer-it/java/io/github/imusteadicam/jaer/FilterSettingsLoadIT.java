package io.github.imusteadicam.jaer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import ch.unizh.ini.jaer.chip.retina.DVXplorer;
import eu.seebetter.ini.chips.davis.DAVIS240C;
import io.github.imusteadicam.core.warp.OutputMode;
import io.github.imusteadicam.core.warp.WarpModel;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.File;
import java.util.prefs.Preferences;
import net.sf.jaer.chip.AEChip;
import net.sf.jaer.eventprocessing.EventFilter2D;
import net.sf.jaer.eventprocessing.FilterChain;
import net.sf.jaer.eventprocessing.filter.PreferencesMover;
import org.junit.jupiter.api.Test;

/**
 * Real jAER 3.3 loads filters/DAVIS240C-4.5mm.xml (and the DVXplorer preset on jAER's DVXplorer chip) the way its "Import preferences..." does
 * (PreferencesMover.immportPrefs, then FilterFrame.renewContents: contructPreferredFilters and
 * initFilters): the chain holds ImuSteadicam with the file's values. The user's DAVIS240C preferences
 * are saved before and put back after. The build's test allowlist stands in for `jaer install`.
 */
class FilterSettingsLoadIT {

    @Test
    void jaerLoadsTheSettingsFileIntoARealChain() throws Exception {
        DAVIS240C chip = new DAVIS240C();
        ImuSteadicam f = load(chip, "filters/DAVIS240C-4.5mm.xml", "/jaer/chips/DAVIS240C");
        assertEquals(4.5f, f.getLensFocalLengthMm());
        assertEquals(2500f, f.getTauPanTiltMs()); // the filter's own default, which the presets keep
        assertEquals(30f, f.getResetLimitDeg());
        assertEquals(WarpModel.ROTATION, f.getWarpModel());
        assertEquals(OutputMode.FLAG, f.getOffArrayPolicy());
        assertEquals(LateEventPolicy.AUTO, f.getLateEvents());
        assertEquals(1000, f.getCalibrationSamples());
    }

    @Test
    void theDvxplorerPresetLoadsIntoJaersDvxplorerChip() throws Exception {
        DVXplorer chip = new DVXplorer();
        assertEquals(9f, chip.getPixelWidthUm(), "jAER's DVXplorer reports 9 um pixels (the filter takes the pitch from the chip)");
        ImuSteadicam f = load(chip, "filters/DVXplorer-4.5mm.xml", "/jaer/chips/DVXplorer");
        assertEquals(4.5f, f.getLensFocalLengthMm());
    }

    /** Imports the file as jAER does and rebuilds the chip's chain; puts the chip's own preferences back afterwards. */
    private static ImuSteadicam load(AEChip chip, String path, String expectedNode) throws Exception {
        File file = new File(path);
        assertTrue(file.isFile(), "missing " + file.getAbsolutePath());
        Preferences node = chip.getPrefs();
        assertEquals(expectedNode, node.absolutePath());
        ByteArrayOutputStream backup = new ByteArrayOutputStream();
        node.exportSubtree(backup);
        try {
            PreferencesMover.immportPrefs(file);
            FilterChain chain = chip.getFilterChain();
            chain.contructPreferredFilters();
            chain.initFilters();
            EventFilter2D found = chain.findFilter(ImuSteadicam.class);
            assertNotNull(found, "jAER built ImuSteadicam from FilterFrame.filters: " + chain);
            ImuSteadicam f = (ImuSteadicam) found;
            f.setPreferredEnabledState();
            assertTrue(f.isFilterEnabled(), "the file enables the filter");
            return f;
        } finally {
            node.removeNode();
            Preferences.importPreferences(new ByteArrayInputStream(backup.toByteArray()));
        }
    }
}

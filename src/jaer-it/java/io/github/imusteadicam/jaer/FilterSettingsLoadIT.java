package io.github.imusteadicam.jaer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import eu.seebetter.ini.chips.davis.DAVIS240C;
import io.github.imusteadicam.core.warp.OffArrayPolicy;
import io.github.imusteadicam.core.warp.WarpModel;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.File;
import java.util.prefs.Preferences;
import net.sf.jaer.eventprocessing.EventFilter2D;
import net.sf.jaer.eventprocessing.FilterChain;
import net.sf.jaer.eventprocessing.filter.PreferencesMover;
import org.junit.jupiter.api.Test;

/**
 * Real jAER 3.3 loads filters/DAVIS240C-4.5mm.xml the way its "Import preferences..." does
 * (PreferencesMover.immportPrefs, then FilterFrame.renewContents: contructPreferredFilters and
 * initFilters): the chain holds ImuSteadicam with the file's values. The user's DAVIS240C preferences
 * are saved before and put back after. The build's test allowlist stands in for `jaer install`.
 */
class FilterSettingsLoadIT {

    @Test
    void jaerLoadsTheSettingsFileIntoARealChain() throws Exception {
        File file = new File("filters/DAVIS240C-4.5mm.xml");
        assertTrue(file.isFile(), "missing " + file.getAbsolutePath());
        DAVIS240C chip = new DAVIS240C();
        Preferences node = chip.getPrefs();
        assertEquals("/jaer/chips/DAVIS240C", node.absolutePath());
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
            assertEquals(4.5f, f.getLensFocalLengthMm());
            assertEquals(1000f, f.getTauPanTiltMs());
            assertEquals(30f, f.getResetLimitDeg());
            assertEquals(WarpModel.ROTATION, f.getWarpModel());
            assertEquals(OffArrayPolicy.FLAG, f.getOffArrayPolicy());
            assertEquals(LateEventPolicy.AUTO, f.getLateEvents());
            assertEquals(1000, f.getCalibrationSamples());
            f.setPreferredEnabledState();
            assertTrue(f.isFilterEnabled(), "the file enables the filter");
        } finally {
            node.removeNode();
            Preferences.importPreferences(new ByteArrayInputStream(backup.toByteArray()));
        }
    }
}

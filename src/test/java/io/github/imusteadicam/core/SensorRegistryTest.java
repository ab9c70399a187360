package io.github.imusteadicam.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.imusteadicam.core.camera.SensorPreset;
import io.github.imusteadicam.core.camera.UsbBoard;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;

/** Each sensor is described once, and the lookups by name, size and USB id agree with that description. */
class SensorRegistryTest {
    @Test
    void everySensorIsOnceInTheRegistry() {
        Set<String> names = new HashSet<>();
        for (SensorPreset p : SensorPreset.values()) {
            assertTrue(names.add(p.displayName), p.displayName);
            assertTrue(p.widthPx > 0 && p.heightPx > 0, p.name());
            assertTrue(Double.isNaN(p.pixelPitchUm) || p.pixelPitchUm > 0, p.name());
        }
        assertEquals(List.of("DVS128", "DAVIS240C", "DAVIS346B", "DAVIS128", "DAVIS208", "DAVIS640", "DVXplorer", "DVXplorer Lite"),
                List.of(SensorPreset.values()).stream().map(p -> p.displayName).toList());
    }

    @Test
    void lookupsByChipNameAgreeWithTheEntry() {
        for (SensorPreset p : SensorPreset.values()) {
            if (!p.hasAedatIdentity()) {
                assertNull(p.caerName, p.name());
                assertNull(SensorPreset.aedatByName(p.displayName), p.name());
                continue;
            }
            assertSame(p, SensorPreset.byName(p.displayName), p.name());
            assertSame(p, SensorPreset.aedatByName(p.jaerChipClass), p.jaerChipClass);
            assertSame(p, SensorPreset.aedatByName(p.jaerChipClass.substring(p.jaerChipClass.lastIndexOf('.') + 1)));
            assertSame(p, SensorPreset.aedatByName(p.caerName), p.caerName);
            assertSame(p, SensorPreset.aedatByName(p.caerName + "_00000002"), "a DV camera name");
        }
        assertSame(SensorPreset.DAVIS346, SensorPreset.byName("eu.seebetter.ini.chips.davis.Davis346red"));
        assertSame(SensorPreset.DAVIS346, SensorPreset.byName("DAVIS346Cbsi"));
        assertSame(SensorPreset.DAVIS240, SensorPreset.byName("DVS240"));
        assertNull(SensorPreset.byName("ATIS"));
        assertNull(SensorPreset.byName(null));
    }

    @Test
    void lookupsBySizeAgreeWithTheEntry() {
        for (SensorPreset p : SensorPreset.values()) {
            SensorPreset bySize = SensorPreset.forSize(p.widthPx, p.heightPx);
            if (!Double.isNaN(p.pixelPitchUm)) {
                // the first sensor of that size with a known pitch: itself, or one of the same size and pitch source
                assertEquals(p.widthPx, bySize.widthPx, p.name());
                assertEquals(p.heightPx, bySize.heightPx, p.name());
                assertTrue(bySize.ordinal() <= p.ordinal(), p.name());
            }
            SensorPreset davis = SensorPreset.davisBySize(p.widthPx, p.heightPx);
            if (davis != null) {
                assertTrue(davis.hasAedatIdentity() && !davis.dvs128Addresses, p.name());
                assertEquals(p.widthPx, davis.widthPx);
            }
        }
        assertSame(SensorPreset.DAVIS240, SensorPreset.forSize(240, 180));
        assertSame(SensorPreset.DVXPLORER, SensorPreset.forSize(640, 480), "the DAVIS640's pitch is not known here");
        assertSame(SensorPreset.DAVIS640, SensorPreset.davisBySize(640, 480));
        assertNull(SensorPreset.davisBySize(128, 128), "DVS128 or DAVIS128: by name only");
        assertNull(SensorPreset.forSize(100, 100));
    }

    @Test
    void lookupsByUsbIdAgreeWithTheEntry() {
        for (UsbBoard b : UsbBoard.values()) {
            assertSame(b, UsbBoard.byIds(UsbBoard.VENDOR_THESYCON, b.productId));
            assertNull(UsbBoard.byIds(0x04B4, b.productId), "another vendor");
            for (SensorPreset p : SensorPreset.onBoard(b)) {
                String shortName = p.displayName.replaceAll("[A-Z]$", "");
                assertTrue(b.label.contains(shortName), b.label + " names " + shortName);
            }
        }
        for (SensorPreset p : SensorPreset.values()) {
            if (p.usbBoard != null) {
                assertTrue(SensorPreset.onBoard(p.usbBoard).contains(p), p.name());
            }
        }
        assertEquals(List.of(SensorPreset.DAVIS346, SensorPreset.DAVIS640), SensorPreset.onBoard(UsbBoard.DAVIS_FX3));
    }
}

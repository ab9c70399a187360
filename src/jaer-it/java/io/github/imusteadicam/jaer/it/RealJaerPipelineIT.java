package io.github.imusteadicam.jaer.it;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import eu.seebetter.ini.chips.davis.DAVIS240C;
import eu.seebetter.ini.chips.davis.imu.IMUSample;
import net.sf.jaer.event.ApsDvsEvent;
import net.sf.jaer.event.ApsDvsEventPacket;
import net.sf.jaer.event.EventPacket;
import net.sf.jaer.event.ImuPacket;
import net.sf.jaer.event.OutputEventIterator;
import net.sf.jaer.event.PacketBundle;
import net.sf.jaer.event.PolarityEvent;
import net.sf.jaer.eventprocessing.FilterChain;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/** Real jAER 3.3 (-Djaer.home): a DAVIS240C, a FilterChain and hand-made bundles through a trivial filter. */
class RealJaerPipelineIT {

    static DAVIS240C chip;

    @BeforeAll
    static void chip() {
        chip = new DAVIS240C(); // needs an X display (the profile starts Xvfb when DISPLAY is unset)
    }

    @Test
    void davis240cFacts() {
        assertEquals(240, chip.getSizeX());
        assertEquals(180, chip.getSizeY());
        assertEquals(18.5f, chip.getPixelWidthUm());
        assertEquals(18.5f, chip.getPixelHeightUm());
        // DAVIS extractor: x<<12 | y<<22 | type (type at bit 0, no flips); not the raw hardware address layout.
        assertEquals((20 << 22) | (10 << 12) | 1, chip.getEventExtractor().getAddressFromCell(10, 20, 1));
        // the DAVIS IMU control sets the global gyro scale from its preference (default 1000 deg/s full scale)
        System.out.printf("DAVIS240C gyro scale 1/%.2f deg/s per LSB, accel 1/%.0f g per LSB%n",
                1 / IMUSample.getGyroSensitivityScaleFactorDegPerSecPerLsb(), 1 / IMUSample.getAccelSensitivityScaleFactorGPerLsb());
    }

    @Test
    void bundleWithImuAndPolarityReachesTheFilter() {
        FilterChain chain = new FilterChain(chip);
        RecordingFilter f = new RecordingFilter(chip);
        chain.add(f);
        f.setFilterEnabled(true);

        ImuPacket imu = new ImuPacket();
        for (int i = 0; i < 5; i++) {
            imu.appendCopy(new IMUSample(1000 + 400 * i, new short[]{0, -4096, 0, -1800, -33, 66, 0}));
        }
        float g = IMUSample.getGyroSensitivityScaleFactorDegPerSecPerLsb();
        imu.nextOutput().setFromPhysicalUnits(3400, 0, -1, 0, 2f, -1f, 0.5f, 30f);

        EventPacket<PolarityEvent> pol = new EventPacket<>(PolarityEvent.class);
        OutputEventIterator<PolarityEvent> it = pol.outputIterator();
        for (int i = 0; i < 100; i++) {
            PolarityEvent e = it.nextOutput();
            e.timestamp = 1000 + 20 * i;
            e.x = (short) (i % 240);
            e.y = (short) (i % 180);
            e.setPolarity(PolarityEvent.Polarity.On);
            e.address = chip.getEventExtractor().getAddressFromCell(e.x, e.y, e.getType());
        }
        PacketBundle bundle = new PacketBundle();
        bundle.add(imu);
        bundle.add(pol);

        PacketBundle out = chain.filterBundle(bundle);
        assertEquals("IP", f.order.toString());
        assertEquals(6, f.imuDelivered);
        assertEquals(100, f.polarityEvents);
        assertEquals(2, out.getNumPackets());
        assertSame(pol, out.getFirstPolarityPacket());
        assertEquals(33 * g, f.imuCopies.get(0)[1], 1e-5); // tilt = -gx * s
        assertEquals(66 * g, f.imuCopies.get(0)[2], 1e-5); // pan = +gy * s
        assertEquals(2f, f.imuCopies.get(5)[1], g);
        assertEquals(-1f, f.imuCopies.get(5)[2], g);
        assertEquals(0.5f, f.imuCopies.get(5)[3], g);
    }

    @Test
    void legacyApsDvsPacketWithImuSamples() {
        FilterChain chain = new FilterChain(chip);
        RecordingFilter f = new RecordingFilter(chip);
        chain.add(f);
        f.setFilterEnabled(true);
        ApsDvsEventPacket<ApsDvsEvent> p = new ApsDvsEventPacket<>(ApsDvsEvent.class);
        OutputEventIterator<ApsDvsEvent> it = p.outputIterator();
        for (int k = 0; k < 3; k++) {
            it.nextOutput().setImuSample(new IMUSample(k * 1000, new short[]{0, 0, 0, 0, 1, 2, 3}));
            for (int i = 0; i < 10; i++) {
                ApsDvsEvent e = it.nextOutput();
                e.setDvsType();
                e.timestamp = k * 1000 + i;
            }
        }
        chain.filterPacket(p);
        assertEquals(3, f.legacyImu);
        assertEquals(30, f.legacyDvs);
        int dvsOnly = 0;
        for (ApsDvsEvent e : p) {
            dvsOnly++;
        }
        assertEquals(30, dvsOnly, "the default iterator of ApsDvsEventPacket is DVS-only");
        assertTrue(p.getEvent(0).isImuSample());
    }
}

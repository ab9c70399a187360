package io.github.imusteadicam.jaer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import eu.seebetter.ini.chips.davis.DAVIS240C;
import eu.seebetter.ini.chips.davis.imu.IMUSample;
import io.github.imusteadicam.core.StabilizerConfig;
import io.github.imusteadicam.jaer.FilterRuns.Order;
import io.github.imusteadicam.jaer.FilterRuns.Out;
import io.github.imusteadicam.jaer.FilterRuns.Result;
import io.github.imusteadicam.sim.CameraModel;
import io.github.imusteadicam.sim.ShakeMotion;
import io.github.imusteadicam.sim.SimulatedRecording;
import io.github.imusteadicam.sim.SimulationPresets;
import io.github.imusteadicam.sim.SyntheticDavis;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * Real jAER 3.3: the filter in a real FilterChain of a real DAVIS240C (its extractor computes the
 * addresses, its IMU control sets the gyro scale to 1/32.8) on PacketBundles and legacy packets made
 * from the simulated Fig. 5 shake: the same events as the core run directly, in both packet orders.
 */
class ImuSteadicamRealChainIT {
    static DAVIS240C chip;
    static SimulatedRecording rec;
    static SimJaerPackets packets;

    @BeforeAll
    static void setUp() {
        chip = new DAVIS240C();
        CameraModel cam = CameraModel.davis240();
        rec = new SyntheticDavis(SimulationPresets.config(cam, 7, 300_000).withGyroBiasDegPerS(0, 0, 0),
                SimulationPresets.paperFig5Scene(cam), ShakeMotion.paperFig5()).collect();
        packets = new SimJaerPackets(rec, 180, 10_000, 0);
    }

    static ImuSteadicam filter(LateEventPolicy late) {
        ImuSteadicam f = SteadicamTestChips.freshFilter(chip);
        f.setTauPanTiltMs(0);
        f.setTauRollMs(0);
        f.setResetLimitDeg(1000);
        f.setLensFocalLengthMm(6);
        f.setLateEvents(late);
        return f;
    }

    @Test
    void realChainGivesTheCoresEventsOnBothPathsAndOrders() {
        assertEquals(1 / 32.8f, IMUSample.getGyroSensitivityScaleFactorDegPerSecPerLsb(), 1e-6f, "DAVIS240C gyro scale");
        SteadicamSettings s = new SteadicamSettings().withTauPanTiltMs(0).withTauRollMs(0).withResetLimitDeg(1000)
                .withLensFocalLengthMm(6);
        StabilizerConfig config = s.toConfig(s.camera(240, 180, chip.getPixelWidthUm(), chip.getPixelHeightUm()), new double[3]);
        List<Out> core = FilterRuns.runCore(config, chip, packets, null);

        ImuSteadicam typed = filter(LateEventPolicy.EXTRAPOLATE);
        Result t = FilterRuns.runFilter(typed, chip, packets, Order.IMU_FIRST, 1);
        assertEquals(core, t.events);
        Result legacy = FilterRuns.runFilter(filter(LateEventPolicy.EXTRAPOLATE), chip, packets, Order.LEGACY, 1);
        assertEquals(core, legacy.events);
        Result after = FilterRuns.runFilter(filter(LateEventPolicy.BUFFER), chip, packets, Order.IMU_AFTER, 1);
        int n = after.events.size();
        assertTrue(n > rec.size() * 0.9, "BUFFER holds back at most the last slice: " + n);
        List<Out> all = FilterRuns.runCore(config, chip, new SimJaerPackets(rec, 180, 1_000_000, 0), null);
        assertEquals(all.subList(0, n), after.events);
        // the real extractor's address layout: (y << 22) | (x << 12) | type
        Out o = t.visible().get(1234);
        assertEquals((o.yPx() << 22) | (o.xPx() << 12) | o.type(), o.address());
        System.out.printf(Locale.ROOT, "real chain: %d events, %d flagged off-array; %s%n", t.events.size(), t.flagged, typed.getStatus());
    }
}

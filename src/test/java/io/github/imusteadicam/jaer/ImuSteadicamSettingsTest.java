package io.github.imusteadicam.jaer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.imusteadicam.core.imu.GyroCalibration;
import io.github.imusteadicam.core.kinematics.IntegrationMethod;
import io.github.imusteadicam.core.warp.OutputMode;
import io.github.imusteadicam.core.warp.WarpModel;
import io.github.imusteadicam.jaer.FilterRuns.Order;
import io.github.imusteadicam.sim.CameraModel;
import io.github.imusteadicam.sim.PanMotion;
import io.github.imusteadicam.sim.ShakeMotion;
import io.github.imusteadicam.sim.SimulatedRecording;
import io.github.imusteadicam.sim.SimulationPresets;
import io.github.imusteadicam.sim.StaticMotion;
import io.github.imusteadicam.sim.SyntheticDavis;
import java.beans.BeanInfo;
import java.beans.Introspector;
import java.beans.PropertyDescriptor;
import java.util.HashSet;
import java.util.Set;
import net.sf.jaer.Description;
import net.sf.jaer.DevelopmentStatus;
import net.sf.jaer.Help;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/** GUI properties: persistence, ranges, annotations; the gyro calibration buttons. */
class ImuSteadicamSettingsTest {
    static SteadicamTestChips.Davis240PrefsTestChip chip;

    @BeforeAll
    static void chip() {
        chip = new SteadicamTestChips.Davis240PrefsTestChip();
    }

    @AfterAll
    static void dropPrefs() {
        SteadicamTestChips.removePrefs(chip);
    }

    @Test
    void propertiesPersistAcrossFilterInstances() {
        ImuSteadicam f = SteadicamTestChips.freshFilter(chip);
        f.setTauPanTiltMs(250);
        f.setTauRollMs(750);
        f.setResetLimitDeg(45);
        f.setLensFocalLengthMm(12);
        f.setWarpModel(WarpModel.PAPER);
        f.setIntegration(IntegrationMethod.PER_AXIS);
        f.setImuTimeOffsetMs(1.9f);
        f.setAxisPreset(AxisPreset.DAVIS_RAW);
        f.setOffArrayPolicy(OutputMode.DROP);
        f.setLateEvents(LateEventPolicy.BUFFER);
        f.setBufferLimitMs(40);
        f.setCalibrationSamples(333);
        f.setMotionCalibrationSeconds(7.5f);
        ImuSteadicam g = new ImuSteadicam(chip);
        assertEquals(250, g.getTauPanTiltMs());
        assertEquals(750, g.getTauRollMs());
        assertEquals(45, g.getResetLimitDeg());
        assertEquals(12, g.getLensFocalLengthMm());
        assertEquals(WarpModel.PAPER, g.getWarpModel());
        assertEquals(IntegrationMethod.PER_AXIS, g.getIntegration());
        assertEquals(1.9f, g.getImuTimeOffsetMs());
        assertEquals(AxisPreset.DAVIS_RAW, g.getAxisPreset());
        assertEquals(OutputMode.DROP, g.getOffArrayPolicy());
        assertEquals(LateEventPolicy.BUFFER, g.getLateEvents());
        assertEquals(40, g.getBufferLimitMs());
        assertEquals(333, g.getCalibrationSamples());
        assertEquals(7.5f, g.getMotionCalibrationSeconds());
        assertEquals("12.0", g.getPrefs().get("ImuSteadicam.lensFocalLengthMm", null));
        assertEquals("PAPER", g.getPrefs().get("ImuSteadicam.warpModel", null));
    }

    @Test
    void outOfRangeValuesAreClampedAndTheChangeIsAnnounced() {
        ImuSteadicam f = SteadicamTestChips.freshFilter(chip);
        Set<String> fired = new HashSet<>();
        f.getSupport().addPropertyChangeListener(e -> fired.add(e.getPropertyName()));
        f.setLensFocalLengthMm(1e6f);
        assertEquals(200f, f.getLensFocalLengthMm());
        f.setResetLimitDeg(-3);
        assertEquals(1f, f.getResetLimitDeg());
        f.setCalibrationSamples(1);
        assertEquals(2, f.getCalibrationSamples());
        f.setMotionCalibrationSeconds(60);
        assertEquals(10f, f.getMotionCalibrationSeconds());
        f.setMotionCalibrationSeconds(Float.NaN);
        assertEquals(10f, f.getMotionCalibrationSeconds(), "not a number leaves it as it was");
        assertTrue(fired.containsAll(Set.of("lensFocalLengthMm", "resetLimitDeg", "calibrationSamples", "motionCalibrationSeconds")),
                fired.toString());
    }

    @Test
    void everyGuiPropertyHasAControlTypeATooltipAndAGroup() throws Exception {
        ImuSteadicam f = SteadicamTestChips.freshFilter(chip);
        BeanInfo info = Introspector.getBeanInfo(ImuSteadicam.class, net.sf.jaer.eventprocessing.EventFilter2D.class);
        Set<String> props = new HashSet<>();
        for (PropertyDescriptor p : info.getPropertyDescriptors()) {
            if (p.getReadMethod() == null || p.getWriteMethod() == null) {
                continue;
            }
            Class<?> t = p.getPropertyType();
            assertTrue(t == int.class || t == float.class || t == boolean.class || t == String.class || t.isEnum(),
                    p.getName() + " has a type jAER makes a control for: " + t);
            assertNotNull(f.getPropertyTooltip(p.getName()), "tooltip of " + p.getName());
            assertNotNull(f.getPropertyGroup(p.getName()), "group of " + p.getName());
            props.add(p.getName());
        }
        assertTrue(props.containsAll(Set.of("tauPanTiltMs", "tauRollMs", "resetLimitDeg", "lensFocalLengthMm", "warpModel",
                "integration", "imuTimeOffsetMs", "axisPreset", "offArrayPolicy", "lateEvents", "calibrationSamples")), props.toString());
        for (String button : new String[] {"calibrateGyro", "eraseCalibration", "resetTransform"}) {
            assertNotNull(ImuSteadicam.class.getMethod("do" + Character.toUpperCase(button.charAt(0)) + button.substring(1)));
            assertNotNull(f.getPropertyTooltip(button), button);
        }
        assertTrue(f.getPropertyTooltip("lateEvents").contains("latency"));
        assertNotNull(ImuSteadicam.class.getAnnotation(Description.class));
        assertNotNull(ImuSteadicam.class.getAnnotation(DevelopmentStatus.class));
        assertNotNull(ImuSteadicam.class.getAnnotation(Help.class));
    }

    static SimulatedRecording still(long durationUs) {
        CameraModel cam = CameraModel.davis240();
        return new SyntheticDavis(SimulationPresets.config(cam, 11, durationUs).withGyroBiasDegPerS(2.0, -1.0, 0.5),
                SimulationPresets.paperFig5Scene(cam), StaticMotion.INSTANCE).collect();
    }

    /** Ticks the filter with empty packets until the background verdict of Calibrate Gyro is in. */
    static void awaitVerdict(ImuSteadicam f) throws InterruptedException {
        long deadline = System.nanoTime() + 60_000_000_000L; // a bound on a hang, not a speed check
        while (f.calibrationText().startsWith("calibrating gyro") && System.nanoTime() < deadline) {
            Thread.sleep(20);
            f.filterPacket(new net.sf.jaer.event.EventPacket<>(net.sf.jaer.event.PolarityEvent.class));
        }
    }

    @Test
    void calibrationIsAcceptedWhenStillStoredAndKeptByTheNextFilter() throws Exception {
        ImuSteadicam f = SteadicamTestChips.freshFilter(chip);
        f.setCalibrationSamples(500);
        f.doCalibrateGyro();
        FilterRuns.runFilter(f, chip, new SimJaerPackets(still(800_000), 180, 10_000, 0), Order.IMU_FIRST, 1);
        awaitVerdict(f);
        GyroCalibration c = f.engine().stabilizer().lastCalibration();
        assertTrue(c.accepted(), c.message());
        float[] b = f.getGyroBiasDegPerS();
        assertEquals(2.0, b[0], 0.05);
        assertEquals(-1.0, b[1], 0.05);
        assertEquals(0.5, b[2], 0.05);
        assertEquals(c.message(), f.snapshot().lines()[1], "the annotation shows the result");
        ImuSteadicam g = new ImuSteadicam(chip);
        assertEquals(b[0], g.getGyroBiasDegPerS()[0]);
        g.filterPacket(new SimJaerPackets(still(20_000), 180, 10_000, 0).polarityPacket(0, chip));
        assertEquals(b[2], g.engine().stabilizer().biasDegPerS()[2], 1e-6, "the stored bias is used");
        g.doEraseCalibration();
        g.processImu(new net.sf.jaer.event.ImuPacket());
        assertEquals(0.0, g.engine().stabilizer().biasDegPerS()[0]);
        assertEquals(0f, new ImuSteadicam(chip).getGyroBiasDegPerS()[0]);
    }

    @Test
    void calibrationIsRefusedWhenTheCameraMoves() throws Exception {
        ImuSteadicam f = SteadicamTestChips.freshFilter(chip);
        f.setCalibrationSamples(200);
        f.doCalibrateGyro();
        CameraModel cam = CameraModel.davis240();
        SimulatedRecording shake = new SyntheticDavis(SimulationPresets.config(cam, 5, 300_000),
                SimulationPresets.paperFig5Scene(cam), ShakeMotion.paperFig5()).collect();
        FilterRuns.runFilter(f, chip, new SimJaerPackets(shake, 180, 10_000, 0), Order.IMU_FIRST, 1);
        awaitVerdict(f);
        GyroCalibration c = f.engine().stabilizer().lastCalibration();
        assertFalse(c.accepted());
        assertTrue(c.message().startsWith("calibration refused"), c.message());
        assertEquals(c.message(), f.snapshot().lines()[1]);
        assertEquals(0f, f.getGyroBiasDegPerS()[0]);
        assertEquals(0.0, f.engine().stabilizer().biasDegPerS()[0]);
    }

    /**
     * A slow smooth pan (3 deg/s, as translBoxes starts) looks still to the gyro alone (its spread is the
     * noise); the events show the turn, so Calibrate Gyro refuses it and keeps the bias in force.
     */
    @Test
    void aSlowSmoothPanIsRefusedByTheEventsAndTheBiasStays() throws Exception {
        ImuSteadicam f = SteadicamTestChips.freshFilter(chip);
        f.setCalibrationSamples(1000);
        f.doCalibrateGyro();
        CameraModel cam = CameraModel.davis240();
        SimulatedRecording pan = new SyntheticDavis(SimulationPresets.config(cam, 13, 1_200_000),
                SimulationPresets.paperFig5Scene(cam), PanMotion.constantRate(3)).collect();
        FilterRuns.runFilter(f, chip, new SimJaerPackets(pan, 180, 10_000, 0), Order.IMU_FIRST, 1);
        awaitVerdict(f);
        GyroCalibration c = f.engine().stabilizer().lastCalibration();
        assertFalse(c.accepted(), c.message());
        assertTrue(c.message().startsWith("calibration refused") && c.message().contains("events"), c.message());
        assertEquals(c.message(), f.snapshot().lines()[1], "the annotation shows the refusal with its reason");
        assertEquals(0f, f.getGyroBiasDegPerS()[1]);
        assertEquals(0.0, f.engine().stabilizer().biasDegPerS()[1]);
    }
}

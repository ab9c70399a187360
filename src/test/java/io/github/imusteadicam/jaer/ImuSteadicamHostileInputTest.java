package io.github.imusteadicam.jaer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import eu.seebetter.ini.chips.davis.imu.IMUSample;
import io.github.imusteadicam.core.kinematics.IntegrationMethod;
import io.github.imusteadicam.core.warp.OutputMode;
import io.github.imusteadicam.core.warp.WarpModel;
import java.beans.PropertyChangeEvent;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.logging.Handler;
import java.util.logging.Level;
import java.util.logging.LogRecord;
import java.util.logging.Logger;
import net.sf.jaer.chip.AEChip;
import net.sf.jaer.event.ApsDvsEvent;
import net.sf.jaer.event.ApsDvsEventPacket;
import net.sf.jaer.event.BasicEvent;
import net.sf.jaer.event.EventPacket;
import net.sf.jaer.event.ImuPacket;
import net.sf.jaer.event.OutputEventIterator;
import net.sf.jaer.event.PacketBundle;
import net.sf.jaer.event.PolarityEvent;
import net.sf.jaer.eventprocessing.FilterChain;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

/**
 * The filter never throws inside jAER's chain: fixed-seed random sessions of hostile packets, chip
 * changes, IMU scales, property values and button presses, through a FilterChain as jAER drives it.
 */
class ImuSteadicamHostileInputTest {
    private static final float[] BAD_FLOATS = {Float.NaN, Float.POSITIVE_INFINITY, Float.NEGATIVE_INFINITY, 0f, -1f,
            -1e30f, 1e30f, Float.MIN_VALUE, Float.MAX_VALUE};
    private static final int[][] SIZES = {{0, 0}, {0, 180}, {240, 0}, {1, 1}, {240, 180}, {346, 260}, {2, 3000}, {-5, -5}};

    /** A DAVIS240-like chip whose size, pixel pitch and a thrown exception the test controls. */
    public static class HostileTestChip extends SteadicamTestChips.Davis240TestChip {
        volatile RuntimeException throwOnPitch;

        @Override
        public float getPixelWidthUm() {
            RuntimeException e = throwOnPitch;
            if (e != null) {
                throw e;
            }
            return super.getPixelWidthUm();
        }
    }

    private HostileTestChip chip;
    private float savedGyroScale;
    /** Reused like jAER's extractor reuses its packets (a new EventPacket preallocates 65,536 events). */
    private final EventPacket<PolarityEvent> polarity = new EventPacket<>(PolarityEvent.class);
    private final EventPacket<PolarityEvent> empty = new EventPacket<>(PolarityEvent.class);
    private final ApsDvsEventPacket<ApsDvsEvent> legacy = new ApsDvsEventPacket<>(ApsDvsEvent.class);

    @BeforeEach
    void setUp() {
        chip = new HostileTestChip();
        savedGyroScale = IMUSample.getGyroSensitivityScaleFactorDegPerSecPerLsb();
    }

    @AfterEach
    void tearDown() {
        IMUSample.setGyroSensitivityScaleFactorDegPerSecPerLsb(savedGyroScale);
        SteadicamTestChips.removePrefs(chip);
    }

    /** What came out of the filter that should not have: exceptions, or the chain disabling it. */
    private final List<String> escapes = new ArrayList<>();
    private long internalFaults;
    private String firstFault;

    @Test
    void aThousandHostileSessionsThrowNothingOutOfTheFilter() {
        Logger jaerLog = Logger.getLogger("net.sf.jaer");
        Level level = jaerLog.getLevel();
        jaerLog.setLevel(Level.OFF); // thousands of state changes; what matters is asserted below
        try {
            runSessions();
        } finally {
            jaerLog.setLevel(level);
        }
    }

    private void runSessions() {
        Random rnd = new Random(20261217);
        int trials = 1000;
        long packets = 0;
        ImuSteadicam f = null;
        FilterChain chain = null;
        for (int trial = 0; trial < trials; trial++) {
            if (trial % 20 == 0) {
                if (f != null) {
                    internalFaults += f.faultCount();
                    if (f.faultCount() > 0 && firstFault == null) {
                        firstFault = "trials " + (trial - 20) + "-" + (trial - 1) + ": " + f.getStatus();
                    }
                }
                IMUSample.setGyroSensitivityScaleFactorDegPerSecPerLsb(savedGyroScale);
                chip.setSizeX(240);
                chip.setSizeY(180);
                chip.setPixelWidthUm(18.5f);
                chip.setPixelHeightUm(18.5f);
                f = SteadicamTestChips.freshFilter(chip);
                chain = new FilterChain(chip);
                chain.add(f);
                f.setFilterEnabled(true);
            }
            Session s = new Session(rnd, f, chain);
            int steps = 4 + rnd.nextInt(12);
            for (int k = 0; k < steps; k++) {
                packets += s.step(trial, k);
            }
        }
        internalFaults += f.faultCount();
        if (f.faultCount() > 0 && firstFault == null) {
            firstFault = "the last trials: " + f.getStatus();
        }
        assertTrue(escapes.isEmpty(), escapes.size() + " exceptions out of the filter in " + trials + " sessions ("
                + packets + " packets); first: " + (escapes.isEmpty() ? "" : escapes.get(0)));
        assertEquals(0, internalFaults, "the guard caught errors that the filter should have handled itself; first in " + firstFault);
        assertTrue(packets > 8_000, "the sessions sent " + packets + " packets");
    }

    private final class Session {
        final Random rnd;
        final ImuSteadicam f;
        final FilterChain chain;
        int clockUs;

        Session(Random rnd, ImuSteadicam f, FilterChain chain) {
            this.rnd = rnd;
            this.f = f;
            this.chain = chain;
            clockUs = switch (rnd.nextInt(4)) {
                case 0 -> Integer.MAX_VALUE - rnd.nextInt(200_000); // wraps within the session
                case 1 -> Integer.MIN_VALUE + rnd.nextInt(1000);
                default -> rnd.nextInt(1 << 30);
            };
        }

        /** One random action; returns the number of packets it sent. */
        int step(int trial, int k) {
            int action = rnd.nextInt(20);
            try {
                int sent = act(action);
                if (!f.isFilterEnabled()) {
                    escapes.add("trial " + trial + " step " + k + " action " + action + ": the chain disabled the filter");
                    f.setFilterEnabled(true);
                }
                return sent;
            } catch (Throwable e) {
                StringWriter w = new StringWriter();
                e.printStackTrace(new PrintWriter(w));
                escapes.add("trial " + trial + " step " + k + " action " + action + ": " + w);
                return 0;
            }
        }

        int act(int action) {
            switch (action) {
                case 0, 1, 2, 3, 4, 5 -> { // typed: IMU and events in one bundle, in either order
                    PacketBundle b = new PacketBundle();
                    boolean imuFirst = rnd.nextBoolean();
                    ImuPacket imu = imuPacket();
                    if (imuFirst) {
                        b.addAllowEmpty(imu);
                    }
                    b.addAllowEmpty(polarityPacket());
                    if (!imuFirst) {
                        b.addAllowEmpty(imu);
                    }
                    PacketBundle out = chain.filterBundle(b);
                    check(out != null, "filterBundle returned null");
                    return 2;
                }
                case 6 -> { // IMU only
                    PacketBundle b = new PacketBundle();
                    b.addAllowEmpty(imuPacket());
                    chain.filterBundle(b);
                    return 1;
                }
                case 7, 8, 9 -> { // legacy mixed packet
                    ApsDvsEventPacket<ApsDvsEvent> p = legacyPacket();
                    check(chain.filterPacket(p) != null, "legacy filterPacket returned null");
                    return 1;
                }
                case 10 -> { // empty packets, straight to the filter's entry points
                    empty.outputIterator();
                    check(f.filterPacket(empty) != null, "an empty packet gave null");
                    f.filterPacket(null);
                    f.processImu(new ImuPacket());
                    f.processImu(null);
                    return 4;
                }
                case 11 -> { // the chip is resized (jAER does this when another chip class is chosen)
                    int[] sz = SIZES[rnd.nextInt(SIZES.length)];
                    chip.setSizeX(sz[0]);
                    chip.setSizeY(sz[1]);
                }
                case 12 -> IMUSample.setGyroSensitivityScaleFactorDegPerSecPerLsb(rnd.nextInt(3) == 0 ? savedGyroScale
                        : BAD_FLOATS[rnd.nextInt(BAD_FLOATS.length)]);
                case 13 -> { // hostile pixel pitch
                    float v = rnd.nextInt(3) == 0 ? 18.5f : BAD_FLOATS[rnd.nextInt(BAD_FLOATS.length)];
                    chip.setPixelWidthUm(v);
                    chip.setPixelHeightUm(rnd.nextBoolean() ? v : 18.5f);
                }
                case 14, 15 -> hostileProperty();
                case 16 -> {
                    switch (rnd.nextInt(6)) {
                        case 0 -> f.resetFilter();
                        case 1 -> f.propertyChange(new PropertyChangeEvent(this, "rewound", null, null));
                        case 2 -> f.propertyChange(new PropertyChangeEvent(this, rnd.nextBoolean() ? "fileopen" : "timestampsReset", null, null));
                        case 3 -> f.doResetTransform();
                        case 4 -> f.doEraseCalibration();
                        default -> f.propertyChange(null);
                    }
                }
                case 17, 18 -> { // calibrate in the middle of a run, often with very few samples
                    f.setCalibrationSamples(rnd.nextBoolean() ? 2 + rnd.nextInt(5) : rnd.nextInt());
                    f.doCalibrateGyro();
                }
                default -> {
                    f.annotate(null);
                    check(f.getStatus() != null, "no status");
                    f.snapshot();
                }
            }
            return 0;
        }

        private void check(boolean ok, String what) {
            if (!ok) {
                throw new AssertionError(what);
            }
        }

        private void hostileProperty() {
            float v = BAD_FLOATS[rnd.nextInt(BAD_FLOATS.length)];
            switch (rnd.nextInt(12)) {
                case 0 -> f.setTauPanTiltMs(v);
                case 1 -> f.setTauRollMs(v);
                case 2 -> f.setResetLimitDeg(v);
                case 3 -> f.setLensFocalLengthMm(v);
                case 4 -> f.setImuTimeOffsetMs(v);
                case 5 -> f.setBufferLimitMs(v);
                case 6 -> f.setCalibrationSamples(rnd.nextBoolean() ? Integer.MIN_VALUE : Integer.MAX_VALUE);
                case 7 -> f.setWarpModel(rnd.nextBoolean() ? null : WarpModel.values()[rnd.nextInt(WarpModel.values().length)]);
                case 8 -> f.setIntegration(rnd.nextBoolean() ? null
                        : IntegrationMethod.values()[rnd.nextInt(IntegrationMethod.values().length)]);
                case 9 -> f.setOffArrayPolicy(rnd.nextBoolean() ? null
                        : OutputMode.values()[rnd.nextInt(OutputMode.values().length)]);
                case 10 -> f.setLateEvents(rnd.nextBoolean() ? null
                        : LateEventPolicy.values()[rnd.nextInt(LateEventPolicy.values().length)]);
                default -> f.setAxisPreset(rnd.nextBoolean() ? null : AxisPreset.values()[rnd.nextInt(AxisPreset.values().length)]);
            }
        }

        /** The next timestamp: forward, backwards, constant, a huge gap, or across the 32-bit wrap. */
        private int nextUs() {
            int r = rnd.nextInt(100);
            if (r < 70) {
                clockUs += rnd.nextInt(200);
            } else if (r < 78) {
                clockUs -= rnd.nextInt(r < 74 ? 50 : 2_000_000);
            } else if (r < 88) {
                // constant
            } else if (r < 94) {
                clockUs += 100_000_000 + rnd.nextInt(1 << 30); // huge gap (wraps when near the top)
            } else {
                clockUs = rnd.nextInt();
            }
            return clockUs;
        }

        private short coord(int size) {
            int r = rnd.nextInt(20);
            if (r == 0) {
                return (short) rnd.nextInt(1 << 16);
            }
            if (r == 1) {
                return (short) (size + rnd.nextInt(100));
            }
            return (short) rnd.nextInt(Math.max(1, size));
        }

        private ImuPacket imuPacket() {
            ImuPacket p = new ImuPacket();
            int n = rnd.nextInt(4) == 0 ? 0 : 1 + rnd.nextInt(12);
            short[] raw = new short[IMUSample.SIZE_EVENTS];
            for (int i = 0; i < n; i++) {
                for (int a = 0; a < raw.length; a++) {
                    raw[a] = rnd.nextInt(4) == 0 ? (short) rnd.nextInt(1 << 16) : (short) rnd.nextInt(200);
                }
                p.nextOutput().copyFrom(new IMUSample(nextUs(), raw));
            }
            return p;
        }

        private void fill(BasicEvent e) {
            e.timestamp = nextUs();
            e.x = coord(chip.getSizeX());
            e.y = coord(chip.getSizeY());
            if (e instanceof PolarityEvent pe) {
                pe.setPolarity(rnd.nextBoolean() ? PolarityEvent.Polarity.On : PolarityEvent.Polarity.Off);
            }
            e.address = rnd.nextInt();
            if (rnd.nextInt(30) == 0) {
                e.setFilteredOut(true);
            }
        }

        private EventPacket<PolarityEvent> polarityPacket() {
            EventPacket<PolarityEvent> p = polarity;
            OutputEventIterator<PolarityEvent> it = p.outputIterator();
            int n = rnd.nextInt(5) == 0 ? 0 : rnd.nextInt(150);
            for (int i = 0; i < n; i++) {
                fill(it.nextOutput());
            }
            return p;
        }

        private ApsDvsEventPacket<ApsDvsEvent> legacyPacket() {
            ApsDvsEventPacket<ApsDvsEvent> p = legacy;
            OutputEventIterator<ApsDvsEvent> it = p.outputIterator();
            int n = rnd.nextInt(5) == 0 ? 0 : rnd.nextInt(150);
            short[] raw = new short[IMUSample.SIZE_EVENTS];
            for (int i = 0; i < n; i++) {
                ApsDvsEvent e = it.nextOutput();
                if (rnd.nextInt(15) == 0) {
                    for (int a = 0; a < raw.length; a++) {
                        raw[a] = (short) rnd.nextInt(1 << 16);
                    }
                    IMUSample smp = new IMUSample(nextUs(), raw);
                    e.setImuSample(rnd.nextInt(10) == 0 ? null : smp);
                    e.timestamp = smp.getTimestampUs();
                } else {
                    e.setDvsType();
                    fill(e);
                }
            }
            return p;
        }
    }

    @Test
    void calibrationEndingOnNanGyroReadingsIsRefusedAndTheFilterKeepsRunning() {
        ImuSteadicam f = SteadicamTestChips.freshFilter(chip);
        FilterChain chain = new FilterChain(chip);
        chain.add(f);
        f.setFilterEnabled(true);
        f.setCalibrationSamples(2);
        IMUSample.setGyroSensitivityScaleFactorDegPerSecPerLsb(Float.NaN);
        f.doCalibrateGyro();
        short[] raw = {0, 0, 4096, 0, 10, -10, 5};
        for (int i = 0; i < 5; i++) {
            PacketBundle b = new PacketBundle();
            ImuPacket imu = new ImuPacket();
            imu.nextOutput().copyFrom(new IMUSample(1000 * (i + 1), raw));
            b.add(imu);
            chain.filterBundle(b); // threw IllegalArgumentException "gyro bias must be finite"; the chain disabled the filter
            assertTrue(f.isFilterEnabled(), "the chain disabled the filter after packet " + i);
        }
        assertEquals(0, f.faultCount(), f.getStatus());
        // the IMU sanity policy skips the non-finite samples before the calibration sees them, and says so
        String calibrationLine = f.snapshot().lines()[1];
        assertTrue(calibrationLine.contains("5 unusable gyro samples skipped"), calibrationLine);
        assertEquals(0f, f.getGyroBiasDegPerS()[0], "the stored bias is untouched");
    }

    @Test
    void anUnexpectedExceptionPassesThePacketUnchangedIsCountedShownAndLoggedOnce() {
        ImuSteadicam f = SteadicamTestChips.freshFilter(chip);
        FilterChain chain = new FilterChain(chip);
        chain.add(f);
        f.setFilterEnabled(true);
        List<LogRecord> warnings = new ArrayList<>();
        Handler h = new Handler() {
            @Override
            public void publish(LogRecord r) {
                if (r.getLevel().intValue() >= Level.WARNING.intValue() && r.getMessage().contains("ImuSteadicam: unexpected")) {
                    warnings.add(r);
                }
            }

            @Override
            public void flush() {
            }

            @Override
            public void close() {
            }
        };
        Logger log = Logger.getLogger("net.sf.jaer");
        log.addHandler(h);
        try {
            chip.throwOnPitch = new IllegalStateException("pitch unavailable");
            for (int i = 0; i < 3; i++) {
                EventPacket<PolarityEvent> p = new EventPacket<>(PolarityEvent.class);
                PolarityEvent e = p.outputIterator().nextOutput();
                e.timestamp = 100 * i;
                e.x = 17;
                e.y = 23;
                e.address = 4242;
                EventPacket<? extends BasicEvent> out = chain.filterPacket(p);
                assertSame(p, out);
                assertEquals(1, out.getSize());
                assertEquals(17, out.getEvent(0).x);
                assertEquals(23, out.getEvent(0).y);
                assertEquals(4242, out.getEvent(0).address);
                assertFalse(out.getEvent(0).isFilteredOut());
            }
            assertTrue(f.isFilterEnabled());
            assertEquals(3, f.faultCount());
            assertEquals(1, warnings.size(), "logged once");
            assertTrue(warnings.get(0).getThrown() instanceof IllegalStateException, "with its cause");
            assertTrue(f.getStatus().contains("3 internal errors"), f.getStatus());
            assertTrue(f.getStatus().contains("pitch unavailable"), f.getStatus());
            chip.throwOnPitch = null;
            EventPacket<PolarityEvent> p = new EventPacket<>(PolarityEvent.class);
            p.outputIterator().nextOutput().timestamp = 1000;
            chain.filterPacket(p);
            assertEquals(3, f.faultCount(), "works again once the cause is gone");
            assertTrue(f.engine() != null);
        } finally {
            log.removeHandler(h);
        }
    }
}

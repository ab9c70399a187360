package io.github.imusteadicam.jaer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.jogamp.opengl.GLAutoDrawable;
import eu.seebetter.ini.chips.davis.imu.IMUSample;
import java.beans.PropertyChangeEvent;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import java.util.prefs.BackingStoreException;
import net.sf.jaer.Description;
import net.sf.jaer.DevelopmentStatus;
import net.sf.jaer.chip.AEChip;
import net.sf.jaer.chip.TypedEventExtractor;
import net.sf.jaer.event.ApsDvsEvent;
import net.sf.jaer.event.ApsDvsEventPacket;
import net.sf.jaer.event.BasicEvent;
import net.sf.jaer.event.EventPacket;
import net.sf.jaer.event.ImuPacket;
import net.sf.jaer.event.OutputEventIterator;
import net.sf.jaer.event.PacketBundle;
import net.sf.jaer.event.PacketType;
import net.sf.jaer.event.PolarityEvent;
import net.sf.jaer.event.TypedDataPacket;
import net.sf.jaer.eventprocessing.EventFilter2D;
import net.sf.jaer.eventprocessing.FilterChain;
import net.sf.jaer.graphics.FrameAnnotater;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The jAER 3.3 behaviour our filter relies on. Runs in the default build against the stand-in
 * (src/jaer-api/java) and, with -Djaer.home=DIR, unchanged against the real jAER (there a real AEChip is built,
 * which needs an X display; the profile provides Xvfb). Keeping both green keeps the stand-in honest.
 */
class JaerApiContractTest {

    /** Own chip class so that the preferences live in their own node, /jaer/chips/ContractTestChip. */
    public static class ContractTestChip extends AEChip {
        public ContractTestChip() {
            setSizeX(240);
            setSizeY(180);
            setNumCellTypes(2);
            setPixelWidthUm(18.5f);
            setPixelHeightUm(18.5f);
        }
    }

    @Description("records what jAER hands it")
    @DevelopmentStatus(DevelopmentStatus.Status.Experimental)
    public static class ProbeFilter extends EventFilter2D {
        final List<String> calls = new ArrayList<>();
        final List<int[]> imu = new ArrayList<>(); // copies: {ts, rawTiltTimes1000}
        int polarityEvents;
        int legacyImu;
        int legacyDvs;
        float gain = getFloat("gain", 1.5f);

        public ProbeFilter(AEChip chip) {
            super(chip);
            setPropertyTooltip("Grp", "gain", "the gain");
        }

        @Override
        public boolean accepts(PacketType type) {
            return type == PacketType.POLARITY || (type != null && type.isImu());
        }

        @Override
        public ImuPacket processImu(ImuPacket in) {
            calls.add("imu");
            for (int i = 0; i < in.getSize(); i++) {
                IMUSample s = in.get(i);
                imu.add(new int[]{s.getTimestampUs(), Math.round(s.getGyroTiltX() * 1000)});
            }
            return in;
        }

        @Override
        public EventPacket<? extends BasicEvent> processPolarity(EventPacket<? extends BasicEvent> in) {
            calls.add("polarity");
            return super.processPolarity(in);
        }

        @Override
        public EventPacket<? extends BasicEvent> filterPacket(EventPacket<? extends BasicEvent> in) {
            if (in instanceof ApsDvsEventPacket) {
                Iterator<?> it = ((ApsDvsEventPacket<?>) in).fullIterator();
                while (it.hasNext()) {
                    ApsDvsEvent e = (ApsDvsEvent) it.next();
                    if (e.isImuSample()) {
                        legacyImu++;
                    } else if (e.isDVSEvent()) {
                        legacyDvs++;
                    }
                }
                return in;
            }
            for (BasicEvent e : in) {
                polarityEvents++;
                if (e.x == 0) {
                    e.setFilteredOut(true);
                }
            }
            return in;
        }

        @Override
        public void resetFilter() {
        }

        @Override
        public void initFilter() {
        }
    }

    /** Keeps the defaults of EventFilter2D.accepts (no IMU). */
    public static class DefaultAcceptsFilter extends ProbeFilter {
        public DefaultAcceptsFilter(AEChip chip) {
            super(chip);
        }

        @Override
        public boolean accepts(PacketType type) {
            return type == PacketType.POLARITY || type == PacketType.EAR || type == PacketType.SPIKE
                    || type == PacketType.POINT2D || type == PacketType.SPECIAL;
        }
    }

    public static class ThrowingFilter extends ProbeFilter {
        public ThrowingFilter(AEChip chip) {
            super(chip);
        }

        @Override
        public EventPacket<? extends BasicEvent> processPolarity(EventPacket<? extends BasicEvent> in) {
            throw new IllegalStateException("boom (expected by the test)");
        }
    }

    static ContractTestChip chip;

    @BeforeAll
    static void makeChip() {
        chip = new ContractTestChip();
    }

    @AfterAll
    static void dropPrefs() throws BackingStoreException {
        if (chip != null) {
            chip.getPrefs().removeNode();
        }
    }

    static ImuPacket imuPacket(int t0, int n) {
        ImuPacket p = new ImuPacket();
        for (int i = 0; i < n; i++) {
            // raw words: ax, ay, az, temp, gx, gy, gz
            p.appendCopy(new IMUSample(t0 + 1000 * i, new short[]{10, -4096, 20, -1800, (short) (-100 - i), 50, 7}));
        }
        return p;
    }

    static EventPacket<PolarityEvent> polarityPacket(int t0, int n) {
        EventPacket<PolarityEvent> p = new EventPacket<>(PolarityEvent.class);
        OutputEventIterator<PolarityEvent> it = p.outputIterator();
        for (int i = 0; i < n; i++) {
            PolarityEvent e = it.nextOutput();
            e.timestamp = t0 + 10 * i;
            e.x = (short) (i % 240);
            e.y = (short) (i % 180);
            e.setPolarity(i % 2 == 0 ? PolarityEvent.Polarity.On : PolarityEvent.Polarity.Off);
        }
        return p;
    }

    @Test
    void chipGeometryAndPrefsNode() {
        assertEquals(240, chip.getSizeX());
        assertEquals(180, chip.getSizeY());
        assertEquals(18.5f, chip.getPixelWidthUm());
        assertEquals(18.5f, chip.getPixelHeightUm());
        assertEquals("/jaer/chips/ContractTestChip", chip.getPrefs().absolutePath());
        assertNotNull(chip.getFilterChain());
    }

    @Test
    void preferencesTooltipsAndSupport() {
        ProbeFilter f = new ProbeFilter(chip);
        assertEquals(chip.getPrefs().absolutePath() + "/ProbeFilter", f.getPrefs().absolutePath());
        assertEquals(1.5f, f.gain);
        f.putFloat("gain", 2.5f);
        assertEquals("2.5", f.getPrefs().get("ProbeFilter.gain", null));
        assertEquals(2.5f, new ProbeFilter(chip).gain);
        assertTrue(f.restoreDefaultPreferences().containsKey("gain"));
        assertNull(f.getPrefs().get("ProbeFilter.gain", null));

        assertEquals("the gain", f.getPropertyTooltip("GAIN"));
        assertEquals("Grp", f.getPropertyGroup("gain"));
        assertEquals("records what jAER hands it", f.getDescription());

        List<PropertyChangeEvent> seen = new ArrayList<>();
        f.getSupport().addPropertyChangeListener(seen::add);
        f.getSupport().firePropertyChange("gain", 1f, 2f);
        assertFalse(f.isFilterEnabled(), "filters start disabled");
        assertFalse(f.isAnnotationEnabled(), "only a FrameAnnotater can be annotation-enabled");
        f.setFilterEnabled(true);
        assertEquals("true", f.getPrefs().get("ProbeFilter.filterEnabled", null));
        assertEquals(List.of("gain", "filterEnabled"), seen.stream().map(PropertyChangeEvent::getPropertyName).toList());
        assertSame(f, seen.get(0).getSource());
    }

    public static class AnnotatingProbe extends ProbeFilter implements FrameAnnotater {
        public AnnotatingProbe(AEChip chip) {
            super(chip);
        }

        @Override
        public void annotate(GLAutoDrawable drawable) {
        }
    }

    @Test
    void annotationEnabledNeedsAnEnabledFrameAnnotater() {
        AnnotatingProbe a = new AnnotatingProbe(chip);
        assertFalse(a.isAnnotationEnabled(), "disabled filter");
        a.setFilterEnabled(true);
        assertTrue(a.isAnnotationEnabled(), "the flag starts true");
        a.setAnnotationEnabled(false);
        assertFalse(a.isAnnotationEnabled());
    }

    @Test
    void bundleDispatchImuAndPolarity() {
        FilterChain chain = new FilterChain(chip);
        ProbeFilter probe = new ProbeFilter(chip);
        DefaultAcceptsFilter plain = new DefaultAcceptsFilter(chip);
        chain.add(probe);
        chain.add(plain);
        probe.setFilterEnabled(true);
        plain.setFilterEnabled(true);

        PacketBundle bundle = new PacketBundle();
        bundle.add(imuPacket(1000, 3));
        bundle.add(polarityPacket(1000, 50));
        bundle.add(new ImuPacket()); // empty: dropped by add()
        assertEquals(2, bundle.getNumPackets());
        bundle.addAllowEmpty(new ImuPacket());
        assertEquals(3, bundle.getNumPackets());

        PacketBundle out = chain.filterBundle(bundle);
        assertNotSame(bundle, out);
        assertEquals(3, out.getNumPackets());
        assertEquals(List.of("imu", "polarity", "imu"), probe.calls);
        assertEquals(List.of("polarity"), plain.calls, "default accepts() must not see IMU");
        assertEquals(3, probe.imu.size());
        assertEquals(1000, probe.imu.get(0)[0]);
        assertEquals(Math.round(100 * IMUSample.getGyroSensitivityScaleFactorDegPerSecPerLsb() * 1000), probe.imu.get(0)[1],
                "tilt = -raw gx * scale");
        assertEquals(50, probe.polarityEvents);
        // probe flagged the x==0 event, so the next filter saw one fewer
        assertEquals(49, plain.polarityEvents);
        EventPacket<?> pol = out.getFirstPolarityPacket();
        assertEquals(50, pol.getSize());
        int n = 0;
        for (Object o : pol) {
            n++;
        }
        assertEquals(49, n);
        assertEquals(49, pol.getSizeNotFilteredOut());
        assertEquals(1000, out.getFirstTimestampUs());
    }

    @Test
    void disabledFilterSeesNothingAndThrowingFilterIsDisabled() {
        FilterChain chain = new FilterChain(chip);
        ThrowingFilter bad = new ThrowingFilter(chip);
        ProbeFilter off = new ProbeFilter(chip);
        chain.add(bad);
        chain.add(off);
        bad.setFilterEnabled(true);
        PacketBundle b = new PacketBundle();
        b.add(polarityPacket(0, 5));
        chain.filterBundle(b);
        assertFalse(bad.isFilterEnabled());
        assertTrue(off.calls.isEmpty());
    }

    @Test
    void legacyApsDvsPathCarriesImuSamples() {
        ApsDvsEventPacket<ApsDvsEvent> p = new ApsDvsEventPacket<>(ApsDvsEvent.class);
        OutputEventIterator<ApsDvsEvent> it = p.outputIterator();
        IMUSample s = new IMUSample(5, new short[]{0, 0, 0, 0, 1, 2, 3});
        it.nextOutput().setImuSample(s);
        for (int i = 0; i < 4; i++) {
            ApsDvsEvent e = it.nextOutput();
            e.setDvsType();
            e.timestamp = 10 + i;
        }
        ApsDvsEvent aps = it.nextOutput();
        aps.setReadoutType(ApsDvsEvent.ReadoutType.SignalRead);
        assertEquals(6, p.getSize());
        int dvsOnly = 0;
        for (ApsDvsEvent e : p) {
            assertTrue(e.isDVSEvent());
            dvsOnly++;
        }
        assertEquals(4, dvsOnly);
        assertSame(s, p.getEvent(0).getImuSample());

        FilterChain chain = new FilterChain(chip);
        ProbeFilter probe = new ProbeFilter(chip);
        chain.add(probe);
        probe.setFilterEnabled(true);
        chain.filterPacket(p);
        assertEquals(1, probe.legacyImu);
        assertEquals(4, probe.legacyDvs);
    }

    @Test
    void packetsAndSamples() {
        EventPacket<PolarityEvent> p = polarityPacket(0, 10);
        assertEquals(PacketType.POLARITY, p.getPacketType());
        assertEquals(65536, p.DEFAULT_INITIAL_CAPACITY);
        p.outputIterator();
        assertEquals(0, p.getSize(), "outputIterator() resets the size");
        ApsDvsEventPacket<ApsDvsEvent> a = new ApsDvsEventPacket<>(ApsDvsEvent.class);
        assertEquals(ApsDvsEventPacket.class, a.constructNewPacket().getClass());

        ImuPacket imu = imuPacket(0, 70); // grows past DEFAULT_CAPACITY
        assertEquals(70, imu.getSize());
        assertEquals(PacketType.IMU6, imu.getPacketType());
        assertTrue(imu.getPacketType().isImu());
        assertThrows(IndexOutOfBoundsException.class, () -> imu.get(70));
        assertThrows(IllegalArgumentException.class, () -> imu.setPacketType(PacketType.POLARITY));
        assertTrue(((TypedDataPacket) imu).getLastTimestampUs() == 69000);

        float g = IMUSample.getGyroSensitivityScaleFactorDegPerSecPerLsb();
        IMUSample s = new IMUSample(42, new short[]{100, 200, 300, 340, 10, 20, 30});
        assertEquals(-100 * IMUSample.getAccelSensitivityScaleFactorGPerLsb(), s.getAccelX(), 1e-6);
        assertEquals(-10 * g, s.getGyroTiltX(), 1e-6);
        assertEquals(20 * g, s.getGyroYawY(), 1e-6);
        assertEquals(-30 * g, s.getGyroRollZ(), 1e-6);
        assertEquals(36f, s.getTemperature(), 1e-4);
        ImuPacket q = new ImuPacket();
        q.nextOutput().setFromPhysicalUnits(7, 0f, 1f, 0f, 5 * g, -3 * g, 2 * g, 25f);
        IMUSample r = q.get(0);
        assertEquals(7, r.getTimestampUs());
        assertEquals(5 * g, r.getGyroTiltX(), 1e-6);
        assertEquals(-3 * g, r.getGyroYawY(), 1e-6);
        assertEquals(2 * g, r.getGyroRollZ(), 1e-6);
    }

    @Test
    void addressFromCellWithTypedEventExtractor() {
        TypedEventExtractor<PolarityEvent> ex = new TypedEventExtractor<PolarityEvent>(chip) {
        };
        ex.setXshift((byte) 12);
        ex.setYshift((byte) 22);
        chip.setEventExtractor(ex);
        assertEquals((20 << 22) | (10 << 12) | 1, chip.getEventExtractor().getAddressFromCell(10, 20, 1));
    }
}

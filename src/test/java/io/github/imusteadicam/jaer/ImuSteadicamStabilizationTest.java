package io.github.imusteadicam.jaer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.imusteadicam.core.Stabilizer;
import io.github.imusteadicam.core.StabilizerConfig;
import io.github.imusteadicam.core.StabilizerStats;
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
import net.sf.jaer.event.ImuPacket;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The filter on the simulated Fig. 5 shake (the cross at 50 cm, about 200 deg/s), through a FilterChain:
 * event by event the same as the core run directly on the same (quantized) data; the same on the
 * typed path in both packet orders and on the legacy path; robust to repeated, wrapped and reset
 * timestamps and to IMU gaps.
 */
class ImuSteadicamStabilizationTest {
    static final long DURATION_US = 300_000;
    static final long SLICE_US = 10_000;
    static SteadicamTestChips.Davis240TestChip chip;
    static SimulatedRecording rec;
    static SimJaerPackets packets;

    @BeforeAll
    static void setUp() {
        chip = new SteadicamTestChips.Davis240TestChip();
        CameraModel cam = CameraModel.paperDavis240(); // the paper's Fig. 5 camera; the filter is set to 6 mm
        rec = new SyntheticDavis(SimulationPresets.config(cam, 7, DURATION_US).withGyroBiasDegPerS(0, 0, 0),
                SimulationPresets.paperFig5Scene(cam), ShakeMotion.paperFig5()).collect();
        packets = new SimJaerPackets(rec, 180, SLICE_US, 0);
    }

    @AfterAll
    static void tearDown() {
        SteadicamTestChips.removePrefs(chip);
    }

    /** Ground-truth settings: no high-pass, no reset, the sim's 6 mm lens. */
    static ImuSteadicam exactFilter(LateEventPolicy late) {
        ImuSteadicam f = SteadicamTestChips.freshFilter(chip);
        f.setTauPanTiltMs(0);
        f.setTauRollMs(0);
        f.setResetLimitDeg(1000);
        f.setLensFocalLengthMm(6);
        f.setLateEvents(late);
        return f;
    }

    static StabilizerConfig exactConfig() {
        SteadicamSettings s = new SteadicamSettings().withTauPanTiltMs(0).withTauRollMs(0).withResetLimitDeg(1000)
                .withLensFocalLengthMm(6);
        return s.toConfig(s.camera(240, 180, 18.5, 18.5), new double[3]);
    }

    /** Mean distance (px) of the visible output events from their ground truth; events in input order. */
    static double meanResidualPx(List<Out> all) {
        assertEquals(rec.size(), all.size(), "FLAG keeps every event in place");
        double sum = 0;
        int n = 0;
        for (int i = 0; i < all.size(); i++) {
            Out o = all.get(i);
            if (o.flagged()) {
                continue;
            }
            double dx = o.xPx() - rec.truthXPx[i];
            double dy = (179 - o.yPx()) - rec.truthYPx[i];
            sum += Math.sqrt(dx * dx + dy * dy);
            n++;
        }
        return sum / n;
    }

    /** As {@link #meanResidualPx} for an output that is a prefix of the input (BUFFER holds the tail). */
    static double meanResidualPxOfPrefix(List<Out> out) {
        double sum = 0;
        int n = 0;
        for (int i = 0; i < out.size(); i++) {
            Out o = out.get(i);
            if (!o.flagged()) {
                double dx = o.xPx() - rec.truthXPx[i];
                double dy = (179 - o.yPx()) - rec.truthYPx[i];
                sum += Math.sqrt(dx * dx + dy * dy);
                n++;
            }
        }
        return sum / n;
    }

    static double meanRawResidualPx() {
        double sum = 0;
        for (int i = 0; i < rec.size(); i++) {
            double dx = rec.events.xPx[i] - rec.truthXPx[i];
            double dy = rec.events.yPx[i] - rec.truthYPx[i];
            sum += Math.sqrt(dx * dx + dy * dy);
        }
        return sum / rec.size();
    }

    @Test
    void filterEqualsCoreEventByEventOnFig5() {
        ImuSteadicam f = exactFilter(LateEventPolicy.EXTRAPOLATE);
        Result typed = FilterRuns.runFilter(f, chip, packets, Order.IMU_FIRST, 1);
        Stabilizer[] core = new Stabilizer[1];
        List<Out> direct = FilterRuns.runCore(exactConfig(), chip, packets, core);
        assertEquals(direct.size(), typed.events.size());
        for (int i = 0; i < direct.size(); i++) {
            assertEquals(direct.get(i), typed.events.get(i), "event " + i);
        }
        double filterPx = meanResidualPx(typed.events);
        double corePx = meanResidualPx(direct);
        double rawPx = meanRawResidualPx();
        System.out.printf(Locale.ROOT, "Fig. 5 shake %d events: residual raw %.3f px, core %.3f px, filter %.3f px; filter %s%n",
                rec.size(), rawPx, corePx, filterPx, f.getStatus());
        assertEquals(corePx, filterPx, 0.0);
        assertTrue(filterPx < 1.0 && rawPx > 5 * filterPx, "stabilization works: " + filterPx + " vs raw " + rawPx);
        StabilizerStats fs = f.engine().stabilizer().stats();
        StabilizerStats cs = core[0].stats();
        assertEquals(cs.imuUsed, fs.imuUsed);
        assertEquals(cs.offArray, fs.offArray);
        assertEquals(cs.offArray, typed.flagged);
    }

    @Test
    void autoExtrapolatesWhenImuComesFirstAndBuffersWhenItComesAfter() {
        Result extrapolateFirst = FilterRuns.runFilter(exactFilter(LateEventPolicy.EXTRAPOLATE), chip, packets, Order.IMU_FIRST, 1);
        ImuSteadicam autoFirstFilter = exactFilter(LateEventPolicy.AUTO);
        Result autoFirst = FilterRuns.runFilter(autoFirstFilter, chip, packets, Order.IMU_FIRST, 1);
        assertEquals(extrapolateFirst.events, autoFirst.events, "IMU first: AUTO adds no latency and changes nothing");
        assertTrue(!autoFirstFilter.engine().imuArrivesLate());

        ImuSteadicam autoAfterFilter = exactFilter(LateEventPolicy.AUTO);
        Result autoAfter = FilterRuns.runFilter(autoAfterFilter, chip, packets, Order.IMU_AFTER, 1);
        Result bufferAfter = FilterRuns.runFilter(exactFilter(LateEventPolicy.BUFFER), chip, packets, Order.IMU_AFTER, 1);
        Result extrapolateAfter = FilterRuns.runFilter(exactFilter(LateEventPolicy.EXTRAPOLATE), chip, packets, Order.IMU_AFTER, 1);
        assertTrue(autoAfterFilter.engine().imuArrivesLate(), "IMU after the events is detected");
        double auto = meanResidualPxOfPrefix(autoAfter.events);
        double buffer = meanResidualPxOfPrefix(bufferAfter.events);
        double extrapolate = meanResidualPx(extrapolateAfter.events);
        System.out.printf(Locale.ROOT, "IMU after events: mean residual AUTO %.3f px, BUFFER %.3f px, EXTRAPOLATE %.3f px%n",
                auto, buffer, extrapolate);
        assertTrue(auto < 0.5 * extrapolate, auto + " vs " + extrapolate);
        // Only the first slice, before the lateness is seen, is extrapolated; after it AUTO is BUFFER.
        long after = rec.events.timestampUs[0] + 20_000;
        int from = 0;
        while (rec.events.timestampUs[from] < after) {
            from++;
        }
        int to = Math.min(autoAfter.events.size(), bufferAfter.events.size());
        assertEquals(bufferAfter.events.subList(from, to), autoAfter.events.subList(from, to));
    }

    @Test
    void legacyPathEqualsTypedPath() {
        Result typed = FilterRuns.runFilter(exactFilter(LateEventPolicy.EXTRAPOLATE), chip, packets, Order.IMU_FIRST, 1);
        Result legacy = FilterRuns.runFilter(exactFilter(LateEventPolicy.EXTRAPOLATE), chip, packets, Order.LEGACY, 1);
        assertEquals(typed.events, legacy.events);
    }

    @Test
    void bufferGivesTheSameOutputInBothOrdersAndOnTheLegacyPath() {
        Result first = FilterRuns.runFilter(exactFilter(LateEventPolicy.BUFFER), chip, packets, Order.IMU_FIRST, 1);
        Result after = FilterRuns.runFilter(exactFilter(LateEventPolicy.BUFFER), chip, packets, Order.IMU_AFTER, 1);
        Result legacy = FilterRuns.runFilter(exactFilter(LateEventPolicy.BUFFER), chip, packets, Order.LEGACY, 1);
        // reference: the core with every IMU sample before any event, so that every event is interpolated
        SimJaerPackets one = new SimJaerPackets(rec, 180, DURATION_US * 2, 0);
        List<Out> reference = FilterRuns.runCore(exactConfig(), chip, one, null);
        int common = Math.min(first.events.size(), Math.min(after.events.size(), legacy.events.size()));
        assertTrue(common > rec.size() * 0.9, "held back at most the last slice: " + common + " of " + rec.size());
        assertEquals(reference.subList(0, common), first.events.subList(0, common));
        assertEquals(reference.subList(0, common), after.events.subList(0, common));
        assertEquals(reference.subList(0, common), legacy.events.subList(0, common));
        System.out.printf(Locale.ROOT, "BUFFER: out %d / %d / %d events (IMU first / after / legacy) of %d%n",
                first.events.size(), after.events.size(), legacy.events.size(), rec.size());
    }

    @Test
    void imuAfterEventsIsExtrapolatedWithSmallError() {
        ImuSteadicam f = exactFilter(LateEventPolicy.EXTRAPOLATE);
        Result after = FilterRuns.runFilter(f, chip, packets, Order.IMU_AFTER, 1);
        double px = meanResidualPx(after.events);
        StabilizerStats st = f.engine().stabilizer().stats();
        System.out.printf(Locale.ROOT, "IMU after events, EXTRAPOLATE: residual %.3f px; %s%n", px, st);
        assertTrue(st.extrapolated + st.held > rec.size() / 2, "most events come before their IMU: " + st);
        // Extrapolating (5 ms at most, then holding) over 10 ms slices at 200 deg/s costs accuracy: BUFFER avoids it.
        assertTrue(px < meanRawResidualPx() / 4, "still stabilizes: " + px + " vs raw " + meanRawResidualPx());
        Result buffered = FilterRuns.runFilter(exactFilter(LateEventPolicy.BUFFER), chip, packets, Order.IMU_AFTER, 1);
        assertTrue(px > 2 * meanResidualPxOfPrefix(buffered.events), "BUFFER is better in this order");
    }

    @Test
    void repeatedImuSamplesAreIgnoredAndCounted() {
        Result once = FilterRuns.runFilter(exactFilter(LateEventPolicy.EXTRAPOLATE), chip, packets, Order.IMU_FIRST, 1);
        ImuSteadicam f = exactFilter(LateEventPolicy.EXTRAPOLATE);
        Result twice = FilterRuns.runFilter(f, chip, packets, Order.IMU_FIRST, 2);
        assertEquals(once.events, twice.events);
        StabilizerStats st = f.engine().stabilizer().stats();
        assertEquals(rec.imu.size, st.imuUsed);
        assertEquals(rec.imu.size, st.imuRepeated);
    }

    @Test
    void timestampsCrossingTheIntOverflowGiveTheSameOutput() {
        long offset = Integer.MAX_VALUE - 150_000L; // wraps 150 ms into the run
        SimJaerPackets wrapped = new SimJaerPackets(rec, 180, SLICE_US, offset);
        int negative = 0;
        for (SimJaerPackets.Slice s : wrapped.slices) {
            if (s.imu.getSize() > 0 && s.imu.get(0).getTimestampUs() < 0) {
                negative++;
            }
        }
        assertTrue(negative > 10, "the int timestamps really wrap");
        ImuSteadicam f = exactFilter(LateEventPolicy.EXTRAPOLATE);
        Result r = FilterRuns.runFilter(f, chip, wrapped, Order.IMU_FIRST, 1);
        List<Out> direct = FilterRuns.runCore(exactConfig(), chip, wrapped, null); // core on the unwrapped longs
        assertEquals(direct, r.events);
        assertEquals(0, f.engine().jumpResets);
        assertEquals(rec.imu.size, f.engine().stabilizer().stats().imuUsed);
    }

    @Test
    void aBackwardJumpResetsAndStartsAgainLikeAFreshFilter() {
        SimJaerPackets late = new SimJaerPackets(rec, 180, SLICE_US, 5_000_000);
        for (Order order : new Order[] {Order.IMU_FIRST, Order.IMU_AFTER, Order.LEGACY}) {
            ImuSteadicam f = exactFilter(LateEventPolicy.EXTRAPOLATE);
            FilterRuns.runFilter(f, chip, late, order, 1);
            Result second = FilterRuns.runFilter(f, chip, packets, order, 1); // timestamps jump back 5 s
            Result fresh = FilterRuns.runFilter(exactFilter(LateEventPolicy.EXTRAPOLATE), chip, packets, order, 1);
            assertEquals(fresh.events, second.events, order.toString());
            assertEquals(1, f.engine().jumpResets, order.toString());
        }
    }

    @Test
    void resetFilterLikeJaersRewindRepeatsTheOutput() {
        ImuSteadicam f = exactFilter(LateEventPolicy.EXTRAPOLATE);
        Result first = FilterRuns.runFilter(f, chip, packets, Order.IMU_FIRST, 1);
        f.resetFilter();
        Result again = FilterRuns.runFilter(f, chip, packets, Order.IMU_FIRST, 1);
        assertEquals(first.events, again.events);
    }

    @Test
    void anImuGapIsIntegratedAndNothingThrows() {
        SimJaerPackets gappy = new SimJaerPackets(rec, 180, SLICE_US, 0);
        int removed = 0;
        for (int s = 10; s < 15; s++) {
            SimJaerPackets.Slice sl = gappy.slices.get(s);
            removed += sl.imu.getSize();
            sl.imu.clear();
            sl.imuTimesUs.clear();
            sl.imuRatesDegPerS.clear();
        }
        ImuSteadicam f = exactFilter(LateEventPolicy.EXTRAPOLATE);
        Result r = FilterRuns.runFilter(f, chip, gappy, Order.IMU_FIRST, 1);
        List<Out> direct = FilterRuns.runCore(exactConfig(), chip, gappy, null);
        assertEquals(direct, r.events);
        StabilizerStats st = f.engine().stabilizer().stats();
        assertEquals(rec.imu.size - removed, st.imuUsed, "every delivered sample used");
        assertEquals(0, st.imuGaps, "a 50 ms gap is integrated, not skipped");
    }

    @Test
    void changingAPropertyReconfiguresWithoutLosingTheBias() {
        ImuSteadicam f = exactFilter(LateEventPolicy.EXTRAPOLATE);
        FilterRuns.runFilter(f, chip, packets, Order.IMU_FIRST, 1);
        f.engine().stabilizer().setBiasDegPerS(0.5, -0.25, 0.125);
        f.setTauPanTiltMs(500);
        f.filterPacket(packets.polarityPacket(0, chip));
        Stabilizer s = f.engine().stabilizer();
        assertEquals(500, s.config().tauPanTiltMs());
        assertEquals(0.5, s.biasDegPerS()[0]);
        assertEquals(-0.25, s.biasDegPerS()[1]);
        assertEquals(0.125, s.config().biasDegPerS()[2]);
    }

    @Test
    void emptyAndNullPacketsPassThrough() {
        ImuSteadicam f = exactFilter(LateEventPolicy.BUFFER);
        f.setFilterEnabled(true);
        assertEquals(null, f.filterPacket(null));
        ImuPacket none = new ImuPacket();
        assertEquals(none, f.processImu(none));
        net.sf.jaer.event.EventPacket<?> empty = packets.polarityPacket(0, chip);
        empty.clear();
        assertEquals(0, f.filterPacket(empty).getSize());
    }
}

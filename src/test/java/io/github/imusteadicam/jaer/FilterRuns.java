package io.github.imusteadicam.jaer;

import io.github.imusteadicam.core.EventBatch;
import io.github.imusteadicam.core.Stabilizer;
import io.github.imusteadicam.core.StabilizerConfig;
import io.github.imusteadicam.core.warp.OutputMode;
import java.util.ArrayList;
import java.util.List;
import net.sf.jaer.chip.AEChip;
import net.sf.jaer.event.BasicEvent;
import net.sf.jaer.event.EventPacket;
import net.sf.jaer.event.ImuPacket;
import net.sf.jaer.event.PacketBundle;
import net.sf.jaer.event.PolarityEvent;
import net.sf.jaer.eventprocessing.FilterChain;

/** Runs the filter (through a FilterChain, as jAER does) or a core Stabilizer over SimJaerPackets. */
final class FilterRuns {
    enum Order { IMU_FIRST, IMU_AFTER, LEGACY }

    /** One output event: timestamp, x, y (jAER y up), type, address, and whether it is flagged filtered-out. */
    record Out(int timestampUs, int xPx, int yPx, int type, int address, boolean flagged) {
    }

    /** What came out, in packet order: every DVS event of the output packets (flagged ones included). */
    static final class Result {
        final List<Out> events = new ArrayList<>();
        long flagged;

        List<Out> visible() {
            return events.stream().filter(o -> !o.flagged()).toList();
        }
    }

    private FilterRuns() {
    }

    static Result runFilter(ImuSteadicam f, AEChip chip, SimJaerPackets sp, Order order, int imuRepeats) {
        FilterChain chain = new FilterChain(chip);
        chain.add(f);
        f.setFilterEnabled(true);
        Result r = new Result();
        for (int s = 0; s < sp.slices.size(); s++) {
            EventPacket<? extends BasicEvent> res;
            if (order == Order.LEGACY) {
                res = chain.filterPacket(sp.legacyPacket(s, chip));
            } else {
                PacketBundle b = new PacketBundle();
                ImuPacket imu = sp.slices.get(s).imu;
                if (order == Order.IMU_FIRST) {
                    for (int k = 0; k < imuRepeats; k++) {
                        b.add(imu);
                    }
                }
                b.add(sp.polarityPacket(s, chip));
                if (order == Order.IMU_AFTER) {
                    for (int k = 0; k < imuRepeats; k++) {
                        b.add(imu);
                    }
                }
                PacketBundle out = chain.filterBundle(b);
                res = out.getFirstPolarityPacket();
            }
            if (res == null) {
                continue;
            }
            collect(res, r);
        }
        if (!f.isFilterEnabled()) {
            throw new AssertionError("the chain disabled the filter (it threw): " + f.getStatus());
        }
        return r;
    }

    static void collect(EventPacket<? extends BasicEvent> res, Result r) {
        for (int i = 0; i < res.getSize(); i++) {
            BasicEvent e = res.getEvent(i);
            if (e instanceof net.sf.jaer.event.ApsDvsEvent a && !a.isDVSEvent()) {
                continue;
            }
            if (e.isFilteredOut()) {
                r.flagged++;
            }
            r.events.add(new Out(e.timestamp, e.x, e.y, e.getType(), e.address, e.isFilteredOut()));
        }
    }

    /**
     * The core alone on the same data: per slice, the slice's (quantized) IMU samples, then its events
     * (IMU-first order). Returns every event in jAER coordinates: flagged (off-array) ones with their
     * original coordinates, as the filter leaves them.
     */
    static List<Out> runCore(StabilizerConfig config, AEChip chip, SimJaerPackets sp, Stabilizer[] keep) {
        Stabilizer core = new Stabilizer(config);
        if (keep != null) {
            keep[0] = core;
        }
        List<Out> out = new ArrayList<>();
        for (SimJaerPackets.Slice s : sp.slices) {
            for (int k = 0; k < s.imuTimesUs.size(); k++) {
                float[] w = s.imuRatesDegPerS.get(k);
                core.addImuSample(s.imuTimesUs.get(k)[0], w[0], w[1], w[2]);
            }
            EventBatch b = new EventBatch(s.events.size);
            for (int i = 0; i < s.events.size; i++) {
                b.addFrom(s.events, i);
            }
            core.warpInPlace(b, OutputMode.FLAG);
            for (int i = 0; i < b.size; i++) {
                boolean off = b.flags[i] != 0;
                int x = off ? s.events.xPx[i] : b.xPx[i];
                int y = sp.sizeYPx - 1 - (off ? s.events.yPx[i] : b.yPx[i]);
                int type = b.polarity[i] != 0 ? 1 : 0;
                out.add(new Out((int) b.timestampUs[i], x, y, type, chip.getEventExtractor().getAddressFromCell(x, y, type), off));
            }
        }
        return out;
    }

    static PolarityEvent.Polarity polarityOf(int type) {
        return type == 0 ? PolarityEvent.Polarity.Off : PolarityEvent.Polarity.On;
    }
}

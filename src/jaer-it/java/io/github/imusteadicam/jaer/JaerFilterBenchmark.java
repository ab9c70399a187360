package io.github.imusteadicam.jaer;

import eu.seebetter.ini.chips.davis.DAVIS240C;
import io.github.imusteadicam.core.EventBatch;
import io.github.imusteadicam.sim.CameraModel;
import io.github.imusteadicam.sim.ShakeMotion;
import io.github.imusteadicam.sim.SimulatedRecording;
import io.github.imusteadicam.sim.SimulationPresets;
import io.github.imusteadicam.sim.SyntheticDavis;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import net.sf.jaer.chip.AEChip;
import net.sf.jaer.event.BasicEvent;
import net.sf.jaer.event.EventPacket;
import net.sf.jaer.event.OutputEventIterator;
import net.sf.jaer.event.PacketBundle;
import net.sf.jaer.event.PacketType;
import net.sf.jaer.event.PolarityEvent;
import net.sf.jaer.eventprocessing.EventFilter2D;
import net.sf.jaer.eventprocessing.FilterChain;
import net.sf.jaer.eventprocessing.filter.Steadicam;

/**
 * Cost per event that a filter adds inside a real jAER FilterChain (real DAVIS240C), over a filter that
 * only iterates the events, side by side with jAER's own Steadicam (hemisphere view off), on the same
 * packets: the simulated Fig. 5 shake in 10 ms slices (ImuPacket before the polarity packet).
 * Not a test: a harness run by hand (command in docs/performance.md, "How to measure").
 *
 * <p>Each round refills every polarity packet from the simulated events (untimed: the filters change
 * events in place), then times chain.filterBundle over all slices. The filters are timed in turn within
 * every round (order rotating), so that machine noise hits them alike; medians over rounds are printed,
 * of wall time and of the thread's CPU time (the honest figure on a loaded machine).
 */
public final class JaerFilterBenchmark {

    /** The baseline: reads every event through the packet's input iterator, as any jAER filter must. */
    public static final class IterateOnlyFilter extends EventFilter2D {
        public long sink;

        public IterateOnlyFilter(AEChip chip) {
            super(chip);
        }

        @Override
        public boolean accepts(PacketType type) {
            return type == PacketType.POLARITY || (type != null && type.isImu());
        }

        @Override
        public EventPacket<? extends BasicEvent> filterPacket(EventPacket<? extends BasicEvent> in) {
            long s = 0;
            for (BasicEvent e : in) {
                s += e.x + e.y;
            }
            sink += s;
            return in;
        }

        @Override
        public void resetFilter() {
        }

        @Override
        public void initFilter() {
        }
    }

    record Entry(String name, FilterChain chain, EventFilter2D filter, List<EventPacket<PolarityEvent>> packets) {
    }

    public static void main(String[] args) {
        int rounds = args.length > 0 ? Integer.parseInt(args[0]) : 21;
        long durationUs = args.length > 1 ? Long.parseLong(args[1]) : 1_000_000;
        DAVIS240C chip = new DAVIS240C();
        CameraModel cam = CameraModel.davis240();
        SimulatedRecording rec = new SyntheticDavis(SimulationPresets.config(cam, 7, durationUs),
                SimulationPresets.paperFig5Scene(cam), ShakeMotion.paperFig5()).collect();
        SimJaerPackets sp = new SimJaerPackets(rec, 180, 10_000, 0);
        long events = rec.size();

        List<Entry> entries = new ArrayList<>();
        entries.add(entry("iterate only", chip, new IterateOnlyFilter(chip), sp));
        Steadicam jaer = new Steadicam(chip);
        System.out.println(hemisphereViewOff(jaer));
        entries.add(entry("jAER Steadicam", chip, jaer, sp));
        ImuSteadicam ours = SteadicamTestChips.freshFilter(chip);
        entries.add(entry("ImuSteadicam EXTRAPOLATE", chip, ours, sp));
        ImuSteadicam paper = SteadicamTestChips.freshFilter(chip);
        paper.setWarpModel(io.github.imusteadicam.core.warp.WarpModel.PAPER);
        entries.add(entry("ImuSteadicam PAPER model", chip, paper, sp));
        ImuSteadicam buffered = SteadicamTestChips.freshFilter(chip);
        buffered.setLateEvents(LateEventPolicy.BUFFER);
        entries.add(entry("ImuSteadicam BUFFER", chip, buffered, sp));

        int n = entries.size();
        double[][] nsPerEvent = new double[n][rounds];
        double[][] cpuNsPerEvent = new double[n][rounds];
        ThreadMXBean threads = ManagementFactory.getThreadMXBean();
        int warmup = 8;
        for (int r = -warmup; r < rounds; r++) {
            for (int k = 0; k < n; k++) {
                int i = Math.floorMod(k + r, n); // rotate the order every round
                Entry e = entries.get(i);
                refill(e.packets, sp, chip);
                e.filter.resetFilter();
                long c0 = threads.getCurrentThreadCpuTime();
                long t0 = System.nanoTime();
                for (int s = 0; s < sp.slices.size(); s++) {
                    PacketBundle b = new PacketBundle();
                    b.add(sp.slices.get(s).imu);
                    b.add(e.packets.get(s));
                    e.chain.filterBundle(b);
                }
                long t1 = System.nanoTime();
                long c1 = threads.getCurrentThreadCpuTime();
                if (!e.filter.isFilterEnabled()) {
                    throw new IllegalStateException(e.name + " was disabled by the chain (it threw)");
                }
                if (r >= 0) {
                    nsPerEvent[i][r] = (double) (t1 - t0) / events;
                    cpuNsPerEvent[i][r] = (double) (c1 - c0) / events;
                }
            }
        }
        double base = median(nsPerEvent[0]);
        System.out.printf(Locale.ROOT, "%s, %d events of the simulated Fig. 5 shake in %d slices of 10 ms, %d rounds (+%d warm-up)%n",
                System.getProperty("java.vm.name") + " " + System.getProperty("java.version"), events, sp.slices.size(), rounds, warmup);
        System.out.printf(Locale.ROOT, "%-26s %12s %12s %12s %12s %12s %12s%n", "filter", "median ns/ev", "min ns/ev", "added ns/ev",
                "added IQR", "CPU ns/ev", "added CPU");
        for (int i = 0; i < n; i++) {
            double[] added = new double[rounds];
            double[] addedCpu = new double[rounds];
            for (int r = 0; r < rounds; r++) {
                added[r] = nsPerEvent[i][r] - nsPerEvent[0][r];
                addedCpu[r] = cpuNsPerEvent[i][r] - cpuNsPerEvent[0][r];
            }
            double[] sorted = added.clone();
            Arrays.sort(sorted);
            System.out.printf(Locale.ROOT, "%-26s %12.2f %12.2f %12.2f %5.2f..%5.2f %12.2f %12.2f%n", entries.get(i).name,
                    median(nsPerEvent[i]), Arrays.stream(nsPerEvent[i]).min().getAsDouble(), median(added), sorted[rounds / 4],
                    sorted[3 * rounds / 4], median(cpuNsPerEvent[i]), median(addedCpu));
        }
        System.out.printf(Locale.ROOT, "baseline median %.2f ns/event; ImuSteadicam status: %s%n", base, ours.getStatus());
        System.exit(0); // the chip's threads are not daemons
    }

    /**
     * Turns jAER Steadicam's hemisphere view off where it has one: only jAER master has the view and
     * {@code setHemisphereViewEnabled}; the 3.3.0 release tag has neither, so there is nothing to turn off.
     */
    static String hemisphereViewOff(Steadicam s) {
        try {
            Steadicam.class.getMethod("setHemisphereViewEnabled", boolean.class).invoke(s, false);
            return "jAER Steadicam: hemisphere view turned off";
        } catch (NoSuchMethodException e) {
            return "jAER Steadicam: this jAER has no setHemisphereViewEnabled (the 3.3.0 release tag has no hemisphere view)";
        } catch (ReflectiveOperationException e) {
            throw new IllegalStateException("could not turn jAER Steadicam's hemisphere view off", e);
        }
    }

    static Entry entry(String name, DAVIS240C chip, EventFilter2D f, SimJaerPackets sp) {
        FilterChain chain = new FilterChain(chip);
        chain.add(f);
        f.initFilter();
        f.setFilterEnabled(true);
        List<EventPacket<PolarityEvent>> packets = new ArrayList<>();
        for (int s = 0; s < sp.slices.size(); s++) {
            packets.add(sp.polarityPacket(s, chip));
        }
        return new Entry(name, chain, f, packets);
    }

    /** Writes the simulated events back into the (reused) packets: jAER's extractor output, fresh. */
    static void refill(List<EventPacket<PolarityEvent>> packets, SimJaerPackets sp, AEChip chip) {
        for (int s = 0; s < packets.size(); s++) {
            EventBatch b = sp.slices.get(s).events;
            OutputEventIterator<PolarityEvent> it = packets.get(s).outputIterator();
            for (int i = 0; i < b.size; i++) {
                PolarityEvent e = it.nextOutput();
                e.timestamp = (int) b.timestampUs[i];
                e.x = (short) b.xPx[i];
                e.y = (short) (sp.sizeYPx - 1 - b.yPx[i]);
                e.setPolarity(b.polarity[i] != 0 ? PolarityEvent.Polarity.On : PolarityEvent.Polarity.Off);
                e.address = chip.getEventExtractor().getAddressFromCell(e.x, e.y, e.getType());
            }
        }
    }

    static double median(double[] v) {
        double[] s = v.clone();
        Arrays.sort(s);
        return s.length % 2 == 1 ? s[s.length / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
    }
}

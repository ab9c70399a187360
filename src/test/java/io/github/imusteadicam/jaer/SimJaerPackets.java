package io.github.imusteadicam.jaer;

import eu.seebetter.ini.chips.davis.imu.IMUSample;
import io.github.imusteadicam.core.EventBatch;
import io.github.imusteadicam.core.imu.ImuBatch;
import io.github.imusteadicam.sim.SimulatedRecording;
import java.util.ArrayList;
import java.util.List;
import net.sf.jaer.chip.AEChip;
import net.sf.jaer.event.ApsDvsEvent;
import net.sf.jaer.event.ApsDvsEventPacket;
import net.sf.jaer.event.EventPacket;
import net.sf.jaer.event.ImuPacket;
import net.sf.jaer.event.OutputEventIterator;
import net.sf.jaer.event.PolarityEvent;

/**
 * A simulated recording cut into jAER time slices: per slice an ImuPacket (IMUSample from physical
 * units: tilt = camera x, pan = camera y, roll = camera z, the sim's camera-frame rates) and the DVS
 * events as jAER sees them (y up: y = sizeY-1-v; address from the chip's extractor). The quantized
 * rates (read back from the IMUSample getters) and the events in core pixels are kept, so that a test
 * can feed a core Stabilizer exactly the same data. Timestamps are the sim's plus {@code offsetUs},
 * cast to int the way jAER's 32-bit clock wraps.
 */
final class SimJaerPackets {
    final List<Slice> slices = new ArrayList<>();
    final int sizeYPx;

    static final class Slice {
        final List<long[]> imuTimesUs = new ArrayList<>(); // {unwrapped us}
        final List<float[]> imuRatesDegPerS = new ArrayList<>(); // {tilt, pan, roll} after quantization
        final ImuPacket imu = new ImuPacket();
        final EventBatch events = new EventBatch(1024); // core pixels, unwrapped us
        final List<Integer> truthIndex = new ArrayList<>();
    }

    SimJaerPackets(SimulatedRecording rec, int sizeYPx, long sliceUs, long offsetUs) {
        this(rec.events, rec.imu, sizeYPx, sliceUs, offsetUs);
    }

    /** Events (core pixels, y down) and IMU (camera-frame deg/s) of any source. */
    SimJaerPackets(EventBatch ev, ImuBatch imu, int sizeYPx, long sliceUs, long offsetUs) {
        this.sizeYPx = sizeYPx;
        long start = Math.min(ev.size > 0 ? ev.timestampUs[0] : Long.MAX_VALUE, imu.size > 0 ? imu.timestampUs[0] : Long.MAX_VALUE);
        long end = Math.max(ev.size > 0 ? ev.timestampUs[ev.size - 1] : 0, imu.size > 0 ? imu.timestampUs[imu.size - 1] : 0);
        int ei = 0;
        int ii = 0;
        for (long t0 = start; t0 <= end; t0 += sliceUs) {
            long t1 = t0 + sliceUs;
            Slice s = new Slice();
            while (ii < imu.size && imu.timestampUs[ii] < t1) {
                long t = imu.timestampUs[ii] + offsetUs;
                IMUSample smp = s.imu.nextOutput();
                smp.setFromPhysicalUnits((int) t, imu.accelXG[ii], imu.accelYG[ii], imu.accelZG[ii],
                        imu.gyroXDegPerS[ii], imu.gyroYDegPerS[ii], imu.gyroZDegPerS[ii], imu.temperatureC[ii]);
                s.imuTimesUs.add(new long[] {t});
                s.imuRatesDegPerS.add(new float[] {smp.getGyroTiltX(), smp.getGyroYawY(), smp.getGyroRollZ()});
                ii++;
            }
            while (ei < ev.size && ev.timestampUs[ei] < t1) {
                s.events.add(ev.timestampUs[ei] + offsetUs, ev.xPx[ei], ev.yPx[ei], ev.polarity[ei] != 0);
                s.truthIndex.add(ei);
                ei++;
            }
            slices.add(s);
        }
    }

    /** The slice's events as a typed polarity packet (a fresh packet, as jAER's extractor gives). */
    EventPacket<PolarityEvent> polarityPacket(int slice, AEChip chip) {
        EventBatch b = slices.get(slice).events;
        EventPacket<PolarityEvent> p = new EventPacket<>(PolarityEvent.class);
        OutputEventIterator<PolarityEvent> it = p.outputIterator();
        for (int i = 0; i < b.size; i++) {
            fill(it.nextOutput(), b, i, chip);
        }
        return p;
    }

    /** The slice as a legacy mixed ApsDvsEventPacket: IMU events interleaved by time with the DVS events. */
    ApsDvsEventPacket<ApsDvsEvent> legacyPacket(int slice, AEChip chip) {
        Slice s = slices.get(slice);
        EventBatch b = s.events;
        ApsDvsEventPacket<ApsDvsEvent> p = new ApsDvsEventPacket<>(ApsDvsEvent.class);
        OutputEventIterator<ApsDvsEvent> it = p.outputIterator();
        int k = 0;
        for (int i = 0; i < b.size; i++) {
            while (k < s.imu.getSize() && s.imuTimesUs.get(k)[0] <= b.timestampUs[i]) {
                addImuEvent(it.nextOutput(), s.imu.get(k));
                k++;
            }
            ApsDvsEvent e = it.nextOutput();
            e.setDvsType();
            fill(e, b, i, chip);
        }
        while (k < s.imu.getSize()) {
            addImuEvent(it.nextOutput(), s.imu.get(k));
            k++;
        }
        return p;
    }

    private static void addImuEvent(ApsDvsEvent e, IMUSample smp) {
        e.setImuSample(smp);
        e.timestamp = smp.getTimestampUs();
    }

    private void fill(PolarityEvent e, EventBatch b, int i, AEChip chip) {
        e.timestamp = (int) b.timestampUs[i];
        e.x = (short) b.xPx[i];
        e.y = (short) (sizeYPx - 1 - b.yPx[i]);
        e.setPolarity(b.polarity[i] != 0 ? PolarityEvent.Polarity.On : PolarityEvent.Polarity.Off);
        e.address = chip.getEventExtractor().getAddressFromCell(e.x, e.y, e.getType());
    }
}

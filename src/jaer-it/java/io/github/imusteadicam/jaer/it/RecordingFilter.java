package io.github.imusteadicam.jaer.it;

import eu.seebetter.ini.chips.davis.imu.IMUSample;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import net.sf.jaer.chip.AEChip;
import net.sf.jaer.event.ApsDvsEvent;
import net.sf.jaer.event.ApsDvsEventPacket;
import net.sf.jaer.event.BasicEvent;
import net.sf.jaer.event.EventPacket;
import net.sf.jaer.event.ImuPacket;
import net.sf.jaer.event.PacketType;

/** Trivial pass-through filter that records what real jAER delivers to it (typed and legacy paths). */
public class RecordingFilter extends net.sf.jaer.eventprocessing.EventFilter2D {

    /** Order of typed calls: "I" for an IMU packet, "P" for a polarity packet. */
    public final StringBuilder order = new StringBuilder();
    public final List<float[]> imuCopies = new ArrayList<>(); // {ts, tilt, pan, roll}
    public long imuDelivered;
    public long imuUnique;
    public long polarityEvents;
    public long legacyImu;
    public long legacyDvs;
    public long legacyOther;
    private long lastImuTs = Long.MIN_VALUE;

    public RecordingFilter(AEChip chip) {
        super(chip);
    }

    @Override
    public boolean accepts(PacketType type) {
        return type == PacketType.POLARITY || (type != null && type.isImu());
    }

    @Override
    public ImuPacket processImu(ImuPacket in) {
        order.append('I');
        for (int i = 0; i < in.getSize(); i++) {
            IMUSample s = in.get(i); // pooled: copy what we keep
            imuDelivered++;
            if (s.getTimestampUs() > lastImuTs) {
                imuUnique++;
                lastImuTs = s.getTimestampUs();
            }
            if (imuCopies.size() < 10) {
                imuCopies.add(new float[]{s.getTimestampUs(), s.getGyroTiltX(), s.getGyroYawY(), s.getGyroRollZ()});
            }
        }
        return in;
    }

    @Override
    public EventPacket<? extends BasicEvent> processPolarity(EventPacket<? extends BasicEvent> in) {
        order.append('P');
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
                } else {
                    legacyOther++;
                }
            }
            return in;
        }
        for (BasicEvent e : in) {
            polarityEvents++;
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

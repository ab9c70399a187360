package net.sf.jaer.eventprocessing;

import java.beans.PropertyChangeEvent;
import java.beans.PropertyChangeListener;
import net.sf.jaer.chip.AEChip;
import net.sf.jaer.event.BasicEvent;
import net.sf.jaer.event.EventPacket;
import net.sf.jaer.event.FramePacket;
import net.sf.jaer.event.ImuPacket;
import net.sf.jaer.event.PacketType;
import net.sf.jaer.event.TypedDataPacket;

/**
 * Stand-in for jAER 3.3 {@code net.sf.jaer.eventprocessing.EventFilter2D}: a filter of 2D events with jAER 3's
 * typed dispatch. {@link #processTyped} returns its input unchanged when the filter is disabled or does not
 * {@link #accepts accept} the packet type; otherwise it calls {@link #processFrame} for FramePacket,
 * {@link #processImu} for ImuPacket, {@link #processExternal} for SPECIAL event packets and
 * {@link #processPolarity} (default: {@link #filterPacket}) for other event packets.
 */
@SuppressWarnings({"rawtypes", "unchecked"})
public abstract class EventFilter2D extends EventFilter implements PropertyChangeListener {

    /** The filter's own output packet, managed by {@link #checkOutputPacketEventType}. */
    protected EventPacket out;
    protected float currentUpdateIntervalMs;
    protected EventFilter2D enclosedFilter;

    public EventFilter2D(AEChip chip) {
        super(chip);
        this.chip = chip;
        chip.getSupport().addPropertyChangeListener(this);
    }

    protected EventPacket getOutputPacket() {
        return out;
    }

    protected void clearOutputPacket() {
        if (out == null) {
            out = new EventPacket();
        } else {
            out.clear();
        }
    }

    /**
     * Reuses {@link #out} (cleared) when it has the same packet class and event class as in, else replaces it with
     * {@code in.constructNewPacket()}.
     */
    protected void checkOutputPacketEventType(EventPacket in) {
        if (out != null && out.getEventClass() == in.getEventClass() && out.getClass() == in.getClass()) {
            out.systemModificationTimeNs = in.systemModificationTimeNs;
            out.clear();
        } else {
            out = in.constructNewPacket();
        }
    }

    /** Makes {@link #out} an (empty) EventPacket of the given event class, reusing it when the class matches. */
    protected void checkOutputPacketEventType(Class<? extends BasicEvent> outClass) {
        if (out == null || out.getEventClass() != outClass) {
            out = new EventPacket(outClass);
        }
        out.clear();
    }

    public abstract EventPacket<? extends BasicEvent> filterPacket(EventPacket<? extends BasicEvent> in);

    /** Default: POLARITY, EAR, SPIKE, POINT2D and SPECIAL. Override to receive IMU ({@code type.isImu()}) or frames. */
    public boolean accepts(PacketType type) {
        return type == PacketType.POLARITY || type == PacketType.EAR || type == PacketType.SPIKE
                || type == PacketType.POINT2D || type == PacketType.SPECIAL;
    }

    public EventPacket<? extends BasicEvent> processPolarity(EventPacket<? extends BasicEvent> in) {
        return filterPacket(in);
    }

    public FramePacket processFrame(FramePacket in) {
        return in;
    }

    public ImuPacket processImu(ImuPacket in) {
        return in;
    }

    public EventPacket<? extends BasicEvent> processExternal(EventPacket<? extends BasicEvent> in) {
        return in;
    }

    public TypedDataPacket processTyped(TypedDataPacket in) {
        if (in == null || !isFilterEnabled()) {
            return in;
        }
        PacketType type = in.getPacketType();
        if (!accepts(type)) {
            return in;
        }
        if (in instanceof FramePacket) {
            return processFrame((FramePacket) in);
        }
        if (in instanceof ImuPacket) {
            return processImu((ImuPacket) in);
        }
        if (in instanceof EventPacket) {
            EventPacket<? extends BasicEvent> ep = (EventPacket<? extends BasicEvent>) in;
            return type == PacketType.SPECIAL ? processExternal(ep) : processPolarity(ep);
        }
        return in;
    }

    @Override
    public EventFilter2D getEnclosedFilter() {
        return enclosedFilter;
    }

    public void setEnclosedFilter(EventFilter2D enclosedFilter) {
        super.setEnclosedFilter(enclosedFilter, this);
        this.enclosedFilter = enclosedFilter;
    }

    /** Also allocates a fresh output packet when enabled and drops it when disabled, like jAER. */
    @Override
    public synchronized void setFilterEnabled(boolean yes) {
        super.setFilterEnabled(yes);
        if (yes) {
            clearOutputPacket();
        } else {
            out = null;
        }
    }

    @Override
    public void propertyChange(PropertyChangeEvent evt) {
        super.propertyChange(evt);
    }
}

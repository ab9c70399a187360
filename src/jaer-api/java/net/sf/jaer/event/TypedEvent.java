package net.sf.jaer.event;

/** Stand-in for jAER 3.3 {@code net.sf.jaer.event.TypedEvent}: a {@link BasicEvent} with a cell type. */
public class TypedEvent extends BasicEvent {

    public byte type;

    public TypedEvent() {
    }

    @Override
    public int getType() {
        return type;
    }

    public void setType(byte t) {
        type = t;
    }

    @Override
    public void reset() {
        super.reset();
        type = 0;
    }

    /** Like jAER, requires a TypedEvent source (ClassCastException otherwise). */
    @Override
    public void copyFrom(BasicEvent src) {
        TypedEvent e = (TypedEvent) src;
        super.copyFrom(e);
        type = e.type;
    }

    @Override
    public String toString() {
        return super.toString() + " type=" + type;
    }
}

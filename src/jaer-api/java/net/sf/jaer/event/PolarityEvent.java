package net.sf.jaer.event;

/**
 * Stand-in for jAER 3.3 {@code net.sf.jaer.event.PolarityEvent}. {@link #getType()} is derived from the polarity
 * (Off=0, On=1), not from the {@code type} field.
 */
public class PolarityEvent extends TypedEvent {

    public enum Polarity {
        On, Off
    }

    public Polarity polarity = Polarity.On;

    public PolarityEvent() {
    }

    @Override
    public void reset() {
        super.reset();
        polarity = Polarity.On;
    }

    /** Like jAER, requires a PolarityEvent source (ClassCastException otherwise). */
    @Override
    public void copyFrom(BasicEvent src) {
        PolarityEvent e = (PolarityEvent) src;
        super.copyFrom(e);
        polarity = e.polarity;
    }

    @Override
    public int getNumCellTypes() {
        return 2;
    }

    @Override
    public int getType() {
        return polarity == Polarity.Off ? 0 : 1;
    }

    public Polarity getPolarity() {
        return polarity;
    }

    public void setPolarity(Polarity polarity) {
        this.polarity = polarity;
        setType((byte) getType());
    }

    public void flipPolarity() {
        setPolarity(polarity == Polarity.Off ? Polarity.On : Polarity.Off);
    }

    public int getPolaritySignum() {
        return polarity == Polarity.Off ? -1 : 1;
    }

    @Override
    public boolean equals(Object obj) {
        return obj instanceof PolarityEvent && super.equals(obj) && polarity == ((PolarityEvent) obj).polarity;
    }

    @Override
    public int hashCode() {
        return 89 * super.hashCode() + (polarity == Polarity.On ? 1 : 0);
    }

    @Override
    public String toString() {
        return super.toString() + " polarity=" + polarity;
    }
}

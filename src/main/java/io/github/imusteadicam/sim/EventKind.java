package io.github.imusteadicam.sim;

/** What produced a simulated event; stored per event in the chunk's and recording's {@code kind[]}. */
public final class EventKind {
    /** A log-intensity change crossed the pixel's contrast threshold. */
    public static final byte SIGNAL = 0;
    /** Background activity: Poisson noise with random polarity. */
    public static final byte NOISE = 1;
    /** The hot pixel firing at its fixed period. */
    public static final byte HOT_PIXEL = 2;

    private EventKind() {}
}

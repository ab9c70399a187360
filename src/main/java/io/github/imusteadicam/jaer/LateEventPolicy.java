package io.github.imusteadicam.jaer;

/** What the filter does with events that arrive before the IMU samples that cover them. */
public enum LateEventPolicy {
    /**
     * Warp them at once, extrapolating the newest IMU interval (up to the core's limit, then holding
     * the transform). Adds no latency.
     */
    EXTRAPOLATE,
    /**
     * Hold them until the IMU sample after them has arrived (or a time bound is reached), then warp
     * them by interpolation. Adds up to one time slice of latency; memory is bounded.
     */
    BUFFER
}

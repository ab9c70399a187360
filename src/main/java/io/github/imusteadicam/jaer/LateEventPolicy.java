package io.github.imusteadicam.jaer;

/** What the filter does with events that arrive before the IMU samples that cover them. */
public enum LateEventPolicy {
    /**
     * EXTRAPOLATE while the IMU comes with or before the events it covers (live cameras, AEDAT-2/3
     * playback: no latency); switches to BUFFER once IMU samples are seen arriving more than a few ms
     * after events they cover (AEDAT-4 playback), until the next reset or file change.
     */
    AUTO,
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

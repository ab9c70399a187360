package io.github.imusteadicam.core.warp;

/** Which orientation an event is warped with. */
public enum EventTiming {
    /** The orientation at the event's own timestamp, interpolated between the IMU samples around it. */
    INTERPOLATED,
    /**
     * The orientation of the newest IMU sample, for every event of the batch: what jAER's Steadicam
     * does. Kept to measure what per-event timing gains.
     */
    LATEST_SAMPLE
}

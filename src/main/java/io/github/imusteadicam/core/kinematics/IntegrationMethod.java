package io.github.imusteadicam.core.kinematics;

/** How gyro rates become an orientation. */
public enum IntegrationMethod {
    /**
     * The paper's eq. 2: each axis angle is the running sum of that axis' rate times the sample
     * interval (the newest sample's rate, as the paper and jAER's Steadicam do). Exact only for small
     * rotations about one axis at a time.
     */
    PER_AXIS,
    /**
     * 3-D integration on the rotation group: the body-frame increment of each interval from the
     * trapezoidal mean of its two rates plus the second-order coning term, composed by quaternion
     * multiplication. Exact for any angle up to the third order in the interval.
     */
    QUATERNION
}

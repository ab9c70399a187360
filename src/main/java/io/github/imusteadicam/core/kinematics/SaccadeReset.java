package io.github.imusteadicam.core.kinematics;

/**
 * The paper's reset: when any relaxed angle (tilt, pan or roll) exceeds the limit, all are set back
 * to zero, like a saccade, so the output never drifts far off the array during a large deliberate
 * camera movement.
 */
public final class SaccadeReset {
    private final double limitRad;

    /** @param limitDeg the limit in degrees (&gt; 0; infinity = never reset) */
    public SaccadeReset(double limitDeg) {
        if (!(limitDeg > 0)) {
            throw new IllegalArgumentException("reset limit must be > 0 deg, got " + limitDeg);
        }
        this.limitRad = Math.toRadians(limitDeg);
    }

    /** True when any component of rotation vector {@code r} exceeds the limit in magnitude. */
    public boolean exceeds(double[] r) {
        return Math.abs(r[0]) > limitRad || Math.abs(r[1]) > limitRad || Math.abs(r[2]) > limitRad;
    }
}

package io.github.imusteadicam.sim;

/**
 * A grey-level pattern on the scene plane. Coordinates are metres on the plane, x to the right and y
 * down as seen by the reference camera (the camera at t = 0), origin on its optical axis. Intensity is
 * linear (white paper = 1.0) and must be a continuous function of position so that the simulated log
 * intensity changes continuously while the camera turns.
 */
public interface Texture {
    double intensity(double xM, double yM);

    /**
     * The intensity if {@link #intensity} returns that same double at every point of the box
     * [xMinM, xMaxM] x [yMinM, yMaxM], else NaN. It may answer NaN for a uniform box (it must be cheap
     * and it must never be wrong); the simulator uses it to skip pixels that cannot change.
     */
    default double uniformIntensity(double xMinM, double yMinM, double xMaxM, double yMaxM) {
        return Double.NaN;
    }
}

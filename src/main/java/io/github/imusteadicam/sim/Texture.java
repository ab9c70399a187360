package io.github.imusteadicam.sim;

/**
 * A grey-level pattern on the scene plane. Coordinates are metres on the plane, x to the right and y
 * down as seen by the reference camera (the camera at t = 0), origin on its optical axis. Intensity is
 * linear (white paper = 1.0) and must be a continuous function of position so that the simulated log
 * intensity changes continuously while the camera turns.
 */
public interface Texture {
    double intensity(double xM, double yM);
}

package io.github.imusteadicam.jaer;

/**
 * What the annotation draws, made on the filtering thread after each packet and read by the GL
 * thread through one volatile reference (immutable, so the two threads never share mutable state).
 * Coordinates are jAER chip pixels: x right, y UP, pixel (x, y) covers [x, x+1] x [y, y+1].
 *
 * @param cornersXPx x of the array outline's four corners after the current transform
 * @param cornersYPx y of the same corners
 * @param centreXPx the transformed array centre (cross hairs)
 * @param centreYPx
 * @param axisXPx end of the transformed horizontal half-axis from the centre (cross hair direction)
 * @param axisYPx
 * @param lines text lines: status, calibration progress or result
 * @param stabilizing false when there is no transform to draw (no IMU, pass-through)
 */
public record OverlaySnapshot(float[] cornersXPx, float[] cornersYPx, float centreXPx, float centreYPx,
                              float axisXPx, float axisYPx, String[] lines, boolean stabilizing) {

    public static final OverlaySnapshot EMPTY = new OverlaySnapshot(new float[4], new float[4], 0, 0, 0, 0,
            new String[] {"IMU Steadicam: waiting for data"}, false);
}

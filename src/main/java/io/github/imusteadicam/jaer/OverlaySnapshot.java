package io.github.imusteadicam.jaer;

import io.github.imusteadicam.core.warp.Homography;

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

    /**
     * The outline, centre and axis of a {@code w} x {@code h} pixel array after the core's transform
     * {@code transform} (row-major 3x3 homography in core pixels: centres at integers, y down).
     */
    static OverlaySnapshot of(double[] transform, int w, int h, String[] lines, boolean stabilizing) {
        double[] p = new double[2];
        float[] cx = new float[4];
        float[] cy = new float[4];
        double[][] corners = {{-0.5, -0.5}, {w - 0.5, -0.5}, {w - 0.5, h - 0.5}, {-0.5, h - 0.5}};
        for (int i = 0; i < 4; i++) {
            Homography.map(transform, corners[i][0], corners[i][1], p);
            cx[i] = (float) (p[0] + 0.5); // core pixel centres are integers; jAER pixel x covers [x, x+1]
            cy[i] = (float) (h - 0.5 - p[1]); // y down -> jAER y up
        }
        double u0 = (w - 1) / 2.0;
        double v0 = (h - 1) / 2.0;
        Homography.map(transform, u0, v0, p);
        float mx = (float) (p[0] + 0.5);
        float my = (float) (h - 0.5 - p[1]);
        Homography.map(transform, u0 + w / 2.0, v0, p);
        float ax = (float) (p[0] + 0.5);
        float ay = (float) (h - 0.5 - p[1]);
        return new OverlaySnapshot(cx, cy, mx, my, ax, ay, lines, stabilizing);
    }
}

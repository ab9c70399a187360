package io.github.imusteadicam.core.warp;

/** A 3x3 image homography, row-major in a double[9]: (u, v, w) = H (x, y, 1), pixel (u/w, v/w). */
public final class Homography {
    private Homography() {}

    /** Maps (xPx, yPx) with h; writes the pixel into out[0..1]. */
    public static void map(double[] h, double xPx, double yPx, double[] out) {
        double w = h[6] * xPx + h[7] * yPx + h[8];
        out[0] = (h[0] * xPx + h[1] * yPx + h[2]) / w;
        out[1] = (h[3] * xPx + h[4] * yPx + h[5]) / w;
    }
}

package io.github.imusteadicam.sim;

/**
 * The ideal stabilized position of a pixel: where its ray points in the reference camera,
 * {@code p_ref = project(R(t) bearing(u, v))} (for the pinhole, {@code K R(t) K^-1 (u, v, 1)}; behind a
 * lens, through the lens both ways). A perfect stabilizer moves an event at pixel (u, v) and time t
 * exactly there.
 */
public final class GroundTruth {
    private GroundTruth() {}

    /**
     * Writes {@code out[0] = u_ref, out[1] = v_ref} in reference-image pixels for pixel (u, v) seen with
     * orientation {@code r} (camera to reference); NaN when the ray points behind the reference camera.
     */
    public static void stabilizedPositionPx(CameraModel camera, double[] r, double uPx, double vPx, double[] out) {
        if (camera.hasLensDistortion()) {
            double[] b = new double[3];
            camera.bearing(uPx, vPx, b);
            fromBearing(camera, r, b[0], b[1], out);
            return;
        }
        double x = (uPx - camera.cxPx()) / camera.fxPx();
        double y = (vPx - camera.cyPx()) / camera.fyPx();
        camera.project(r[0] * x + r[1] * y + r[2], r[3] * x + r[4] * y + r[5], r[6] * x + r[7] * y + r[8], out);
    }

    /** As {@link #stabilizedPositionPx} for a pixel whose bearing (x, y, 1) is known ({@link CameraModel#bearing}). */
    public static void fromBearing(CameraModel camera, double[] r, double x, double y, double[] out) {
        camera.project(r[0] * x + r[1] * y + r[2], r[3] * x + r[4] * y + r[5], r[6] * x + r[7] * y + r[8], out);
    }
}

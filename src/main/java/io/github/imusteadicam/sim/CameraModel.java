package io.github.imusteadicam.sim;

/**
 * Pinhole intrinsics of the simulated sensor, no lens distortion.
 *
 * <p>Camera frame: x right, y down, z forward (out of the lens), right-handed. Pixel (u, v): u to the
 * right, v down, (0, 0) the top-left pixel, pixel centres at integer coordinates (pixel i covers
 * [i - 0.5, i + 0.5)). Projection: {@code u = fx * X / Z + cx}, {@code v = fy * Y / Z + cy}.
 * The default principal point is the array centre, {@code cx = (W - 1) / 2}, {@code cy = (H - 1) / 2}.
 */
public final class CameraModel {
    /** DAVIS240 and DAVIS346 pixel pitch. */
    public static final double DAVIS_PIXEL_PITCH_UM = 18.5;
    /** The lens of the paper's experiments. */
    public static final double DEFAULT_FOCAL_LENGTH_MM = 6.0;

    private final int widthPx;
    private final int heightPx;
    private final double fxPx;
    private final double fyPx;
    private final double cxPx;
    private final double cyPx;

    public CameraModel(int widthPx, int heightPx, double fxPx, double fyPx, double cxPx, double cyPx) {
        if (widthPx <= 0 || heightPx <= 0) {
            throw new IllegalArgumentException("camera size must be positive, got " + widthPx + "x" + heightPx);
        }
        if (!(fxPx > 0) || !(fyPx > 0)) {
            throw new IllegalArgumentException("focal lengths must be positive, got " + fxPx + ", " + fyPx);
        }
        this.widthPx = widthPx;
        this.heightPx = heightPx;
        this.fxPx = fxPx;
        this.fyPx = fyPx;
        this.cxPx = cxPx;
        this.cyPx = cyPx;
    }

    /** Square pixels, centred principal point, {@code fx = fy = focal / pitch}. */
    public static CameraModel fromSensor(int widthPx, int heightPx, double pixelPitchUm, double focalLengthMm) {
        double fPx = focalLengthMm * 1000.0 / pixelPitchUm;
        return new CameraModel(widthPx, heightPx, fPx, fPx, (widthPx - 1) / 2.0, (heightPx - 1) / 2.0);
    }

    /** DAVIS240: 240 x 180 pixels of 18.5 um behind a 6 mm lens (f = 324.32 px). */
    public static CameraModel davis240() {
        return fromSensor(240, 180, DAVIS_PIXEL_PITCH_UM, DEFAULT_FOCAL_LENGTH_MM);
    }

    /** DAVIS346: 346 x 260 pixels of 18.5 um behind a 6 mm lens (f = 324.32 px). */
    public static CameraModel davis346() {
        return fromSensor(346, 260, DAVIS_PIXEL_PITCH_UM, DEFAULT_FOCAL_LENGTH_MM);
    }

    public int widthPx() {
        return widthPx;
    }

    public int heightPx() {
        return heightPx;
    }

    public int pixelCount() {
        return widthPx * heightPx;
    }

    public double fxPx() {
        return fxPx;
    }

    public double fyPx() {
        return fyPx;
    }

    public double cxPx() {
        return cxPx;
    }

    public double cyPx() {
        return cyPx;
    }

    /** The bearing K^-1 (u, v, 1) (not normalised: z = 1) into {@code out[0..2]}. */
    public void bearing(double uPx, double vPx, double[] out) {
        out[0] = (uPx - cxPx) / fxPx;
        out[1] = (vPx - cyPx) / fyPx;
        out[2] = 1;
    }

    /**
     * Projects a camera-frame direction to pixel coordinates {@code out[0] = u, out[1] = v}; NaN when the
     * direction does not point in front of the camera (z <= 0).
     */
    public void project(double x, double y, double z, double[] out) {
        if (!(z > 0)) {
            out[0] = Double.NaN;
            out[1] = Double.NaN;
            return;
        }
        out[0] = fxPx * x / z + cxPx;
        out[1] = fyPx * y / z + cyPx;
    }

    /**
     * Upper bound of image speed (px/s) per unit of angular rate (rad/s) over the whole array: a rotation
     * at rate |w| turns every bearing at <= |w| rad/s, and the pinhole maps an angle change at field
     * angle phi to at most f / cos^2(phi) pixels; the corners (plus half a pixel) have the largest phi.
     */
    public double maxImageSpeedPxPerRad() {
        double xn = Math.max(cxPx + 0.5, widthPx - 0.5 - cxPx) / fxPx;
        double yn = Math.max(cyPx + 0.5, heightPx - 0.5 - cyPx) / fyPx;
        return Math.max(fxPx, fyPx) * (1 + xn * xn + yn * yn);
    }

    @Override
    public String toString() {
        return String.format("CameraModel[%dx%d, fx=%.3f, fy=%.3f, cx=%.3f, cy=%.3f]",
                widthPx, heightPx, fxPx, fyPx, cxPx, cyPx);
    }
}

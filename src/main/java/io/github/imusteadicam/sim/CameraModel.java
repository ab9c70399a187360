package io.github.imusteadicam.sim;

import io.github.imusteadicam.core.camera.CameraGeometry;

/**
 * Intrinsics of the simulated sensor: a pinhole, optionally behind a radial-tangential lens
 * ({@link #withRadialTangential}; OpenCV's model, written out here so that the simulator shares no lens
 * code with the core).
 *
 * <p>Camera frame: x right, y down, z forward (out of the lens), right-handed. Pixel (u, v): u to the
 * right, v down, (0, 0) the top-left pixel, pixel centres at integer coordinates (pixel i covers
 * [i - 0.5, i + 0.5)). Projection: {@code u = fx * X / Z + cx}, {@code v = fy * Y / Z + cy}.
 * The default principal point is the array centre, {@code cx = (W - 1) / 2}, {@code cy = (H - 1) / 2}.
 * With a lens, the pinhole point (x, y) = (X/Z, Y/Z) is seen at the distorted point
 * {@code x (1 + k1 r^2 + k2 r^4 + k3 r^6) + 2 p1 x y + p2 (r^2 + 2 x^2)} (and the same for y with p1, p2
 * swapped), r^2 = x^2 + y^2, before {@code u = fx xd + cx}.
 */
public final class CameraModel {
    /** DAVIS240 and DAVIS346 pixel pitch. */
    public static final double DAVIS_PIXEL_PITCH_UM = 18.5;
    /** The simulator's default lens: the project's one default ({@link CameraGeometry#DEFAULT_FOCAL_LENGTH_MM}). */
    public static final double DEFAULT_FOCAL_LENGTH_MM = CameraGeometry.DEFAULT_FOCAL_LENGTH_MM;
    /** The lens of the paper's experiments, which the paper's scenarios state ({@link SimulationPresets}). */
    public static final double PAPER_FOCAL_LENGTH_MM = 6.0;

    private final int widthPx;
    private final int heightPx;
    private final double fxPx;
    private final double fyPx;
    private final double cxPx;
    private final double cyPx;
    /** Lens coefficients k1, k2, p1, p2, k3; all zero for the pinhole. */
    private final double k1;
    private final double k2;
    private final double p1;
    private final double p2;
    private final double k3;

    public CameraModel(int widthPx, int heightPx, double fxPx, double fyPx, double cxPx, double cyPx) {
        this(widthPx, heightPx, fxPx, fyPx, cxPx, cyPx, 0, 0, 0, 0, 0);
    }

    private CameraModel(int widthPx, int heightPx, double fxPx, double fyPx, double cxPx, double cyPx,
                        double k1, double k2, double p1, double p2, double k3) {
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
        this.k1 = k1;
        this.k2 = k2;
        this.p1 = p1;
        this.p2 = p2;
        this.k3 = k3;
    }

    /** This camera behind a radial-tangential lens (OpenCV's k1, k2, p1, p2, k3). */
    public CameraModel withRadialTangential(double k1, double k2, double p1, double p2, double k3) {
        return new CameraModel(widthPx, heightPx, fxPx, fyPx, cxPx, cyPx, k1, k2, p1, p2, k3);
    }

    /** True when the lens distorts (any coefficient non-zero). */
    public boolean hasLensDistortion() {
        return k1 != 0 || k2 != 0 || p1 != 0 || p2 != 0 || k3 != 0;
    }

    /** The lens coefficients {k1, k2, p1, p2, k3}. */
    public double[] lensCoefficients() {
        return new double[] {k1, k2, p1, p2, k3};
    }

    /** Square pixels, centred principal point, {@code fx = fy = focal / pitch}. */
    public static CameraModel fromSensor(int widthPx, int heightPx, double pixelPitchUm, double focalLengthMm) {
        double fPx = focalLengthMm * 1000.0 / pixelPitchUm;
        return new CameraModel(widthPx, heightPx, fPx, fPx, (widthPx - 1) / 2.0, (heightPx - 1) / 2.0);
    }

    /** DAVIS240: 240 x 180 pixels of 18.5 um behind the default 4.5 mm lens (f = 243.24 px). */
    public static CameraModel davis240() {
        return fromSensor(240, 180, DAVIS_PIXEL_PITCH_UM, DEFAULT_FOCAL_LENGTH_MM);
    }

    /** DAVIS346: 346 x 260 pixels of 18.5 um behind the default 4.5 mm lens (f = 243.24 px). */
    public static CameraModel davis346() {
        return fromSensor(346, 260, DAVIS_PIXEL_PITCH_UM, DEFAULT_FOCAL_LENGTH_MM);
    }

    /** The paper's camera: a DAVIS240 behind a 6 mm lens (f = 324.32 px). */
    public static CameraModel paperDavis240() {
        return fromSensor(240, 180, DAVIS_PIXEL_PITCH_UM, PAPER_FOCAL_LENGTH_MM);
    }

    /** A DAVIS346 behind the paper's 6 mm lens (f = 324.32 px). */
    public static CameraModel paperDavis346() {
        return fromSensor(346, 260, DAVIS_PIXEL_PITCH_UM, PAPER_FOCAL_LENGTH_MM);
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

    /**
     * The bearing of pixel (u, v) (not normalised: z = 1) into {@code out[0..2]}: K^-1 (u, v, 1) for the
     * pinhole; behind a lens, the pinhole point that the lens maps to it, found by fixed-point iteration
     * x = (xd - tangential(x)) / radial(x) (NaN if that does not converge).
     */
    public void bearing(double uPx, double vPx, double[] out) {
        double xd = (uPx - cxPx) / fxPx;
        double yd = (vPx - cyPx) / fyPx;
        out[2] = 1;
        if (!hasLensDistortion()) {
            out[0] = xd;
            out[1] = yd;
            return;
        }
        double x = xd;
        double y = yd;
        for (int it = 0; it < 500; it++) {
            double r2 = x * x + y * y;
            double radial = 1 + k1 * r2 + k2 * r2 * r2 + k3 * r2 * r2 * r2;
            double tx = 2 * p1 * x * y + p2 * (r2 + 2 * x * x);
            double ty = p1 * (r2 + 2 * y * y) + 2 * p2 * x * y;
            double nx = (xd - tx) / radial;
            double ny = (yd - ty) / radial;
            boolean done = Math.abs(nx - x) + Math.abs(ny - y) < 1e-13;
            x = nx;
            y = ny;
            if (done) {
                out[0] = x;
                out[1] = y;
                return;
            }
        }
        out[0] = Double.NaN;
        out[1] = Double.NaN;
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
        if (!hasLensDistortion()) {
            out[0] = fxPx * x / z + cxPx; // the pinhole's arithmetic as it always was: simulated files stay bit-identical
            out[1] = fyPx * y / z + cyPx;
            return;
        }
        double xn = x / z;
        double yn = y / z;
        double r2 = xn * xn + yn * yn;
        double radial = 1 + k1 * r2 + k2 * r2 * r2 + k3 * r2 * r2 * r2;
        double xd = xn * radial + 2 * p1 * xn * yn + p2 * (r2 + 2 * xn * xn);
        double yd = yn * radial + p1 * (r2 + 2 * yn * yn) + 2 * p2 * xn * yn;
        out[0] = fxPx * xd + cxPx;
        out[1] = fyPx * yd + cyPx;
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
        return String.format("CameraModel[%dx%d, fx=%.3f, fy=%.3f, cx=%.3f, cy=%.3f%s]",
                widthPx, heightPx, fxPx, fyPx, cxPx, cyPx, hasLensDistortion() ? String.format(
                        ", k1=%.4f, k2=%.4f, p1=%.5f, p2=%.5f, k3=%.4f", k1, k2, p1, p2, k3) : "");
    }
}

package io.github.imusteadicam.sim;

/**
 * A texture on the plane z = {@code planeDistanceM} of the reference frame (the camera at t = 0).
 * The camera only rotates, so depth changes nothing in the image motion; it only sets how many metres
 * of texture a pixel sees. Rays that do not hit the plane in front see {@code outsideIntensity}.
 */
public final class PlanarScene {
    /** Cones that reach this close to the horizon (dz of a unit-z bearing) are never called uniform. */
    private static final double MIN_UNIFORM_DZ = 1e-3;
    /** Widening of a uniform-test box, relative to its distance from the camera: 1e-9 m per m. */
    private static final double UNIFORM_MARGIN = 1e-9;

    private final Texture texture;
    private final double planeDistanceM;
    private final double outsideIntensity;

    public PlanarScene(Texture texture, double planeDistanceM, double outsideIntensity) {
        if (!(planeDistanceM > 0)) {
            throw new IllegalArgumentException("plane distance must be > 0, got " + planeDistanceM);
        }
        this.texture = texture;
        this.planeDistanceM = planeDistanceM;
        this.outsideIntensity = outsideIntensity;
    }

    public Texture texture() {
        return texture;
    }

    public double planeDistanceM() {
        return planeDistanceM;
    }

    public double outsideIntensity() {
        return outsideIntensity;
    }

    /** Intensity seen along reference-frame direction (dx, dy, dz). */
    public double intensityAlong(double dx, double dy, double dz) {
        if (!(dz > 1e-9)) {
            return outsideIntensity;
        }
        double k = planeDistanceM / dz;
        return texture.intensity(dx * k, dy * k);
    }

    /**
     * The intensity seen along every direction inside the convex cone spanned by the four
     * reference-frame directions {@code dirs[3 c .. 3 c + 2]}, if it is one and the same double
     * ({@link Texture#uniformIntensity}), else NaN. All four must hit the plane well in front; the cone
     * meets the plane in the convex hull of their four hits, inside their bounding box, which is widened
     * by far more than the rounding of {@link #intensityAlong}.
     */
    public double uniformIntensityWithin(double[] dirs) {
        double xMin = Double.POSITIVE_INFINITY;
        double yMin = Double.POSITIVE_INFINITY;
        double xMax = Double.NEGATIVE_INFINITY;
        double yMax = Double.NEGATIVE_INFINITY;
        for (int c = 0; c < 4; c++) {
            double dz = dirs[3 * c + 2];
            if (!(dz > MIN_UNIFORM_DZ)) {
                return Double.NaN;
            }
            double k = planeDistanceM / dz;
            double x = dirs[3 * c] * k;
            double y = dirs[3 * c + 1] * k;
            xMin = Math.min(xMin, x);
            xMax = Math.max(xMax, x);
            yMin = Math.min(yMin, y);
            yMax = Math.max(yMax, y);
        }
        double margin = UNIFORM_MARGIN * (planeDistanceM + Math.max(Math.max(-xMin, xMax), Math.max(-yMin, yMax)));
        return texture.uniformIntensity(xMin - margin, yMin - margin, xMax + margin, yMax + margin);
    }
}

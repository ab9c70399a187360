package io.github.imusteadicam.sim;

/**
 * A texture on the plane z = {@code planeDistanceM} of the reference frame (the camera at t = 0).
 * The camera only rotates, so depth changes nothing in the image motion; it only sets how many metres
 * of texture a pixel sees. Rays that do not hit the plane in front see {@code outsideIntensity}.
 */
public final class PlanarScene {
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
}

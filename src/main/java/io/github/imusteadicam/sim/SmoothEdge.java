package io.github.imusteadicam.sim;

/** The anti-aliasing profile shared by the textures: a C1 ramp from 0 to 1 over one edge width. */
final class SmoothEdge {
    private SmoothEdge() {}

    /**
     * Coverage of a half-plane whose edge is {@code insideM} metres away (positive inside), blurred over
     * {@code widthM}: 0 at -width/2, 1 at +width/2, cubic smoothstep between.
     */
    static double coverage(double insideM, double widthM) {
        double u = insideM / widthM + 0.5;
        if (u <= 0) {
            return 0;
        }
        if (u >= 1) {
            return 1;
        }
        return u * u * (3 - 2 * u);
    }
}

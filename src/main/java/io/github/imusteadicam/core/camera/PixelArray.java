package io.github.imusteadicam.core.camera;

/** The one test of whether a pixel lies on the array, shared by the warp's bounds pass and the file writers. */
public final class PixelArray {
    private PixelArray() {}

    /** 1 when pixel (xPx, yPx) lies off the array [0, xMaxPx] x [0, yMaxPx], else 0; branch-free. */
    public static int offArray(int xPx, int yPx, int xMaxPx, int yMaxPx) {
        return (xPx | yPx | (xMaxPx - xPx) | (yMaxPx - yPx)) >>> 31;
    }
}

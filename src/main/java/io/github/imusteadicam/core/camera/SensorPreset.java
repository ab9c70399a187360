package io.github.imusteadicam.core.camera;

/** Pixel arrays of the event cameras users have: size and pixel pitch. */
public enum SensorPreset {
    DAVIS240(240, 180, 18.5),
    DAVIS346(346, 260, 18.5),
    DVXPLORER(640, 480, 9.0),
    DVXPLORER_LITE(320, 240, 18.0),
    DVS128(128, 128, 40.0);

    public final int widthPx;
    public final int heightPx;
    public final double pixelPitchUm;

    SensorPreset(int widthPx, int heightPx, double pixelPitchUm) {
        this.widthPx = widthPx;
        this.heightPx = heightPx;
        this.pixelPitchUm = pixelPitchUm;
    }

    /** The preset of this array size, or null (DVXplorer and DVXplorer Lite differ in size). */
    public static SensorPreset forSize(int widthPx, int heightPx) {
        for (SensorPreset p : values()) {
            if (p.widthPx == widthPx && p.heightPx == heightPx) {
                return p;
            }
        }
        return null;
    }

    /** A camera with this array behind a lens of the given focal length, principal point at the centre. */
    public CameraGeometry withLens(double focalLengthMm) {
        return CameraGeometry.fromLens(widthPx, heightPx, pixelPitchUm, focalLengthMm);
    }
}

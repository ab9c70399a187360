package io.github.imusteadicam.core.calibration;

import io.github.imusteadicam.core.StabilizerConfig;
import io.github.imusteadicam.core.camera.CameraGeometry;

/**
 * The parameters the self-calibration estimates, in the units and frames the stabilizer uses: gyro bias
 * per camera axis (deg/s, subtracted from the mapped gyro, as {@link StabilizerConfig#setBiasDegPerS}),
 * IMU delay (us, the sign of {@link StabilizerConfig#setImuDelayUs}), one focal length for both axes (px)
 * and the principal point (px).
 */
public record CalibrationParameters(double biasXDegPerS, double biasYDegPerS, double biasZDegPerS,
        double imuDelayUs, double focalPx, double cxPx, double cyPx) {

    /** The parameters a configuration holds now (fx taken as the one focal length). */
    public static CalibrationParameters of(StabilizerConfig c) {
        double[] b = c.biasDegPerS();
        CameraGeometry cam = c.camera();
        return new CalibrationParameters(b[0], b[1], b[2], c.imuDelayUs(), cam.fxPx(), cam.cxPx(), cam.cyPx());
    }

    /** A copy of {@code base} with these parameters in force. */
    public StabilizerConfig applyTo(StabilizerConfig base) {
        CameraGeometry cam = base.camera().withFocalLengths(focalPx, focalPx).withPrincipalPoint(cxPx, cyPx);
        return base.withCamera(cam).withBiasDegPerS(biasXDegPerS, biasYDegPerS, biasZDegPerS)
                .withImuDelayUs(Math.round(imuDelayUs));
    }

    /** Value number {@code i} in the order of {@link MotionCalibrator.Parameter}. */
    double get(int i) {
        return switch (i) {
            case 0 -> biasXDegPerS;
            case 1 -> biasYDegPerS;
            case 2 -> biasZDegPerS;
            case 3 -> imuDelayUs;
            case 4 -> focalPx;
            case 5 -> cxPx;
            case 6 -> cyPx;
            default -> throw new IndexOutOfBoundsException(i);
        };
    }

    static CalibrationParameters of(double[] v) {
        return new CalibrationParameters(v[0], v[1], v[2], v[3], v[4], v[5], v[6]);
    }

    double[] toArray() {
        return new double[] {biasXDegPerS, biasYDegPerS, biasZDegPerS, imuDelayUs, focalPx, cxPx, cyPx};
    }
}

package io.github.imusteadicam.jaer;

import io.github.imusteadicam.core.StabilizationMode;
import io.github.imusteadicam.core.StabilizerConfig;
import io.github.imusteadicam.core.camera.CameraGeometry;
import io.github.imusteadicam.core.camera.CameraProvenance;
import io.github.imusteadicam.core.camera.ParameterSource;
import io.github.imusteadicam.core.kinematics.IntegrationMethod;
import io.github.imusteadicam.core.warp.OffArrayPolicy;
import io.github.imusteadicam.core.warp.WarpModel;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;

/**
 * The filter's settings as plain values (what the GUI shows and the preferences store), their valid
 * ranges, and the core configuration they make. Kept apart from the filter so that the mapping from
 * GUI units (ms, float) to the core's (us, double) is testable without jAER.
 */
public final class SteadicamSettings {

    /** Closed range of a numeric property, in the property's own unit. */
    public record Range(double min, double max) {
        public boolean contains(double v) {
            return v >= min && v <= max;
        }

        public float clamp(float v) {
            if (Float.isNaN(v)) {
                return (float) min;
            }
            return (float) Math.max(min, Math.min(max, v));
        }

        public int clamp(int v) {
            return (int) Math.max(min, Math.min(max, v));
        }
    }

    /** Valid ranges of the numeric GUI properties, by property name. */
    public static final Map<String, Range> RANGES;

    static {
        Map<String, Range> m = new LinkedHashMap<>();
        m.put("tauPanTiltMs", new Range(0, 1e7)); // 0 = high-pass off
        m.put("tauRollMs", new Range(0, 1e7));
        m.put("resetLimitDeg", new Range(1, 1000));
        m.put("lensFocalLengthMm", new Range(0.5, 200));
        m.put("imuTimeOffsetMs", new Range(-100, 100));
        m.put("calibrationSamples", new Range(2, 100_000));
        m.put("bufferLimitMs", new Range(1, 1000));
        m.put("motionCalibrationSeconds", new Range(1, 10)); // Calibrate From Motion's collection
        RANGES = Collections.unmodifiableMap(m);
    }

    // the live view's mode and the one default lens, both from the core
    public float tauPanTiltMs = (float) StabilizationMode.VIEWER_DEFAULT.tauMs();
    public float tauRollMs = (float) StabilizationMode.VIEWER_DEFAULT.tauMs();
    public float resetLimitDeg = (float) StabilizationMode.VIEWER_DEFAULT.resetLimitDeg();
    public float lensFocalLengthMm = (float) CameraGeometry.DEFAULT_FOCAL_LENGTH_MM;
    public WarpModel warpModel = WarpModel.ROTATION;
    public IntegrationMethod integration = IntegrationMethod.QUATERNION;
    public float imuTimeOffsetMs = 0;
    public AxisPreset axisPreset = AxisPreset.JAER_IMUSAMPLE;
    public OffArrayPolicy offArrayPolicy = OffArrayPolicy.FLAG;
    public LateEventPolicy lateEvents = LateEventPolicy.AUTO;
    public float bufferLimitMs = 100;
    public int calibrationSamples = 1000;

    public SteadicamSettings copy() {
        SteadicamSettings s = new SteadicamSettings();
        s.tauPanTiltMs = tauPanTiltMs;
        s.tauRollMs = tauRollMs;
        s.resetLimitDeg = resetLimitDeg;
        s.lensFocalLengthMm = lensFocalLengthMm;
        s.warpModel = warpModel;
        s.integration = integration;
        s.imuTimeOffsetMs = imuTimeOffsetMs;
        s.axisPreset = axisPreset;
        s.offArrayPolicy = offArrayPolicy;
        s.lateEvents = lateEvents;
        s.bufferLimitMs = bufferLimitMs;
        s.calibrationSamples = calibrationSamples;
        return s;
    }

    /**
     * The camera of an array of {@code widthPx} x {@code heightPx} pixels of the given pitch (as the
     * chip reports it) behind the configured lens, principal point at the array centre.
     */
    public CameraGeometry camera(int widthPx, int heightPx, double pixelWidthUm, double pixelHeightUm) {
        double fxPx = lensFocalLengthMm * 1000.0 / pixelWidthUm;
        double fyPx = lensFocalLengthMm * 1000.0 / pixelHeightUm;
        return new CameraGeometry(widthPx, heightPx, fxPx, fyPx, (widthPx - 1) / 2.0, (heightPx - 1) / 2.0);
    }

    /**
     * The core configuration of these settings for a camera and a gyro bias (camera axes, deg/s). The
     * core always FLAGs off-array events here: the filter applies the DROP/FLAG policy itself, on the
     * jAER events.
     */
    public StabilizerConfig toConfig(CameraGeometry camera, double[] biasDegPerS) {
        StabilizerConfig c = new StabilizerConfig(camera)
                .setWarpModel(warpModel)
                .setIntegration(integration)
                .setOffArrayPolicy(OffArrayPolicy.FLAG)
                .setTauPanTiltMs(tauOrOff(tauPanTiltMs))
                .setTauRollMs(tauOrOff(tauRollMs))
                .setResetLimitDeg(resetLimitDeg)
                .setImuDelayUs(Math.round(imuTimeOffsetMs * 1000.0))
                .setAxisMapping(axisPreset.mapping());
        c.setBiasDegPerS(biasDegPerS[0], biasDegPerS[1], biasDegPerS[2]);
        return c;
    }

    /** jAER has no infinity in a text field: 0 ms means "no high-pass" (the transform never relaxes). */
    static double tauOrOff(float ms) {
        return ms <= 0 ? Double.POSITIVE_INFINITY : ms;
    }

    /**
     * Where the camera and bias these settings make come from: the lens is the user's once it differs
     * from the core's default; the bias is estimated once a still capture (CalibrateGyro) stored one.
     */
    public CameraProvenance provenance(boolean biasCalibrated) {
        ParameterSource focal = lensFocalLengthMm == (float) CameraGeometry.DEFAULT_FOCAL_LENGTH_MM
                ? ParameterSource.DEFAULT : ParameterSource.USER;
        return new CameraProvenance(focal, ParameterSource.DEFAULT,
                biasCalibrated ? ParameterSource.ESTIMATED : ParameterSource.DEFAULT, java.util.List.of());
    }

    public long bufferLimitUs() {
        return Math.round(bufferLimitMs * 1000.0);
    }
}

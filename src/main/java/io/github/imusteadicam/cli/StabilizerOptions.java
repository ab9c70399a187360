package io.github.imusteadicam.cli;

import io.github.imusteadicam.core.StabilizerConfig;
import io.github.imusteadicam.core.camera.CameraGeometry;
import io.github.imusteadicam.core.camera.SensorPreset;
import io.github.imusteadicam.core.imu.AxisMapping;
import io.github.imusteadicam.core.kinematics.IntegrationMethod;
import io.github.imusteadicam.core.warp.EventTiming;
import io.github.imusteadicam.core.warp.OffArrayPolicy;
import io.github.imusteadicam.core.warp.WarpModel;
import picocli.CommandLine.Option;

/** The stabilizer's parameters as command-line options, shared by every command that stabilizes. */
public final class StabilizerOptions {
    @Option(names = "--tau-ms", description = "high-pass time constant for pan and tilt, ms; 'inf' = off (default: ${DEFAULT-VALUE})",
            defaultValue = "1000")
    String tauMs;

    @Option(names = "--tau-roll-ms", description = "high-pass time constant for roll, ms; 'inf' = off (default: same as --tau-ms)")
    String tauRollMs;

    @Option(names = "--limit-deg", description = "saccade reset limit, degrees (default: ${DEFAULT-VALUE})", defaultValue = "30")
    double limitDeg;

    @Option(names = "--focal-mm", description = "lens focal length, mm; pixel pitch from the sensor (default: ${DEFAULT-VALUE})",
            defaultValue = "4.5")
    double focalMm;

    @Option(names = "--fx", description = "focal length x in pixels (overrides --focal-mm)")
    Double fxPx;

    @Option(names = "--fy", description = "focal length y in pixels (default: --fx)")
    Double fyPx;

    @Option(names = "--cx", description = "principal point x, px (default: array centre)")
    Double cxPx;

    @Option(names = "--cy", description = "principal point y, px (default: array centre)")
    Double cyPx;

    @Option(names = "--model", description = "warp model: ${COMPLETION-CANDIDATES} (default: ${DEFAULT-VALUE})", defaultValue = "ROTATION")
    WarpModel model;

    @Option(names = "--integration", description = "gyro integration: ${COMPLETION-CANDIDATES} (default: ${DEFAULT-VALUE})",
            defaultValue = "QUATERNION")
    IntegrationMethod integration;

    @Option(names = "--timing", description = "event timing: ${COMPLETION-CANDIDATES} (default: ${DEFAULT-VALUE})",
            defaultValue = "INTERPOLATED")
    EventTiming timing;

    @Option(names = "--imu-delay-ms", description = "how late the IMU timestamps are against the events, ms (default: ${DEFAULT-VALUE})",
            defaultValue = "0")
    double imuDelayMs;

    @Option(names = "--bias", split = ",", description = "gyro bias in camera axes x,y,z deg/s, e.g. --bias 2.0,0,0")
    double[] biasDegPerS;

    @Option(names = "--calibrate-from", description = "take the gyro bias from a still segment START:END in seconds from the "
            + "recording start, e.g. 0:0.5 (refused when the camera moved)")
    String calibrateFrom;

    @Option(names = "--off-array", description = "events warped off the array: ${COMPLETION-CANDIDATES} (default: ${DEFAULT-VALUE})",
            defaultValue = "DROP")
    OffArrayPolicy offArray;

    @Option(names = "--axes", description = "gyro axis preset (default: from the file format): IDENTITY, DAVIS_RAW, JAER_IMUSAMPLE, DV_AEDAT4")
    String axes;

    /** The configuration for a sensor of this size and pitch whose gyro axes the reader reports. */
    public StabilizerConfig toConfig(int widthPx, int heightPx, double pixelPitchUm, AxisMapping sourceAxes) {
        CameraGeometry cam = CameraGeometry.fromLens(widthPx, heightPx, pixelPitchUm, focalMm);
        if (fxPx != null) {
            cam = cam.withFocalLengths(fxPx, fyPx != null ? fyPx : fxPx);
        }
        if (cxPx != null || cyPx != null) {
            cam = cam.withPrincipalPoint(cxPx != null ? cxPx : cam.cxPx(), cyPx != null ? cyPx : cam.cyPx());
        }
        double tau = parseMs(tauMs, "--tau-ms");
        double tauRoll = tauRollMs == null ? tau : parseMs(tauRollMs, "--tau-roll-ms");
        StabilizerConfig c = new StabilizerConfig(cam)
                .setTauPanTiltMs(tau)
                .setTauRollMs(tauRoll)
                .setResetLimitDeg(limitDeg)
                .setWarpModel(model)
                .setIntegration(integration)
                .setTiming(timing)
                .setImuDelayUs(Math.round(imuDelayMs * 1000))
                .setOffArrayPolicy(offArray)
                .setAxisMapping(axes != null ? AxisMapping.preset(axes) : sourceAxes);
        if (biasDegPerS != null) {
            if (biasDegPerS.length != 3) {
                throw new IllegalArgumentException("--bias needs three values x,y,z, got " + biasDegPerS.length);
            }
            c.setBiasDegPerS(biasDegPerS[0], biasDegPerS[1], biasDegPerS[2]);
        }
        return c;
    }

    /**
     * The self-calibration's settings: a parameter the user set explicitly (--fx/--focal-mm, --cx/--cy,
     * --imu-delay-ms) is kept as given, not estimated.
     */
    public io.github.imusteadicam.core.calibration.MotionCalibrator.Settings calibrationSettings(
            picocli.CommandLine.ParseResult given) {
        boolean focal = !(given.hasMatchedOption("--fx") || given.hasMatchedOption("--fy")
                || given.hasMatchedOption("--focal-mm"));
        boolean centre = !(given.hasMatchedOption("--cx") || given.hasMatchedOption("--cy"));
        boolean delay = !given.hasMatchedOption("--imu-delay-ms");
        return io.github.imusteadicam.core.calibration.MotionCalibrator.Settings.defaults().withEstimated(delay, focal, centre);
    }

    /** Pixel pitch of a sensor of this size, from the presets (18.5 um when unknown). */
    public static double pitchForSize(int widthPx, int heightPx) {
        SensorPreset p = SensorPreset.forSize(widthPx, heightPx);
        return p != null ? p.pixelPitchUm : 18.5;
    }

    /** The --calibrate-from segment as {startUs, endUs} relative to the recording start, or null. */
    public long[] calibrationSegmentUs() {
        if (calibrateFrom == null) {
            return null;
        }
        String[] parts = calibrateFrom.split(":");
        if (parts.length != 2) {
            throw new IllegalArgumentException("--calibrate-from wants START:END in seconds, got '" + calibrateFrom + "'");
        }
        long a = Math.round(Double.parseDouble(parts[0]) * 1e6);
        long b = Math.round(Double.parseDouble(parts[1]) * 1e6);
        if (b <= a) {
            throw new IllegalArgumentException("--calibrate-from: END must be after START, got '" + calibrateFrom + "'");
        }
        return new long[] {a, b};
    }

    private static double parseMs(String s, String name) {
        if (s.equalsIgnoreCase("inf") || s.equalsIgnoreCase("off")) {
            return Double.POSITIVE_INFINITY;
        }
        try {
            return Double.parseDouble(s);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(name + " wants a number of ms or 'inf', got '" + s + "'");
        }
    }
}

package io.github.imusteadicam.core;

import io.github.imusteadicam.core.camera.CameraGeometry;
import io.github.imusteadicam.core.camera.LensDistortion;
import io.github.imusteadicam.core.imu.AxisMapping;
import io.github.imusteadicam.core.kinematics.IntegrationMethod;
import io.github.imusteadicam.core.warp.EventTiming;
import io.github.imusteadicam.core.warp.OffArrayPolicy;
import io.github.imusteadicam.core.warp.Rounding;
import io.github.imusteadicam.core.warp.WarpModel;

/**
 * Every setting of the stabilizer, validated as it is set. A {@link Stabilizer} takes a copy, so a
 * config can be edited and handed over again with {@link Stabilizer#configure}.
 * Defaults are the exact pipeline: ROTATION warp, QUATERNION integration, per-event interpolation,
 * rounding to the nearest pixel.
 */
public final class StabilizerConfig {
    private CameraGeometry camera;
    private LensDistortion lensDistortion = LensDistortion.NONE;
    private WarpModel warpModel = WarpModel.ROTATION;
    private IntegrationMethod integration = IntegrationMethod.QUATERNION;
    private EventTiming timing = EventTiming.INTERPOLATED;
    private Rounding rounding = Rounding.NEAREST;
    private OffArrayPolicy offArrayPolicy = OffArrayPolicy.DROP;
    private double tauPanTiltMs = 1000;
    private double tauRollMs = 1000;
    private double resetLimitDeg = 30;
    private long imuDelayUs;
    private AxisMapping axisMapping = AxisMapping.IDENTITY;
    private final double[] biasDegPerS = new double[3];
    private long maxExtrapolationUs = 5000;
    private long maxImuGapUs = 500_000;
    private int trackCapacity = 8192;
    private double maxTimingErrorPx = 0.1;

    public StabilizerConfig(CameraGeometry camera) {
        setCamera(camera);
    }

    public StabilizerConfig copy() {
        StabilizerConfig c = new StabilizerConfig(camera);
        c.lensDistortion = lensDistortion;
        c.warpModel = warpModel;
        c.integration = integration;
        c.timing = timing;
        c.rounding = rounding;
        c.offArrayPolicy = offArrayPolicy;
        c.tauPanTiltMs = tauPanTiltMs;
        c.tauRollMs = tauRollMs;
        c.resetLimitDeg = resetLimitDeg;
        c.imuDelayUs = imuDelayUs;
        c.axisMapping = axisMapping;
        System.arraycopy(biasDegPerS, 0, c.biasDegPerS, 0, 3);
        c.maxExtrapolationUs = maxExtrapolationUs;
        c.maxImuGapUs = maxImuGapUs;
        c.trackCapacity = trackCapacity;
        c.maxTimingErrorPx = maxTimingErrorPx;
        return c;
    }

    public CameraGeometry camera() {
        return camera;
    }

    public StabilizerConfig setCamera(CameraGeometry camera) {
        this.camera = java.util.Objects.requireNonNull(camera, "camera");
        return this;
    }

    public LensDistortion lensDistortion() {
        return lensDistortion;
    }

    /**
     * The camera's lens distortion (default {@link LensDistortion#NONE}, the pinhole camera). With one,
     * events are undistorted, warped and distorted again, so the output stays in sensor pixels.
     */
    public StabilizerConfig setLensDistortion(LensDistortion d) {
        this.lensDistortion = java.util.Objects.requireNonNull(d, "lensDistortion");
        return this;
    }

    public WarpModel warpModel() {
        return warpModel;
    }

    public StabilizerConfig setWarpModel(WarpModel m) {
        this.warpModel = java.util.Objects.requireNonNull(m, "warpModel");
        return this;
    }

    public IntegrationMethod integration() {
        return integration;
    }

    public StabilizerConfig setIntegration(IntegrationMethod m) {
        this.integration = java.util.Objects.requireNonNull(m, "integration");
        return this;
    }

    public EventTiming timing() {
        return timing;
    }

    public StabilizerConfig setTiming(EventTiming t) {
        this.timing = java.util.Objects.requireNonNull(t, "timing");
        return this;
    }

    public Rounding rounding() {
        return rounding;
    }

    public StabilizerConfig setRounding(Rounding r) {
        this.rounding = java.util.Objects.requireNonNull(r, "rounding");
        return this;
    }

    public OffArrayPolicy offArrayPolicy() {
        return offArrayPolicy;
    }

    public StabilizerConfig setOffArrayPolicy(OffArrayPolicy p) {
        this.offArrayPolicy = java.util.Objects.requireNonNull(p, "offArrayPolicy");
        return this;
    }

    public double tauPanTiltMs() {
        return tauPanTiltMs;
    }

    /** High-pass time constant for pan and tilt, ms; {@code Double.POSITIVE_INFINITY} turns it off. */
    public StabilizerConfig setTauPanTiltMs(double ms) {
        this.tauPanTiltMs = requirePositive(ms, "tauPanTiltMs");
        return this;
    }

    public double tauRollMs() {
        return tauRollMs;
    }

    /** High-pass time constant for roll, ms; {@code Double.POSITIVE_INFINITY} turns it off. */
    public StabilizerConfig setTauRollMs(double ms) {
        this.tauRollMs = requirePositive(ms, "tauRollMs");
        return this;
    }

    /** Both high-pass time constants to infinity: compensate the whole integrated rotation. */
    public StabilizerConfig setHighPassOff() {
        this.tauPanTiltMs = Double.POSITIVE_INFINITY;
        this.tauRollMs = Double.POSITIVE_INFINITY;
        return this;
    }

    public double resetLimitDeg() {
        return resetLimitDeg;
    }

    /** Saccade reset limit, degrees; {@code Double.POSITIVE_INFINITY} never resets. */
    public StabilizerConfig setResetLimitDeg(double deg) {
        this.resetLimitDeg = requirePositive(deg, "resetLimitDeg");
        return this;
    }

    public long imuDelayUs() {
        return imuDelayUs;
    }

    /**
     * How late IMU timestamps are relative to the motion they measure, us (the MPU-6150 gyro's filter
     * delays it by about 1.9 ms). Positive shifts the IMU earlier against the events.
     */
    public StabilizerConfig setImuDelayUs(long us) {
        if (Math.abs(us) > 1_000_000) {
            throw new IllegalArgumentException("IMU delay must be within +-1 s, got " + us + " us");
        }
        this.imuDelayUs = us;
        return this;
    }

    public AxisMapping axisMapping() {
        return axisMapping;
    }

    public StabilizerConfig setAxisMapping(AxisMapping m) {
        this.axisMapping = java.util.Objects.requireNonNull(m, "axisMapping");
        return this;
    }

    /** Gyro zero-rate offset per CAMERA axis (x, y, z), deg/s, subtracted from every sample. */
    public double[] biasDegPerS() {
        return biasDegPerS.clone();
    }

    public StabilizerConfig setBiasDegPerS(double x, double y, double z) {
        if (!Double.isFinite(x) || !Double.isFinite(y) || !Double.isFinite(z)) {
            throw new IllegalArgumentException("gyro bias must be finite");
        }
        biasDegPerS[0] = x;
        biasDegPerS[1] = y;
        biasDegPerS[2] = z;
        return this;
    }

    public long maxExtrapolationUs() {
        return maxExtrapolationUs;
    }

    /** How far past the newest IMU sample events are extrapolated before the transform is held, us. */
    public StabilizerConfig setMaxExtrapolationUs(long us) {
        if (us < 0) {
            throw new IllegalArgumentException("max extrapolation must be >= 0 us, got " + us);
        }
        this.maxExtrapolationUs = us;
        return this;
    }

    public long maxImuGapUs() {
        return maxImuGapUs;
    }

    /** IMU intervals longer than this are not integrated (the motion in them is unknown), us. */
    public StabilizerConfig setMaxImuGapUs(long us) {
        if (us <= 0) {
            throw new IllegalArgumentException("max IMU gap must be > 0 us, got " + us);
        }
        this.maxImuGapUs = us;
        return this;
    }

    public int trackCapacity() {
        return trackCapacity;
    }

    /** IMU samples of history kept for interpolating late events (8192 = 8 s at 1 kHz). */
    public StabilizerConfig setTrackCapacity(int n) {
        if (n < 2) {
            throw new IllegalArgumentException("track capacity must be >= 2, got " + n);
        }
        this.trackCapacity = n;
        return this;
    }

    public double maxTimingErrorPx() {
        return maxTimingErrorPx;
    }

    /**
     * The largest position error, at the array's corners, allowed for holding the interpolated
     * transform constant over a short piece of an IMU interval instead of recomputing it for every
     * event (px, default 0.1). The pieces are as long as this allows; a smaller value makes more,
     * shorter pieces. Sub-pixel output (warpSubPixel) is always interpolated per event.
     */
    public StabilizerConfig setMaxTimingErrorPx(double px) {
        if (!(px >= 1e-4 && px <= 1)) {
            throw new IllegalArgumentException("max timing error must be within [0.0001, 1] px, got " + px);
        }
        this.maxTimingErrorPx = px;
        return this;
    }

    private static double requirePositive(double v, String name) {
        if (!(v > 0)) {
            throw new IllegalArgumentException(name + " must be > 0 (infinity = off), got " + v);
        }
        return v;
    }
}

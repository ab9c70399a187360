package io.github.imusteadicam.jaer;

import com.jogamp.opengl.GLAutoDrawable;
import io.github.imusteadicam.core.Stabilizer;
import io.github.imusteadicam.core.StabilizerConfig;
import io.github.imusteadicam.core.camera.CameraGeometry;
import io.github.imusteadicam.core.camera.CameraProvenance;
import io.github.imusteadicam.core.imu.GyroCalibration;
import io.github.imusteadicam.core.kinematics.IntegrationMethod;
import io.github.imusteadicam.core.warp.Homography;
import io.github.imusteadicam.core.warp.OffArrayPolicy;
import io.github.imusteadicam.core.warp.WarpModel;
import java.beans.PropertyChangeEvent;
import java.util.Locale;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.function.Consumer;
import java.util.logging.Level;
import net.sf.jaer.Description;
import net.sf.jaer.DevelopmentStatus;
import net.sf.jaer.Help;
import net.sf.jaer.Preferred;
import net.sf.jaer.chip.AEChip;
import net.sf.jaer.event.BasicEvent;
import net.sf.jaer.event.EventPacket;
import net.sf.jaer.event.ImuPacket;
import net.sf.jaer.event.PacketType;
import net.sf.jaer.eventprocessing.EventFilter2D;
import net.sf.jaer.graphics.FrameAnnotater;

/**
 * jAER filter: electronic stabilization of DVS events against camera rotation with the camera's gyro
 * (Delbruck, Villanueva, Longinotti, ISCAS 2014), driving the project's core {@link Stabilizer}.
 *
 * <p>A thin adapter: {@link PacketStabilizer} moves packets in and out of the core, {@link
 * SteadicamSettings} maps the GUI properties to the core's configuration, {@link TransformOverlay}
 * draws. Threads: jAER filters on its viewer thread and draws on the GL thread, and the GUI calls
 * setters and buttons on the Swing thread. Setters only record values and mark the configuration
 * dirty; buttons queue commands; both are applied on the filtering thread at the start of the next
 * packet. Drawing reads one immutable {@link OverlaySnapshot} through a volatile field.
 */
@Description("Gyro stabilization of DVS events: per-event timing, exact rotation model, checked calibration (IMU Steadicam)")
@DevelopmentStatus(DevelopmentStatus.Status.Experimental)
@Help("<html><b>IMU Steadicam</b> removes the image motion caused by camera rotation, using the DAVIS camera's gyro."
        + "<ul><li>Set <i>lensFocalLengthMm</i> to your lens (the pixel pitch comes from the chip).</li>"
        + "<li>Hold the camera still and press <i>CalibrateGyro</i> once: it measures the gyro's zero-rate offset and"
        + " refuses if the camera moved.</li>"
        + "<li><i>lateEvents</i>: AUTO (default) adds no latency while the IMU comes first (live cameras, AEDAT-2/3 files)"
        + " and buffers once the IMU comes after the events (AEDAT-4 files); EXTRAPOLATE never waits; BUFFER always"
        + " waits for the IMU (up to one slice of latency) and interpolates every event.</li></ul>"
        + "The red rectangle is the camera's current view in the stabilized image; it relaxes back with the tau"
        + " time constants. See docs/jaer.md of the project for every property.</html>")
public class ImuSteadicam extends EventFilter2D implements FrameAnnotater {

    private static final String G_LENS = "Lens and IMU", G_MOTION = "Transform", G_EVENTS = "Events",
            G_CALIBRATION = "Calibration";

    private final SteadicamSettings settings = new SteadicamSettings(); // guarded by itself
    private final float[] storedBiasDegPerS = new float[3];
    private volatile boolean coreDirty = true;
    private volatile boolean policyDirty = true;
    private final ConcurrentLinkedQueue<Consumer<PacketStabilizer>> commands = new ConcurrentLinkedQueue<>();

    // filtering thread only
    private PacketStabilizer engine;
    private int engineSizeX;
    private int engineSizeY;
    private boolean calibrationRunning;
    private String calibrationText = "not calibrated";
    private String lastLoggedState = "";

    /** The state's sentence, made once per change of state (formatting it per packet cost ns per event). */
    private volatile String stateText = "waiting for events";
    private volatile boolean stabilizing;
    /** What the annotation needs, copied per packet; the annotation (GL thread) draws from it. */
    private volatile OverlayInputs overlayInputs;

    private record OverlayInputs(double[] h, int widthPx, int heightPx, String firstLine, String calibrationLine,
                                 boolean stabilizing) {
    }
    private final TransformOverlay overlay = new TransformOverlay();

    public ImuSteadicam(AEChip chip) {
        super(chip);
        SteadicamSettings d = new SteadicamSettings();
        settings.tauPanTiltMs = getFloat("tauPanTiltMs", d.tauPanTiltMs);
        settings.tauRollMs = getFloat("tauRollMs", d.tauRollMs);
        settings.resetLimitDeg = getFloat("resetLimitDeg", d.resetLimitDeg);
        settings.lensFocalLengthMm = getFloat("lensFocalLengthMm", d.lensFocalLengthMm);
        settings.warpModel = getEnum("warpModel", WarpModel.class, d.warpModel);
        settings.integration = getEnum("integration", IntegrationMethod.class, d.integration);
        settings.imuTimeOffsetMs = getFloat("imuTimeOffsetMs", d.imuTimeOffsetMs);
        settings.axisPreset = getEnum("axisPreset", AxisPreset.class, d.axisPreset);
        settings.offArrayPolicy = getEnum("offArrayPolicy", OffArrayPolicy.class, d.offArrayPolicy);
        settings.lateEvents = getEnum("lateEvents", LateEventPolicy.class, d.lateEvents);
        settings.bufferLimitMs = getFloat("bufferLimitMs", d.bufferLimitMs);
        settings.calibrationSamples = getInt("calibrationSamples", d.calibrationSamples);
        storedBiasDegPerS[0] = getFloat("gyroBiasXDegPerS", 0f);
        storedBiasDegPerS[1] = getFloat("gyroBiasYDegPerS", 0f);
        storedBiasDegPerS[2] = getFloat("gyroBiasZDegPerS", 0f);
        if (storedBiasDegPerS[0] != 0 || storedBiasDegPerS[1] != 0 || storedBiasDegPerS[2] != 0) {
            calibrationText = String.format(Locale.ROOT, "stored gyro bias (%.3f, %.3f, %.3f) deg/s",
                    storedBiasDegPerS[0], storedBiasDegPerS[1], storedBiasDegPerS[2]);
        }

        setPropertyTooltip(G_LENS, "lensFocalLengthMm", "focal length of the lens in mm; the pixel pitch comes from the chip "
                + "(DAVIS240/346: 18.5 um). Wrong values leave a residual motion proportional to the rotation.");
        setPropertyTooltip(G_LENS, "axisPreset", "how the gyro axes map to the camera: JAER_IMUSAMPLE for jAER's IMUSample "
                + "(tilt, pan, roll, already sign-corrected); the others are for diagnosing wrong axes");
        setPropertyTooltip(G_LENS, "imuTimeOffsetMs", "how much later the IMU timestamps are than the motion they measure, ms "
                + "(the MPU-6150's gyro filter delays about 1.9 ms); positive shifts the IMU earlier");
        setPropertyTooltip(G_MOTION, "tauPanTiltMs", "high-pass time constant of pan and tilt, ms: the transform relaxes to the "
                + "current view with this time constant; 0 = never relax");
        setPropertyTooltip(G_MOTION, "tauRollMs", "high-pass time constant of roll, ms; 0 = never relax");
        setPropertyTooltip(G_MOTION, "resetLimitDeg", "when an angle exceeds this many degrees, the transform jumps back to zero");
        setPropertyTooltip(G_MOTION, "warpModel", "ROTATION: exact image of a camera rotation (K R K^-1); PAPER: the paper's "
                + "small-angle model (roll rotation plus pan/tilt translation)");
        setPropertyTooltip(G_MOTION, "integration", "QUATERNION: 3-D integration on the rotation group; PER_AXIS: the paper's "
                + "per-axis sums (exact only for one axis at a time)");
        setPropertyTooltip(G_MOTION, "resetTransform", "set the transform back to zero (the view as it is now)");
        setPropertyTooltip(G_EVENTS, "offArrayPolicy", "events warped off the pixel array: FLAG marks them filtered out (later "
                + "filters skip them), DROP removes them from the output packet; both are counted");
        setPropertyTooltip(G_EVENTS, "lateEvents", "events newer than the newest IMU sample: AUTO extrapolates while the IMU comes "
                + "with or before the events and buffers once IMU is seen arriving more than 3 ms after the events it covers "
                + "(AEDAT-4 playback); EXTRAPOLATE warps them at once with the "
                + "last IMU interval extrapolated (no added latency, up to 5 ms ahead); BUFFER holds them until the next IMU "
                + "sample arrives and interpolates (adds up to one time slice of latency, memory bounded)");
        setPropertyTooltip(G_EVENTS, "bufferLimitMs", "BUFFER: events older than this (event time) are released even without IMU, ms");
        setPropertyTooltip(G_CALIBRATION, "calibrationSamples", "number of gyro samples averaged by CalibrateGyro (1000 = 1 s at 1 kHz)");
        setPropertyTooltip(G_CALIBRATION, "calibrateGyro", "hold the camera still and press: measures the gyro zero-rate offset over "
                + "calibrationSamples samples, refused with a message if the camera moved; stored in the preferences");
        setPropertyTooltip(G_CALIBRATION, "eraseCalibration", "forget the gyro offset (set it to zero)");
    }

    private <T extends Enum<T>> T getEnum(String key, Class<T> type, T def) {
        String v = getString(key, def.name());
        try {
            return Enum.valueOf(type, v);
        } catch (IllegalArgumentException e) {
            log.warning("ImuSteadicam: ignoring stored " + key + "=" + v + ", using " + def);
            return def;
        }
    }

    // ---- jAER hooks -------------------------------------------------------------------------------

    @Override
    public boolean accepts(PacketType type) {
        return type == PacketType.POLARITY || (type != null && type.isImu());
    }

    @Override
    public ImuPacket processImu(ImuPacket in) {
        if (in == null || !prepare()) {
            return in;
        }
        engine.addImu(in);
        afterPacket();
        return in;
    }

    @Override
    public EventPacket<? extends BasicEvent> filterPacket(EventPacket<? extends BasicEvent> in) {
        if (in == null || !prepare()) {
            return in;
        }
        EventPacket<? extends BasicEvent> result = engine.stabilize(in, this::ownOutputPacket);
        afterPacket();
        return result;
    }

    @SuppressWarnings("unchecked")
    private EventPacket<? extends BasicEvent> ownOutputPacket(EventPacket<? extends BasicEvent> in) {
        checkOutputPacketEventType(in);
        return (EventPacket<? extends BasicEvent>) out;
    }

    @Override
    public void resetFilter() {
        commands.add(PacketStabilizer::reset);
    }

    @Override
    public void initFilter() {
        maybeAddListeners(chip);
        coreDirty = true;
    }

    /** jAER's rewind, reposition, timestamp-reset and file-open notifications reset the transform. */
    @Override
    public void propertyChange(PropertyChangeEvent evt) {
        String name = evt == null ? null : evt.getPropertyName();
        if (name == null) {
            return;
        }
        super.propertyChange(evt);
        switch (name) {
            case "rewound", "respositioned", "timestampsReset", "fileopen" -> resetFilter();
            default -> {
            }
        }
    }

    @Override
    public void annotate(GLAutoDrawable drawable) {
        if (!isAnnotationEnabled()) {
            return;
        }
        overlay.draw(drawable, snapshot(), chip.getSizeX(), chip.getSizeY());
    }

    @Override
    public synchronized void cleanup() {
        super.cleanup();
        overlay.dispose();
    }

    // ---- filtering-thread plumbing ----------------------------------------------------------------

    /** Builds or reconfigures the core and runs queued commands; false when the chip has no size yet. */
    private boolean prepare() {
        int w = chip.getSizeX();
        int h = chip.getSizeY();
        if (w <= 0 || h <= 0) {
            return false;
        }
        if (engine == null || coreDirty || w != engineSizeX || h != engineSizeY) {
            coreDirty = false;
            SteadicamSettings s;
            synchronized (settings) {
                s = settings.copy();
            }
            CameraGeometry camera = s.camera(w, h, pitchUm(chip.getPixelWidthUm()), pitchUm(chip.getPixelHeightUm()));
            double[] bias = engine != null ? engine.stabilizer().biasDegPerS()
                    : new double[] {storedBiasDegPerS[0], storedBiasDegPerS[1], storedBiasDegPerS[2]};
            StabilizerConfig config = s.toConfig(camera, bias);
            if (engine == null) {
                engine = new PacketStabilizer(new Stabilizer(config));
            } else {
                engine.stabilizer().configure(config); // keeps the calibration: its bias is in the config
            }
            engineSizeX = w;
            engineSizeY = h;
            policyDirty = true;
        }
        if (policyDirty) {
            policyDirty = false;
            SteadicamSettings s;
            synchronized (settings) {
                s = settings.copy();
            }
            engine.setChip(h, chip.getEventExtractor());
            engine.setPolicies(s.offArrayPolicy, s.lateEvents, s.bufferLimitUs());
        }
        Consumer<PacketStabilizer> c;
        while ((c = commands.poll()) != null) {
            c.accept(engine);
        }
        maybeAddListeners(chip);
        return true;
    }

    /** jAER's plain AEChip reports 10 um; a zero or negative pitch would make no camera. */
    private static double pitchUm(float um) {
        return um > 0 ? um : 10.0;
    }

    private void afterPacket() {
        Stabilizer stab = engine.stabilizer();
        if (calibrationRunning && !stab.isCalibrating()) {
            calibrationRunning = false;
            GyroCalibration r = stab.lastCalibration();
            if (r != null) {
                calibrationText = r.message();
                if (r.accepted()) {
                    double[] b = stab.biasDegPerS();
                    storeBias(b);
                    log.info("ImuSteadicam: " + r.message());
                } else {
                    log.warning("ImuSteadicam: " + r.message());
                }
            }
        }
        String state = engine.presence.noImu() ? "noImu" : stab.hasImu() ? "stabilizing" : "waiting";
        if (!state.equals(lastLoggedState)) {
            lastLoggedState = state;
            String text = switch (state) {
                case "noImu" -> engine.presence.message(chip.getClass().getSimpleName());
                case "waiting" -> "waiting for IMU samples (events pass unchanged until the first)";
                default -> "stabilizing";
            };
            stateText = text;
            log.log(state.equals("noImu") ? Level.WARNING : Level.INFO, "ImuSteadicam: " + text);
        }
        stabilizing = state.equals("stabilizing");
        String text = stateText;
        // Only a copy of the transform here: the overlay's geometry is made when it is drawn.
        double[] h = new double[9];
        stab.currentTransform(h);
        String cal = stab.isCalibrating()
                ? String.format(Locale.ROOT, "calibrating gyro: %.0f %% (keep the camera still)", 100 * stab.calibrationProgress())
                : calibrationText;
        overlayInputs = new OverlayInputs(h, engineSizeX, engineSizeY,
                stabilizing ? "IMU Steadicam: stabilizing" : "IMU Steadicam: " + text, cal, stabilizing);
    }

    private void storeBias(double[] b) {
        for (int i = 0; i < 3; i++) {
            storedBiasDegPerS[i] = (float) b[i];
        }
        putFloat("gyroBiasXDegPerS", storedBiasDegPerS[0]);
        putFloat("gyroBiasYDegPerS", storedBiasDegPerS[1]);
        putFloat("gyroBiasZDegPerS", storedBiasDegPerS[2]);
    }

    /** The snapshot the annotation draws, made from the last packet's overlay inputs. */
    OverlaySnapshot snapshot() {
        OverlayInputs in = overlayInputs;
        if (in == null) {
            return OverlaySnapshot.EMPTY;
        }
        int w = in.widthPx();
        int h = in.heightPx();
        double[] p = new double[2];
        float[] cx = new float[4];
        float[] cy = new float[4];
        double[][] corners = {{-0.5, -0.5}, {w - 0.5, -0.5}, {w - 0.5, h - 0.5}, {-0.5, h - 0.5}};
        for (int i = 0; i < 4; i++) {
            Homography.map(in.h(), corners[i][0], corners[i][1], p);
            cx[i] = (float) (p[0] + 0.5); // core pixel centres are integers; jAER pixel x covers [x, x+1]
            cy[i] = (float) (h - 0.5 - p[1]); // y down -> jAER y up
        }
        double u0 = (w - 1) / 2.0;
        double v0 = (h - 1) / 2.0;
        Homography.map(in.h(), u0, v0, p);
        float mx = (float) (p[0] + 0.5);
        float my = (float) (h - 0.5 - p[1]);
        Homography.map(in.h(), u0 + w / 2.0, v0, p);
        float ax = (float) (p[0] + 0.5);
        float ay = (float) (h - 0.5 - p[1]);
        return new OverlaySnapshot(cx, cy, mx, my, ax, ay, new String[] {in.firstLine(), in.calibrationLine()}, in.stabilizing());
    }

    /** The packet engine (filtering thread; for tests). */
    PacketStabilizer engine() {
        return engine;
    }

    /** What the filter is doing, in one sentence: stabilizing with counts, waiting for IMU, or passing through and why. */
    public String getStatus() {
        PacketStabilizer e = engine;
        // The counts are read from the filtering thread's engine as they are: fine for a status line.
        if (!stabilizing || e == null) {
            return stateText;
        }
        double[] b = e.stabilizer().biasDegPerS();
        boolean calibrated = b[0] != 0 || b[1] != 0 || b[2] != 0;
        CameraProvenance sources;
        synchronized (settings) {
            sources = settings.provenance(calibrated);
        }
        return "stabilizing: " + e.summary() + "; " + sources.describe(e.stabilizer().config(), chip.getPixelWidthUm());
    }

    // ---- GUI properties ---------------------------------------------------------------------------

    private void changed(String prop, Object old, Object now, boolean core) {
        if (core) {
            coreDirty = true;
        } else {
            policyDirty = true;
        }
        getSupport().firePropertyChange(prop, old, now);
    }

    private float clamp(String prop, float v) {
        return SteadicamSettings.RANGES.get(prop).clamp(v);
    }

    @Preferred
    public float getTauPanTiltMs() {
        return settings.tauPanTiltMs;
    }

    @Preferred
    public void setTauPanTiltMs(float ms) {
        float v = clamp("tauPanTiltMs", ms);
        float old;
        synchronized (settings) {
            old = settings.tauPanTiltMs;
            settings.tauPanTiltMs = v;
        }
        putFloat("tauPanTiltMs", v);
        changed("tauPanTiltMs", old, v, true);
    }

    public float getTauRollMs() {
        return settings.tauRollMs;
    }

    public void setTauRollMs(float ms) {
        float v = clamp("tauRollMs", ms);
        float old;
        synchronized (settings) {
            old = settings.tauRollMs;
            settings.tauRollMs = v;
        }
        putFloat("tauRollMs", v);
        changed("tauRollMs", old, v, true);
    }

    public float getResetLimitDeg() {
        return settings.resetLimitDeg;
    }

    public void setResetLimitDeg(float deg) {
        float v = clamp("resetLimitDeg", deg);
        float old;
        synchronized (settings) {
            old = settings.resetLimitDeg;
            settings.resetLimitDeg = v;
        }
        putFloat("resetLimitDeg", v);
        changed("resetLimitDeg", old, v, true);
    }

    @Preferred
    public float getLensFocalLengthMm() {
        return settings.lensFocalLengthMm;
    }

    @Preferred
    public void setLensFocalLengthMm(float mm) {
        float v = clamp("lensFocalLengthMm", mm);
        float old;
        synchronized (settings) {
            old = settings.lensFocalLengthMm;
            settings.lensFocalLengthMm = v;
        }
        putFloat("lensFocalLengthMm", v);
        changed("lensFocalLengthMm", old, v, true);
    }

    public WarpModel getWarpModel() {
        return settings.warpModel;
    }

    public void setWarpModel(WarpModel m) {
        if (m == null) {
            return;
        }
        WarpModel old;
        synchronized (settings) {
            old = settings.warpModel;
            settings.warpModel = m;
        }
        putString("warpModel", m.name());
        changed("warpModel", old, m, true);
    }

    public IntegrationMethod getIntegration() {
        return settings.integration;
    }

    public void setIntegration(IntegrationMethod m) {
        if (m == null) {
            return;
        }
        IntegrationMethod old;
        synchronized (settings) {
            old = settings.integration;
            settings.integration = m;
        }
        putString("integration", m.name());
        changed("integration", old, m, true);
    }

    public float getImuTimeOffsetMs() {
        return settings.imuTimeOffsetMs;
    }

    public void setImuTimeOffsetMs(float ms) {
        float v = clamp("imuTimeOffsetMs", ms);
        float old;
        synchronized (settings) {
            old = settings.imuTimeOffsetMs;
            settings.imuTimeOffsetMs = v;
        }
        putFloat("imuTimeOffsetMs", v);
        changed("imuTimeOffsetMs", old, v, true);
    }

    public AxisPreset getAxisPreset() {
        return settings.axisPreset;
    }

    public void setAxisPreset(AxisPreset p) {
        if (p == null) {
            return;
        }
        AxisPreset old;
        synchronized (settings) {
            old = settings.axisPreset;
            settings.axisPreset = p;
        }
        putString("axisPreset", p.name());
        changed("axisPreset", old, p, true);
    }

    public OffArrayPolicy getOffArrayPolicy() {
        return settings.offArrayPolicy;
    }

    public void setOffArrayPolicy(OffArrayPolicy p) {
        if (p == null) {
            return;
        }
        OffArrayPolicy old;
        synchronized (settings) {
            old = settings.offArrayPolicy;
            settings.offArrayPolicy = p;
        }
        putString("offArrayPolicy", p.name());
        changed("offArrayPolicy", old, p, false);
    }

    @Preferred
    public LateEventPolicy getLateEvents() {
        return settings.lateEvents;
    }

    @Preferred
    public void setLateEvents(LateEventPolicy p) {
        if (p == null) {
            return;
        }
        LateEventPolicy old;
        synchronized (settings) {
            old = settings.lateEvents;
            settings.lateEvents = p;
        }
        putString("lateEvents", p.name());
        changed("lateEvents", old, p, false);
    }

    public float getBufferLimitMs() {
        return settings.bufferLimitMs;
    }

    public void setBufferLimitMs(float ms) {
        float v = clamp("bufferLimitMs", ms);
        float old;
        synchronized (settings) {
            old = settings.bufferLimitMs;
            settings.bufferLimitMs = v;
        }
        putFloat("bufferLimitMs", v);
        changed("bufferLimitMs", old, v, false);
    }

    public int getCalibrationSamples() {
        return settings.calibrationSamples;
    }

    public void setCalibrationSamples(int n) {
        int v = SteadicamSettings.RANGES.get("calibrationSamples").clamp(n);
        int old;
        synchronized (settings) {
            old = settings.calibrationSamples;
            settings.calibrationSamples = v;
        }
        putInt("calibrationSamples", v);
        getSupport().firePropertyChange("calibrationSamples", old, v);
    }

    /** The stored gyro bias per camera axis (x, y, z), deg/s. */
    public float[] getGyroBiasDegPerS() {
        return storedBiasDegPerS.clone();
    }

    // ---- buttons ----------------------------------------------------------------------------------

    /** Starts the stillness-checked zero-rate capture; the result shows in the annotation and status. */
    @Preferred
    public void doCalibrateGyro() {
        int n = getCalibrationSamples();
        commands.add(e -> {
            e.stabilizer().startCalibration(n);
            calibrationRunning = true;
            calibrationText = "calibrating gyro: keep the camera still";
        });
    }

    public void doEraseCalibration() {
        commands.add(e -> {
            e.stabilizer().cancelCalibration();
            calibrationRunning = false;
            e.stabilizer().setBiasDegPerS(0, 0, 0);
            storeBias(new double[3]);
            calibrationText = "calibration erased: gyro bias (0, 0, 0)";
        });
    }

    @Preferred
    public void doResetTransform() {
        commands.add(e -> e.stabilizer().reset());
    }
}

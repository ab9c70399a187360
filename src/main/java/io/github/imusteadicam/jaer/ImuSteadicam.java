package io.github.imusteadicam.jaer;

import com.jogamp.opengl.GLAutoDrawable;
import io.github.imusteadicam.core.Stabilizer;
import io.github.imusteadicam.core.StabilizerConfig;
import io.github.imusteadicam.core.calibration.CameraCalibration;
import io.github.imusteadicam.core.calibration.MotionCalibration;
import io.github.imusteadicam.core.calibration.ParameterEstimate;
import io.github.imusteadicam.core.camera.CameraGeometry;
import io.github.imusteadicam.core.camera.CameraProvenance;
import io.github.imusteadicam.core.camera.ParameterSource;
import io.github.imusteadicam.core.imu.GyroCalibration;
import io.github.imusteadicam.core.kinematics.IntegrationMethod;
import io.github.imusteadicam.core.warp.Homography;
import io.github.imusteadicam.core.warp.OutputMode;
import io.github.imusteadicam.core.warp.WarpModel;
import java.beans.PropertyChangeEvent;
import java.io.IOException;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;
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
@Help("<html><b>IMU Steadicam</b> removes from the DVS events the image motion that rotating the camera causes, using"
        + " the camera's gyro: every event is moved to where it would have been seen without the rotation since the"
        + " reference view, with the orientation at its own timestamp. The method is that of T. Delbruck, V. Villanueva"
        + " and L. Longinotti, <i>Integration of dynamic vision sensor with inertial measurement unit for electronically"
        + " stabilized event-based vision</i>, ISCAS 2014 (jAER's Steadicam filter), with the exact rotation model."
        + "<h3>Use</h3><ol>"
        + "<li>Set <i>lensFocalLengthMm</i> to the lens on the camera (the pixel pitch comes from the chip).</li>"
        + "<li>Calibrate the gyro once per camera: put the camera down so that it does not move, press <i>Calibrate"
        + " Gyro</i> and wait about a second (<i>calibrationSamples</i> gyro samples). The overlay and <i>status</i> show"
        + " the progress and the result; if the camera moved, the calibration is refused with the measured motion. The"
        + " offset is stored with the chip's preferences; the <i>Defaults</i> button keeps it, <i>Erase Calibration</i>"
        + " forgets it.</li>"
        + "<li>Or calibrate from motion, with no still part needed: press <i>Calibrate From Motion</i> and move the camera"
        + " (pan, tilt and roll over a textured scene) for <i>motionCalibrationSeconds</i>. The gyro bias, the IMU delay"
        + " and, where the motion shows them, the focal length and centre are estimated in the background, applied only"
        + " if they sharpen the view, and stored. A DV calibration file (dv-processing's JSON or DV's XML) can be loaded"
        + " instead with <i>Load Calibration File</i>.</li>"
        + "<li>Move the camera: the red rectangle is the camera's current view in the stabilized image. It relaxes back"
        + " to the live view with <i>tauPanTiltMs</i> and <i>tauRollMs</i> and jumps back when an angle exceeds"
        + " <i>resetLimitDeg</i>; <i>Reset Transform</i> does it at once.</li></ol>"
        + "<h3>Good to know</h3><ul>"
        + "<li><i>lateEvents</i>: AUTO (the default) adds no latency while the IMU comes first (live cameras, AEDAT-2/3"
        + " files) and waits for the IMU once it comes after the events (AEDAT-4 files).</li>"
        + "<li>Events moved off the pixel array are flagged (later filters skip them) or dropped: <i>offArrayPolicy</i>.</li>"
        + "<li><i>showOverlay</i> and <i>showOverlayText</i> switch the drawing and its text off.</li>"
        + "<li>The image moves twice as much instead of standing still: the gyro axes do not match the camera;"
        + " try another <i>axisPreset</i>.</li></ul>"
        + "Every property has a tooltip. Project, documentation and the command-line tool for recorded files: "
        + "<a href=\"" + ImuSteadicam.PROJECT_URL + "\">" + ImuSteadicam.PROJECT_URL + "</a></html>")
public class ImuSteadicam extends EventFilter2D implements FrameAnnotater {

    /** Where the project lives (shown in the help). */
    public static final String PROJECT_URL = "https://github.com/imusteadicam/imu-steadicam";

    private static final String G_LENS = "Lens and IMU", G_MOTION = "Transform", G_EVENTS = "Events",
            G_CALIBRATION = "Calibration", G_DISPLAY = "Display";

    /** The settings in force (an immutable value): replaced under {@link #settingsLock}, read as they are. */
    private volatile SteadicamSettings settings = new SteadicamSettings();
    private final Object settingsLock = new Object();
    private final float[] storedBiasDegPerS = new float[3];
    private volatile boolean coreDirty = true;
    private volatile boolean policyDirty = true;
    private final ConcurrentLinkedQueue<Consumer<PacketStabilizer>> commands = new ConcurrentLinkedQueue<>();

    // filtering thread only
    private PacketStabilizer engine;
    private int engineSizeX;
    private int engineSizeY;
    private String calibrationText = "not calibrated";
    /** The camera calibration over the settings (file or motion estimate); outside Defaults. */
    private final CameraCalibrationInForce cameraCalibration;
    /** The calibration file's path as the GUI shows it (the calibration itself is in {@link #cameraCalibration}). */
    private volatile String calibrationFile = "";
    private volatile float motionCalibrationSeconds;
    private String lastLoggedState = "";

    /** The state's sentence, made once per change of state (formatting it per packet cost ns per event). */
    private volatile String stateText = "waiting for events";
    private volatile boolean stabilizing;
    /** What the annotation needs, copied per packet; the annotation (GL thread) draws from it. */
    private volatile OverlayInputs overlayInputs;

    /** Preference keys of the stored gyro bias per camera axis (deg/s). */
    static final String[] BIAS_KEYS = {"gyroBiasXDegPerS", "gyroBiasYDegPerS", "gyroBiasZDegPerS"};

    private record OverlayInputs(double[] h, int widthPx, int heightPx, String firstLine, String calibrationLine,
                                 boolean stabilizing) {
    }
    private final TransformOverlay overlay = new TransformOverlay();
    private final PanelStatusField statusField = new PanelStatusField(this);
    /** Display only (GUI thread writes, GL thread reads): not part of the stabilizer's settings. */
    private volatile boolean showOverlay;
    private volatile boolean showOverlayText;

    /** Unexpected exceptions caught at the entry points (any thread): counted, shown in the status, logged once. */
    private final AtomicLong faults = new AtomicLong();
    private final AtomicBoolean faultLogged = new AtomicBoolean();
    private volatile String lastFault;

    public ImuSteadicam(AEChip chip) {
        super(chip);
        settings = readSettings();
        readDisplaySwitches();
        // Read past EventFilter.getFloat: what that records is what jAER's Defaults button clears, and the
        // calibration is a measurement of this camera, not a setting (EraseCalibration forgets it).
        for (int i = 0; i < 3; i++) {
            storedBiasDegPerS[i] = getPrefs().getFloat(prefsKeyHeader() + BIAS_KEYS[i], 0f);
        }
        if (storedBiasDegPerS[0] != 0 || storedBiasDegPerS[1] != 0 || storedBiasDegPerS[2] != 0) {
            calibrationText = String.format(Locale.ROOT, "stored gyro bias (%.3f, %.3f, %.3f) deg/s",
                    storedBiasDegPerS[0], storedBiasDegPerS[1], storedBiasDegPerS[2]);
        }
        motionCalibrationSeconds = getFloat("motionCalibrationSeconds", 5f);
        cameraCalibration = new CameraCalibrationInForce(getPrefs(), prefsKeyHeader());
        String forgotten = cameraCalibration.restore();
        if (forgotten != null) {
            calibrationText = forgotten;
            log.warning("ImuSteadicam: " + forgotten);
        } else if (cameraCalibration.describe() != null) {
            calibrationText = cameraCalibration.describe();
            calibrationFile = cameraCalibration.fileInForce();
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
        setPropertyTooltip(G_CALIBRATION, "calibrationSamples", "number of gyro samples averaged by Calibrate Gyro (1000 = 1 s at 1 kHz)");
        setPropertyTooltip(G_CALIBRATION, "calibrateGyro", "hold the camera still and press: measures the gyro zero-rate offset over "
                + "calibrationSamples samples, refused with a message if the camera moved; stored in the preferences");
        setPropertyTooltip(G_CALIBRATION, "eraseCalibration", "forget the gyro offset (set it to zero) and the camera calibration "
                + "(file or motion estimate). The Defaults button keeps both: they are measurements of this camera, not settings");
        setPropertyTooltip(G_CALIBRATION, "calibrateFromMotion", "press, then move the camera (pan, tilt and roll over a textured "
                + "scene) for motionCalibrationSeconds: estimates the gyro bias, the IMU delay and, where the motion shows "
                + "them, the focal length and centre, in the background; applied and stored only if the view gets sharper");
        setPropertyTooltip(G_CALIBRATION, "motionCalibrationSeconds", "how long Calibrate From Motion collects events and IMU, s");
        setPropertyTooltip(G_CALIBRATION, "loadCalibrationFile", "choose a DV camera calibration (dv-processing JSON or DV XML): its "
                + "intrinsics, lens distortion, IMU rotation, gyro bias and IMU delay replace the lens settings");
        setPropertyTooltip(G_CALIBRATION, "calibrationFile", "the DV calibration file in force (set a path to load one; empty: none)");
        setPropertyTooltip(G_DISPLAY, PanelStatusField.PROPERTY, "what the filter is doing: stabilizing with counts, waiting for IMU, or "
                + "passing events through and why (read-only; the full text is in this field's own tooltip)");
        setPropertyTooltip(G_DISPLAY, "showOverlay", "draw the current transform (red rectangle: the camera's view in the stabilized "
                + "image, blue cross hairs) and the status text over the events");
        setPropertyTooltip(G_DISPLAY, "showOverlayText", "draw the status and calibration text in the top-left corner (with showOverlay)");
        wrapTooltips();
    }

    /**
     * Rewrites every plain tooltip (of a bean property or a doXxx button) as wrapped HTML: jAER shows a
     * plain tooltip as one line, however long. The groups stay as set.
     */
    private void wrapTooltips() {
        java.util.Set<String> names = new java.util.LinkedHashSet<>();
        try {
            for (java.beans.PropertyDescriptor p : java.beans.Introspector.getBeanInfo(getClass()).getPropertyDescriptors()) {
                names.add(p.getName());
            }
        } catch (java.beans.IntrospectionException e) {
            log.warning("ImuSteadicam: tooltips left unwrapped: " + e);
        }
        for (java.lang.reflect.Method m : getClass().getMethods()) {
            if (m.getName().startsWith("do") && m.getName().length() > 2 && m.getParameterCount() == 0) {
                names.add(Character.toLowerCase(m.getName().charAt(2)) + m.getName().substring(3));
            }
        }
        for (String name : names) {
            String tip = getPropertyTooltip(name);
            if (tip != null && !tip.startsWith("<html>")) {
                setPropertyTooltip(name, WrappedText.tooltip(tip));
            }
        }
    }

    /** Every setting from the preferences (a stored value, else the default). */
    private SteadicamSettings readSettings() {
        SteadicamSettings d = new SteadicamSettings();
        OutputMode offArray = getEnum("offArrayPolicy", OutputMode.class, d.offArrayPolicy());
        if (offArray == OutputMode.COUNT_ONLY) {
            offArray = d.offArrayPolicy(); // the filter cannot leave events off the array in a packet
        }
        return new SteadicamSettings(getFloat("tauPanTiltMs", d.tauPanTiltMs()), getFloat("tauRollMs", d.tauRollMs()),
                getFloat("resetLimitDeg", d.resetLimitDeg()), getFloat("lensFocalLengthMm", d.lensFocalLengthMm()),
                getEnum("warpModel", WarpModel.class, d.warpModel()),
                getEnum("integration", IntegrationMethod.class, d.integration()),
                getFloat("imuTimeOffsetMs", d.imuTimeOffsetMs()), getEnum("axisPreset", AxisPreset.class, d.axisPreset()),
                offArray, getEnum("lateEvents", LateEventPolicy.class, d.lateEvents()),
                getFloat("bufferLimitMs", d.bufferLimitMs()), getInt("calibrationSamples", d.calibrationSamples()));
    }

    /**
     * jAER's Defaults button: removes the stored settings (jAER's part), then puts the running filter on
     * the defaults too, for every setting, enums included (jAER's panel cannot set an enum from the
     * stored String default), and tells the panel. The gyro calibration is not a setting and stays.
     */
    @Override
    public java.util.HashMap<String, PrefsKeyClassValueDefault> restoreDefaultPreferences() {
        java.util.HashMap<String, PrefsKeyClassValueDefault> cleared = super.restoreDefaultPreferences();
        if (cleared.isEmpty()) {
            return cleared;
        }
        SteadicamSettings old;
        SteadicamSettings now;
        synchronized (settingsLock) {
            old = settings;
            settings = readSettings();
            now = settings;
        }
        boolean oldShow = showOverlay;
        boolean oldShowText = showOverlayText;
        readDisplaySwitches();
        boolean changed = fireChanges(old, now);
        changed |= fire("showOverlay", oldShow, showOverlay);
        changed |= fire("showOverlayText", oldShowText, showOverlayText);
        if (changed) { // jAER's panel calls this twice, the second time with nothing left to change
            coreDirty = true;
            policyDirty = true;
            String kept = String.format(Locale.ROOT, "settings back to their defaults; gyro calibration kept (%.3f, %.3f, %.3f) deg/s",
                    storedBiasDegPerS[0], storedBiasDegPerS[1], storedBiasDegPerS[2]);
            commands.add(e -> calibrationText = kept);
            log.info("ImuSteadicam: " + kept + " (Erase Calibration forgets it)");
        }
        return cleared;
    }

    private void readDisplaySwitches() {
        showOverlay = getBoolean("showOverlay", true);
        showOverlayText = getBoolean("showOverlayText", true);
    }

    /** Fires a property change when {@code a} and {@code b} differ; true if they did. */
    private boolean fire(String property, Object a, Object b) {
        if (java.util.Objects.equals(a, b)) {
            return false;
        }
        getSupport().firePropertyChange(property, a, b);
        return true;
    }

    /** Tells listeners (jAER's panel) about every setting that differs between {@code a} and {@code b}; true if any did. */
    private boolean fireChanges(SteadicamSettings a, SteadicamSettings b) {
        boolean changed = fire("tauPanTiltMs", a.tauPanTiltMs(), b.tauPanTiltMs());
        changed |= fire("tauRollMs", a.tauRollMs(), b.tauRollMs());
        changed |= fire("resetLimitDeg", a.resetLimitDeg(), b.resetLimitDeg());
        changed |= fire("lensFocalLengthMm", a.lensFocalLengthMm(), b.lensFocalLengthMm());
        changed |= fire("warpModel", a.warpModel(), b.warpModel());
        changed |= fire("integration", a.integration(), b.integration());
        changed |= fire("imuTimeOffsetMs", a.imuTimeOffsetMs(), b.imuTimeOffsetMs());
        changed |= fire("axisPreset", a.axisPreset(), b.axisPreset());
        changed |= fire("offArrayPolicy", a.offArrayPolicy(), b.offArrayPolicy());
        changed |= fire("lateEvents", a.lateEvents(), b.lateEvents());
        changed |= fire("bufferLimitMs", a.bufferLimitMs(), b.bufferLimitMs());
        changed |= fire("calibrationSamples", a.calibrationSamples(), b.calibrationSamples());
        return changed;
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
        try {
            if (in == null || !prepare()) {
                return in;
            }
            engine.addImu(in);
            afterPacket();
        } catch (RuntimeException | LinkageError e) {
            filteringFault("processImu", e);
        }
        return in;
    }

    /**
     * Stabilizes the packet. Never throws into jAER's chain (which would disable the filter): an
     * unexpected exception is counted and logged once, and {@code in} goes on as it is. The failure
     * comes before any event is touched in the cases known (configuration, IMU, calibration); events
     * already moved when the warp itself fails stay moved.
     */
    @Override
    public EventPacket<? extends BasicEvent> filterPacket(EventPacket<? extends BasicEvent> in) {
        try {
            if (in == null || !prepare()) {
                return in;
            }
            EventPacket<? extends BasicEvent> result = engine.stabilize(in);
            afterPacket();
            return result;
        } catch (RuntimeException | LinkageError e) {
            filteringFault("filterPacket", e);
            return in;
        }
    }

    /** A fault on the filtering thread: the packet engine may be half-way through, so the next packet builds a new one. */
    private void filteringFault(String where, Throwable e) {
        fault(where, e);
        engine = null; // rebuilt with the stored gyro bias; held events (BUFFER) are dropped with it, and a calibration
    }

    /** Counts an unexpected exception of an entry point; the first is logged with its cause, all show in the status. */
    private void fault(String where, Throwable e) {
        faults.incrementAndGet();
        lastFault = where + ": " + e;
        if (faultLogged.compareAndSet(false, true)) {
            log.log(Level.WARNING, "ImuSteadicam: unexpected " + e + " in " + where + "; the filter carries on (packets "
                    + "pass unchanged while it recurs) and counts further errors in its status", e);
        }
    }

    /** Unexpected exceptions caught so far (for the status and tests). */
    long faultCount() {
        return faults.get();
    }

    @Override
    public void resetFilter() {
        commands.add(PacketStabilizer::reset);
    }

    @Override
    public void initFilter() {
        coreDirty = true;
        try {
            maybeAddListeners(chip);
        } catch (RuntimeException | LinkageError e) {
            fault("initFilter", e);
        }
    }

    /** jAER's rewind, reposition, timestamp-reset and file-open notifications reset the transform. */
    @Override
    public void propertyChange(PropertyChangeEvent evt) {
        String name = evt == null ? null : evt.getPropertyName();
        if (name == null) {
            return;
        }
        try {
            // jAER's own handler answers "fileopen" through the chip's viewer: a chain without one (a
            // program that drives jAER's classes itself) would fail in it
            if (!"fileopen".equals(name) || chip.getAeViewer() != null) {
                super.propertyChange(evt);
            }
        } catch (RuntimeException | LinkageError e) {
            fault("propertyChange", e);
        }
        switch (name) {
            case "rewound", "respositioned", "timestampsReset", "fileopen" -> resetFilter();
            default -> {
            }
        }
    }

    @Override
    public void annotate(GLAutoDrawable drawable) {
        try {
            if (!isAnnotationEnabled() || !showOverlay) {
                return;
            }
            overlay.draw(drawable, snapshot(), chip.getSizeX(), chip.getSizeY(), showOverlayText);
        } catch (RuntimeException | LinkageError e) {
            fault("annotate", e);
        }
    }

    @Override
    public synchronized void cleanup() {
        try {
            super.cleanup();
            overlay.dispose();
        } catch (RuntimeException | LinkageError e) {
            fault("cleanup", e);
        }
    }

    // ---- filtering-thread plumbing ----------------------------------------------------------------

    /** Builds or reconfigures the core and runs queued commands; false when the chip has no size yet. */
    private boolean prepare() {
        int w = chip.getSizeX();
        int h = chip.getSizeY();
        if (w <= 0 || h <= 0) {
            return false;
        }
        configureEngine(w, h);
        Consumer<PacketStabilizer> c;
        while ((c = commands.poll()) != null) {
            c.accept(engine);
        }
        configureEngine(w, h); // a command may have changed the configuration: in force from this packet on
        maybeAddListeners(chip);
        return true;
    }

    /** Builds the engine, or reconfigures it when a setting, the calibration or the chip's size changed. */
    private void configureEngine(int w, int h) {
        if (engine == null || coreDirty || w != engineSizeX || h != engineSizeY) {
            coreDirty = false;
            SteadicamSettings s;
            s = settings;
            CameraGeometry camera = s.camera(w, h, pitchUm(chip.getPixelWidthUm()), pitchUm(chip.getPixelHeightUm()));
            double[] bias = engine != null ? engine.stabilizer().biasDegPerS()
                    : new double[] {storedBiasDegPerS[0], storedBiasDegPerS[1], storedBiasDegPerS[2]};
            StabilizerConfig config = cameraCalibration.applyTo(s.toConfig(camera, bias));
            String mismatch = cameraCalibration.mismatch(w, h);
            if (mismatch != null) {
                calibrationText = "camera calibration not used: " + mismatch;
            }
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
            s = settings;
            engine.setChip(h, chip.getEventExtractor());
            engine.setPolicies(s.offArrayPolicy(), s.lateEvents(), s.bufferLimitUs());
        }
    }

    /** jAER's plain AEChip reports 10 um; a pitch that is no plausible number (0.1 um to 1 mm) would make no camera. */
    private static double pitchUm(float um) {
        return um >= 0.1f && um <= 1000f ? um : 10.0;
    }

    private void afterPacket() {
        Stabilizer stab = engine.stabilizer();
        pollCalibration();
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
        CalibrationRun<?> run = engine.calibrationRun;
        statusField.maybeShow(run instanceof StillCalibrationRun ? "calibrating" : state, this::getStatus);
        String text = stateText;
        // Only a copy of the transform here: the overlay's geometry is made when it is drawn.
        double[] h = new double[9];
        stab.currentTransform(h);
        String cal = run == null ? calibrationText : run.text() + (stab.imuCheck().unusable() == 0 ? ""
                : String.format(Locale.ROOT, "; %,d unusable gyro samples skipped", stab.imuCheck().unusable()));
        overlayInputs = new OverlayInputs(h, engineSizeX, engineSizeY,
                stabilizing ? "IMU Steadicam: stabilizing" : "IMU Steadicam: " + text, cal, stabilizing);
    }

    /** Hands a finished calibration's result over (filtering thread, once per packet). */
    private void pollCalibration() {
        CalibrationRun<?> run = engine.calibrationRun;
        if (run == null) {
            return;
        }
        Object r;
        try {
            r = run.poll();
        } catch (IllegalStateException e) {
            engine.calibrationRun = null;
            calibrationText = "calibration failed: " + e.getMessage();
            log.log(Level.WARNING, "ImuSteadicam: " + calibrationText, e.getCause());
            return;
        }
        if (r == null) {
            return;
        }
        engine.calibrationRun = null;
        if (r instanceof GyroCalibration g) {
            stillCalibrated(g);
        } else {
            motionCalibrated((MotionCalibrationRun) run, (MotionCalibrationRun.Result) r);
        }
    }

    /** A Calibrate Gyro verdict: an accepted bias goes to the IMU side and is stored; a refusal shows with its reason. */
    private void stillCalibrated(GyroCalibration g) {
        engine.stabilizer().applyCalibration(g);
        calibrationText = g.message();
        if (g.accepted()) {
            storeBias(engine.stabilizer().biasDegPerS());
            log.info("ImuSteadicam: " + g.message());
        } else {
            log.warning("ImuSteadicam: " + g.message());
        }
    }

    /** A CalibrateFromMotion result: applied and stored when it sharpens the view. */
    private void motionCalibrated(MotionCalibrationRun run, MotionCalibrationRun.Result r) {
        MotionCalibration m = r.calibration();
        if (!m.ok()) {
            calibrationText = "calibration from motion: " + m.message() + "; nothing changed";
            log.warning("ImuSteadicam: " + calibrationText);
            return;
        }
        StringBuilder b = new StringBuilder();
        for (ParameterEstimate e : m.estimates()) {
            b.append("; ").append(e.describe());
        }
        if (!r.sharpness().estimateNotWorse()) {
            calibrationText = "calibration from motion not applied: it makes the view less sharp (" + r.sharpness().describe()
                    + ")" + b;
            log.warning("ImuSteadicam: " + calibrationText);
            return;
        }
        CameraCalibration c = m.toCameraCalibration(run.start().axisMapping(), CameraCalibrationInForce.SOURCE_AXES, run.start());
        putInForce(c, ParameterSource.ESTIMATED, "Calibrate From Motion at " + java.time.LocalDateTime.now()
                .withNano(0).toString().replace('T', ' '));
        calibrationText = "calibrated from motion (" + r.sharpness().describe() + ")" + b;
        log.info("ImuSteadicam: " + calibrationText);
    }

    /** Puts a camera calibration in force (filtering thread): its bias becomes the stored bias. */
    private void putInForce(CameraCalibration c, ParameterSource source, String from) {
        cameraCalibration.activate(c, source, from);
        double[] bias = cameraCalibration.gyroBiasDegPerS();
        if (bias != null) {
            engine.stabilizer().setBiasDegPerS(bias[0], bias[1], bias[2]);
            storeBias(bias);
        }
        coreDirty = true;
    }

    /** Loads a DV calibration file (filtering thread); a file that cannot be used is refused with the reason. */
    private void loadCalibrationFile(String file) {
        try {
            CameraCalibration c = CameraCalibrationInForce.read(Path.of(file), engineSizeX, engineSizeY);
            putInForce(c, ParameterSource.CALIBRATION_FILE, file);
            calibrationText = cameraCalibration.describe();
            log.info("ImuSteadicam: " + calibrationText + " from " + file);
        } catch (IOException | RuntimeException e) {
            calibrationText = "calibration file refused: " + e.getMessage();
            log.warning("ImuSteadicam: " + calibrationText);
        }
    }

    private void storeBias(double[] b) {
        for (int i = 0; i < 3; i++) {
            storedBiasDegPerS[i] = (float) b[i];
        }
        for (int i = 0; i < 3; i++) {
            putFloat(BIAS_KEYS[i], storedBiasDegPerS[i]);
        }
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

    /** The calibration line of the overlay and status (for tests). */
    String calibrationText() {
        CalibrationRun<?> run = engine == null ? null : engine.calibrationRun;
        return run != null ? run.text() : calibrationText;
    }

    /** The packet engine (filtering thread; for tests). */
    PacketStabilizer engine() {
        return engine;
    }

    /** What the filter is doing, in one sentence: stabilizing with counts, waiting for IMU, or passing through and why. */
    @Preferred
    public String getStatus() {
        PacketStabilizer e = engine;
        // The counts are read from the filtering thread's engine as they are: fine for a status line.
        String status;
        if (!stabilizing || e == null) {
            status = stateText;
        } else {
            double[] b = e.stabilizer().biasDegPerS();
            boolean calibrated = b[0] != 0 || b[1] != 0 || b[2] != 0;
            CameraProvenance sources;
            synchronized (settingsLock) {
                sources = settings.provenance(calibrated);
            }
            status = "stabilizing: " + e.summary() + "; " + sources.describe(e.stabilizer().config(), chip.getPixelWidthUm());
        }
        long n = faults.get();
        return n == 0 ? status : status + String.format(Locale.ROOT, "; %,d internal error%s, packets passed unchanged "
                + "(last: %s; see the log)", n, n == 1 ? "" : "s", lastFault);
    }

    /**
     * Ignores {@code text}: the status is read-only. The setter exists because jAER's panel shows only
     * properties that have one ({@link PanelStatusField} keeps the field current and not editable).
     */
    @Preferred
    public void setStatus(String text) {
    }

    // ---- GUI properties ---------------------------------------------------------------------------

    public boolean isShowOverlay() {
        return showOverlay;
    }

    public void setShowOverlay(boolean show) {
        boolean old = showOverlay;
        showOverlay = show;
        putBoolean("showOverlay", show);
        getSupport().firePropertyChange("showOverlay", old, show);
    }

    public boolean isShowOverlayText() {
        return showOverlayText;
    }

    public void setShowOverlayText(boolean show) {
        boolean old = showOverlayText;
        showOverlayText = show;
        putBoolean("showOverlayText", show);
        getSupport().firePropertyChange("showOverlayText", old, show);
    }

    /**
     * After a setter recorded a value: stores it in the preferences under the property's name, marks the
     * configuration dirty and tells the GUI. Never throws into the GUI (a removed preferences node, a
     * listener that fails): such an error is counted.
     */
    private void changed(String prop, Object old, Object now, boolean core) {
        if (core) {
            coreDirty = true;
        } else {
            policyDirty = true;
        }
        try {
            if (now instanceof Float f) {
                putFloat(prop, f);
            } else if (now instanceof Integer i) {
                putInt(prop, i);
            } else if (now instanceof Enum<?> en) {
                putString(prop, en.name());
            }
            getSupport().firePropertyChange(prop, old, now);
        } catch (RuntimeException | LinkageError e) {
            fault("set " + prop, e);
        }
    }

    private float clamp(String prop, float v) {
        return SteadicamSettings.RANGES.get(prop).clamp(v);
    }

    @Preferred
    public float getTauPanTiltMs() {
        return settings.tauPanTiltMs();
    }

    @Preferred
    public void setTauPanTiltMs(float ms) {
        float v = clamp("tauPanTiltMs", ms);
        float old;
        synchronized (settingsLock) {
            old = settings.tauPanTiltMs();
            settings = settings.withTauPanTiltMs(v);
        }
        changed("tauPanTiltMs", old, v, true);
    }

    public float getTauRollMs() {
        return settings.tauRollMs();
    }

    public void setTauRollMs(float ms) {
        float v = clamp("tauRollMs", ms);
        float old;
        synchronized (settingsLock) {
            old = settings.tauRollMs();
            settings = settings.withTauRollMs(v);
        }
        changed("tauRollMs", old, v, true);
    }

    public float getResetLimitDeg() {
        return settings.resetLimitDeg();
    }

    public void setResetLimitDeg(float deg) {
        float v = clamp("resetLimitDeg", deg);
        float old;
        synchronized (settingsLock) {
            old = settings.resetLimitDeg();
            settings = settings.withResetLimitDeg(v);
        }
        changed("resetLimitDeg", old, v, true);
    }

    @Preferred
    public float getLensFocalLengthMm() {
        return settings.lensFocalLengthMm();
    }

    @Preferred
    public void setLensFocalLengthMm(float mm) {
        float v = clamp("lensFocalLengthMm", mm);
        float old;
        synchronized (settingsLock) {
            old = settings.lensFocalLengthMm();
            settings = settings.withLensFocalLengthMm(v);
        }
        changed("lensFocalLengthMm", old, v, true);
    }

    public WarpModel getWarpModel() {
        return settings.warpModel();
    }

    public void setWarpModel(WarpModel m) {
        if (m == null) {
            return;
        }
        WarpModel old;
        synchronized (settingsLock) {
            old = settings.warpModel();
            settings = settings.withWarpModel(m);
        }
        changed("warpModel", old, m, true);
    }

    public IntegrationMethod getIntegration() {
        return settings.integration();
    }

    public void setIntegration(IntegrationMethod m) {
        if (m == null) {
            return;
        }
        IntegrationMethod old;
        synchronized (settingsLock) {
            old = settings.integration();
            settings = settings.withIntegration(m);
        }
        changed("integration", old, m, true);
    }

    public float getImuTimeOffsetMs() {
        return settings.imuTimeOffsetMs();
    }

    public void setImuTimeOffsetMs(float ms) {
        float v = clamp("imuTimeOffsetMs", ms);
        float old;
        synchronized (settingsLock) {
            old = settings.imuTimeOffsetMs();
            settings = settings.withImuTimeOffsetMs(v);
        }
        changed("imuTimeOffsetMs", old, v, true);
    }

    public AxisPreset getAxisPreset() {
        return settings.axisPreset();
    }

    public void setAxisPreset(AxisPreset p) {
        if (p == null) {
            return;
        }
        AxisPreset old;
        synchronized (settingsLock) {
            old = settings.axisPreset();
            settings = settings.withAxisPreset(p);
        }
        changed("axisPreset", old, p, true);
    }

    public OutputMode getOffArrayPolicy() {
        return settings.offArrayPolicy();
    }

    /** DROP or FLAG (jAER's filteredOut); COUNT_ONLY would leave events off the array in the packet, so it is refused. */
    public void setOffArrayPolicy(OutputMode p) {
        if (p == null || p == OutputMode.COUNT_ONLY) {
            return;
        }
        OutputMode old;
        synchronized (settingsLock) {
            old = settings.offArrayPolicy();
            settings = settings.withOffArrayPolicy(p);
        }
        changed("offArrayPolicy", old, p, false);
    }

    @Preferred
    public LateEventPolicy getLateEvents() {
        return settings.lateEvents();
    }

    @Preferred
    public void setLateEvents(LateEventPolicy p) {
        if (p == null) {
            return;
        }
        LateEventPolicy old;
        synchronized (settingsLock) {
            old = settings.lateEvents();
            settings = settings.withLateEvents(p);
        }
        changed("lateEvents", old, p, false);
    }

    public float getBufferLimitMs() {
        return settings.bufferLimitMs();
    }

    public void setBufferLimitMs(float ms) {
        float v = clamp("bufferLimitMs", ms);
        float old;
        synchronized (settingsLock) {
            old = settings.bufferLimitMs();
            settings = settings.withBufferLimitMs(v);
        }
        changed("bufferLimitMs", old, v, false);
    }

    public int getCalibrationSamples() {
        return settings.calibrationSamples();
    }

    public void setCalibrationSamples(int n) {
        int v = SteadicamSettings.RANGES.get("calibrationSamples").clamp(n);
        int old;
        synchronized (settingsLock) {
            old = settings.calibrationSamples();
            settings = settings.withCalibrationSamples(v);
        }
        changed("calibrationSamples", old, v, false);
    }

    /** The stored gyro bias per camera axis (x, y, z), deg/s. */
    public float[] getGyroBiasDegPerS() {
        return storedBiasDegPerS.clone();
    }

    // ---- buttons ----------------------------------------------------------------------------------

    /**
     * Starts the zero-rate capture, judged in the background by the gyro, the accelerometer and the
     * events; the result shows in the annotation and status.
     */
    @Preferred
    public void doCalibrateGyro() {
        int n = getCalibrationSamples();
        commands.add(e -> startRun(e, new StillCalibrationRun(e.stabilizer().config(), n)));
    }

    /** Replaces the calibration running, if any, by {@code run} (filtering thread). */
    private void startRun(PacketStabilizer e, CalibrationRun<?> run) {
        if (e.calibrationRun != null) {
            e.calibrationRun.cancel();
        }
        e.calibrationRun = run;
        calibrationText = run.text();
    }

    /** Collects motionCalibrationSeconds of events and IMU while the user moves the camera, then estimates in the background. */
    @Preferred
    public void doCalibrateFromMotion() {
        double seconds = getMotionCalibrationSeconds();
        commands.add(e -> startRun(e, new MotionCalibrationRun(e.stabilizer().config(), seconds)));
    }

    /** Opens a file chooser for a DV calibration file (dv-processing JSON, DV XML). */
    public void doLoadCalibrationFile() {
        if (java.awt.GraphicsEnvironment.isHeadless()) {
            log.warning("ImuSteadicam: no display for a file chooser; set calibrationFile to the file's path");
            return;
        }
        javax.swing.SwingUtilities.invokeLater(() -> {
            javax.swing.JFileChooser fc = new javax.swing.JFileChooser(calibrationFile.isEmpty() ? null
                    : Path.of(calibrationFile).toAbsolutePath().getParent().toFile());
            fc.setDialogTitle("DV camera calibration (JSON or XML)");
            fc.setFileFilter(new javax.swing.filechooser.FileNameExtensionFilter("DV calibration (.json, .xml)", "json", "xml"));
            if (fc.showOpenDialog(null) == javax.swing.JFileChooser.APPROVE_OPTION) {
                setCalibrationFile(fc.getSelectedFile().getPath());
            }
        });
    }

    public String getCalibrationFile() {
        return calibrationFile;
    }

    /** Loads the DV calibration file at this path (on the filtering thread, at the next packet); empty forgets it. */
    public void setCalibrationFile(String file) {
        String old = calibrationFile;
        String now = file == null ? "" : file.strip();
        calibrationFile = now;
        if (now.isEmpty()) {
            commands.add(e -> {
                cameraCalibration.clear();
                coreDirty = true;
                calibrationText = "camera calibration forgotten: the lens settings apply";
            });
        } else {
            commands.add(e -> loadCalibrationFile(now));
        }
        getSupport().firePropertyChange("calibrationFile", old, now);
    }

    public float getMotionCalibrationSeconds() {
        return motionCalibrationSeconds;
    }

    public void setMotionCalibrationSeconds(float seconds) {
        float old = motionCalibrationSeconds;
        float v = Float.isFinite(seconds) ? clamp("motionCalibrationSeconds", seconds) : old;
        motionCalibrationSeconds = v;
        putFloat("motionCalibrationSeconds", v);
        getSupport().firePropertyChange("motionCalibrationSeconds", old, v);
    }

    public void doEraseCalibration() {
        commands.add(e -> {
            if (e.calibrationRun != null) {
                e.calibrationRun.cancel();
                e.calibrationRun = null;
            }
            cameraCalibration.clear();
            calibrationFile = "";
            coreDirty = true;
            e.stabilizer().setBiasDegPerS(0, 0, 0);
            storeBias(new double[3]);
            calibrationText = "calibration erased: gyro bias (0, 0, 0), no camera calibration (the lens settings apply)";
        });
    }

    @Preferred
    public void doResetTransform() {
        commands.add(e -> e.stabilizer().reset());
    }
}

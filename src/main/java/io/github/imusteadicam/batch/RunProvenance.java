package io.github.imusteadicam.batch;

import io.github.imusteadicam.core.StabilizerConfig;
import io.github.imusteadicam.core.camera.CameraGeometry;
import io.github.imusteadicam.core.camera.ParameterSource;
import io.github.imusteadicam.io.Provenance;
import io.github.imusteadicam.io.RecordingInfo;
import java.nio.file.Path;
import java.time.Instant;
import java.time.temporal.ChronoUnit;
import java.util.EnumMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * What one command run writes into each of its outputs: the tool and version, the command line and the
 * time (shared by all files), then per file the input, the camera model and the calibration in force,
 * each parameter with its {@link ParameterSource}. New parameters are added as further keys.
 */
public final class RunProvenance {
    /** The parameters whose source is recorded. */
    public enum Parameter {
        FOCAL_LENGTH, PRINCIPAL_POINT, GYRO_BIAS, AXES
    }

    private final Provenance shared;
    private final Map<Parameter, ParameterSource> sources = new EnumMap<>(Parameter.class);
    private final Map<Parameter, String> details = new EnumMap<>(Parameter.class);

    private RunProvenance(Provenance shared) {
        this.shared = shared;
    }

    /** Tool, version, command line ("steadicam" + args) and the time now. */
    public static RunProvenance of(List<String> commandLine) {
        Provenance p = new Provenance()
                .put("tool", "imu-steadicam " + version() + " (Java " + System.getProperty("java.version") + ")")
                .put("command", "steadicam " + quote(commandLine))
                .put("created", Instant.now().truncatedTo(ChronoUnit.SECONDS).toString());
        return new RunProvenance(p);
    }

    /** The project version from the jar manifest, or "development" when run from classes. */
    public static String version() {
        String v = RunProvenance.class.getPackage().getImplementationVersion();
        return v != null ? v : "development";
    }

    /** Says where a parameter came from; {@code detail} (e.g. the option given) may be null. Unset ones are defaults. */
    public RunProvenance source(Parameter p, ParameterSource source, String detail) {
        sources.put(p, source);
        if (detail != null) {
            details.put(p, detail);
        } else {
            details.remove(p);
        }
        return this;
    }

    public ParameterSource sourceOf(Parameter p) {
        return sources.getOrDefault(p, ParameterSource.DEFAULT);
    }

    /** The shared entries only (tool, command, time). */
    public Provenance shared() {
        return shared.copy();
    }

    /** The entries for one output: the shared ones, then the input and the camera model and calibration in force. */
    public Provenance forFile(Path in, RecordingInfo info, StabilizerConfig config) {
        return forFile(in, info, config, Map.of());
    }

    /**
     * As {@link #forFile(Path, RecordingInfo, StabilizerConfig)}, with the parameters estimated from this
     * recording ({@code estimated}: how each was estimated) marked as estimated.
     */
    public Provenance forFile(Path in, RecordingInfo info, StabilizerConfig config, Map<Parameter, String> estimated) {
        RunProvenance file = withEstimated(estimated);
        CameraGeometry cam = config.camera();
        double[] b = config.biasDegPerS();
        Map<String, String> e = new LinkedHashMap<>();
        e.put("input", in.getFileName() + " (" + info.format() + ", " + info.sensor() + " " + info.widthPx() + "x"
                + info.heightPx() + ")");
        e.put("camera", cam.widthPx() + "x" + cam.heightPx());
        e.put("camera.focalLengthPx", String.format(Locale.ROOT, "%.2f %.2f (%s)", cam.fxPx(), cam.fyPx(),
                file.said(Parameter.FOCAL_LENGTH)));
        e.put("camera.principalPointPx", String.format(Locale.ROOT, "%.2f %.2f (%s)", cam.cxPx(), cam.cyPx(),
                file.said(Parameter.PRINCIPAL_POINT)));
        e.put("imu.gyroBiasDegPerS", String.format(Locale.ROOT, "%.4f %.4f %.4f (%s)", b[0], b[1], b[2],
                file.said(Parameter.GYRO_BIAS)));
        e.put("imu.axes", config.axisMapping().name() + " (" + file.said(Parameter.AXES) + ")");
        e.put("stabilizer", String.format(Locale.ROOT, "model %s, integration %s, timing %s, tau %s/%s ms, reset %s deg, "
                        + "imu delay %d us", config.warpModel(), config.integration(), config.timing(),
                number(config.tauPanTiltMs()), number(config.tauRollMs()), number(config.resetLimitDeg()), config.imuDelayUs()));
        Provenance p = shared.copy();
        e.forEach(p::put);
        return p;
    }

    /** A copy whose sources say ESTIMATED, with how, for the parameters in {@code estimated}. */
    public RunProvenance withEstimated(Map<Parameter, String> estimated) {
        RunProvenance c = new RunProvenance(shared);
        c.sources.putAll(sources);
        c.details.putAll(details);
        estimated.forEach((p, how) -> c.source(p, ParameterSource.ESTIMATED, how));
        return c;
    }

    private String said(Parameter p) {
        String d = details.get(p);
        return sourceOf(p).label() + (d != null ? ": " + d : "");
    }

    private static String number(double v) {
        return Double.isInfinite(v) ? "inf" : (v == Math.rint(v) ? Long.toString((long) v) : Double.toString(v));
    }

    private static String quote(List<String> args) {
        StringBuilder b = new StringBuilder();
        for (String a : args) {
            if (b.length() > 0) {
                b.append(' ');
            }
            b.append(a.isEmpty() || a.matches(".*[\\s\"'$\\\\].*") ? "'" + a.replace("'", "'\\''") + "'" : a);
        }
        return b.toString();
    }
}

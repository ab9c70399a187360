package io.github.imusteadicam.core.camera;

import io.github.imusteadicam.core.StabilizerConfig;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * Where the focal length, the principal point and the gyro bias in force came from, plus what a file
 * header hinted (shown, never applied), so that every summary, report and status can say it.
 *
 * @param focal source of the focal length
 * @param centre source of the principal point
 * @param bias source of the gyro bias
 * @param hints header lines that name a lens (e.g. another filter's preference), for the user to judge
 */
public record CameraProvenance(ParameterSource focal, ParameterSource centre, ParameterSource bias, List<String> hints) {

    public CameraProvenance {
        hints = List.copyOf(hints);
    }

    /** Everything the project's default. */
    public static CameraProvenance defaults() {
        return new CameraProvenance(ParameterSource.DEFAULT, ParameterSource.DEFAULT, ParameterSource.DEFAULT, List.of());
    }

    /** A copy with the focal length, the centre and the bias marked estimated where the flags say so. */
    public CameraProvenance withEstimated(boolean focalEstimated, boolean centreEstimated, boolean biasEstimated) {
        return new CameraProvenance(focalEstimated ? ParameterSource.ESTIMATED : focal,
                centreEstimated ? ParameterSource.ESTIMATED : centre, biasEstimated ? ParameterSource.ESTIMATED : bias, hints);
    }

    /**
     * One line: focal length in px (and mm for {@code pixelPitchUm} &gt; 0), centre, bias, each with its
     * source; then the hints, if any.
     */
    public String describe(StabilizerConfig c, double pixelPitchUm) {
        CameraGeometry g = c.camera();
        double[] b = c.biasDegPerS();
        String mm = pixelPitchUm > 0 ? String.format(Locale.ROOT, " (%.2f mm at %.1f um)", g.fxPx() * pixelPitchUm / 1000.0, pixelPitchUm) : "";
        String fy = g.fyPx() != g.fxPx() ? String.format(Locale.ROOT, ", fy %.1f px", g.fyPx()) : "";
        String s = String.format(Locale.ROOT, "focal length %.1f px%s%s: %s; centre (%.1f, %.1f) px: %s; gyro bias (%.3f, %.3f, %.3f) deg/s: %s",
                g.fxPx(), mm, fy, focal.label(), g.cxPx(), g.cyPx(), centre.label(), b[0], b[1], b[2], bias.label());
        if (!hints.isEmpty()) {
            s += "; header hints (not applied): " + String.join(", ", hints);
        }
        return s;
    }

    /** For metrics.json and other machine-readable summaries. */
    public Map<String, Object> toMap(StabilizerConfig c) {
        CameraGeometry g = c.camera();
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("fxPx", g.fxPx());
        m.put("fyPx", g.fyPx());
        m.put("focalSource", focal.label());
        m.put("cxPx", g.cxPx());
        m.put("cyPx", g.cyPx());
        m.put("centreSource", centre.label());
        m.put("gyroBiasDegPerS", c.biasDegPerS());
        m.put("biasSource", bias.label());
        m.put("headerHints", hints);
        return m;
    }

    private static final java.util.regex.Pattern PREF_ENTRY =
            java.util.regex.Pattern.compile("key=\"([^\"]*)\"\\s+value=\"([^\"]*)\"");

    /**
     * The header lines that name a lens focal length (jAER AEDAT-2 headers carry filters' preferences,
     * such as {@code Steadicam.lensFocalLengthMm}), trimmed, as "key value"; none for a null header.
     */
    public static List<String> lensHints(String headerText) {
        if (headerText == null) {
            return List.of();
        }
        java.util.ArrayList<String> out = new java.util.ArrayList<>();
        for (String line : headerText.split("\\R")) {
            if (out.size() < 8 && line.toLowerCase(Locale.ROOT).contains("focallength")) {
                java.util.regex.Matcher m = PREF_ENTRY.matcher(line);
                out.add(m.find() ? m.group(1) + " = " + m.group(2)
                        : (line.startsWith("#") ? line.substring(1) : line).trim().replaceAll("\\s+", " "));
            }
        }
        return out;
    }
}

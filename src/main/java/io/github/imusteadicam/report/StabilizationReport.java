package io.github.imusteadicam.report;

import io.github.imusteadicam.core.StabilizerConfig;
import io.github.imusteadicam.core.StabilizerStats;
import io.github.imusteadicam.core.camera.CameraGeometry;
import io.github.imusteadicam.metrics.GaussianSharpness;
import io.github.imusteadicam.metrics.NearestPixelSharpness;
import io.github.imusteadicam.metrics.QualityReport;
import io.github.imusteadicam.metrics.SharpnessGain;
import io.github.imusteadicam.metrics.SharpnessSeries;
import io.github.imusteadicam.metrics.TimeWindows;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import javax.imageio.ImageIO;

/**
 * The report of one stabilized recording: before/after accumulated event images around the fastest
 * motion and around a chosen time, a plot of the gyro rates and the applied transform, and
 * metrics.json with the sharpness gain per window and overall. Sharpness is measured as
 * {@code SimulatedEvaluation} does: S_G on the un-rounded warp, S on the rounded one, same windows.
 */
public final class StabilizationReport {
    /**
     * What to draw.
     *
     * @param imageWindowUs length of the accumulation window of each image
     * @param atUs centre of the second image, relative to the recording start; null = the middle
     * @param metricsWindowUs window of the sharpness measures (10 ms in docs/metrics.md)
     * @param scale nearest-neighbour upscaling of the images
     * @param blackBackground black instead of white background
     * @param offArrayPolicy the policy the user asked for (recorded in metrics.json; the report itself flags)
     * @param holdBack whether events were held back for interpolation
     * @param cameraSources focal length, centre and bias with where each came from ({@code CameraProvenance.toMap}), or null
     */
    public record Settings(long imageWindowUs, Long atUs, long metricsWindowUs, int scale, boolean blackBackground,
            String offArrayPolicy, boolean holdBack, Map<String, Object> cameraSources) {}

    /** One image: where it is, its window, and the sharpness gain inside that window. */
    public record Image(String name, Path file, double fromS, double toS, double gain, int rawEvents, int stabilizedEvents) {}

    /** What the report found. */
    public record Result(QualityReport quality, List<Image> images, Path plot, Path metrics, double[] perWindowGain) {}

    private StabilizationReport() {}

    public static Result write(ReportRecording r, Settings s, Path dir, String sourceName) throws IOException {
        Files.createDirectories(dir);
        CameraGeometry cam = r.config.camera();
        int w = cam.widthPx();
        int h = cam.heightPx();
        int n = r.events;
        if (n == 0) {
            throw new IOException("no events to report on" + (r.truncated ? "" : " (check --from/--to)"));
        }
        TimeWindows windows = TimeWindows.of(r.t, n, s.metricsWindowUs());
        GaussianSharpness gs = new GaussianSharpness(w, h);
        NearestPixelSharpness ns = new NearestPixelSharpness(w, h);
        SharpnessSeries gRaw = gs.compute(windows, r.rawX, r.rawY);
        SharpnessSeries gOut = gs.compute(windows, r.subX, r.subY);
        SharpnessSeries sRaw = ns.compute(windows, r.rawX, r.rawY);
        SharpnessSeries sOut = ns.compute(windows, r.outX, r.outY);
        long off = r.offArrayCount();
        QualityReport q = QualityReport.of(null, gRaw, gOut, sRaw, sOut, off, n);
        SharpnessGain gain = SharpnessGain.of(gOut, gRaw);

        long firstEv = r.t[0];
        long lastEv = r.t[n - 1];
        long win = Math.min(s.imageWindowUs(), Math.max(1, lastEv - firstEv));
        long fastest = fastestMotionCentreUs(r, win, (firstEv + lastEv) / 2);
        long at = s.atUs() != null ? r.originUs + s.atUs() : (firstEv + lastEv) / 2;
        List<Image> images = new ArrayList<>();
        images.add(image(r, s, dir, "fastest", "fastest motion", clampStart(fastest - win / 2, win, firstEv, lastEv), win, gs));
        images.add(image(r, s, dir, "at", s.atUs() != null ? "--at" : "middle", clampStart(at - win / 2, win, firstEv, lastEv), win, gs));

        Path plot = dir.resolve("motion.png");
        ImageIO.write(motionPlot(r, images, sourceName), "png", plot.toFile());

        Path metrics = dir.resolve("metrics.json");
        Files.writeString(metrics, Json.write(metricsMap(r, s, q, gain, gRaw, gOut, windows, images, sourceName)),
                StandardCharsets.UTF_8);
        return new Result(q, images, plot, metrics, gain.perWindowRatio());
    }

    private static long clampStart(long start, long win, long first, long last) {
        return Math.max(first, Math.min(start, last - win));
    }

    /** Centre of the image window with the largest mean gyro rate magnitude (moving average over the window). */
    static long fastestMotionCentreUs(ReportRecording r, long winUs, long fallback) {
        if (r.imu == 0) {
            return fallback;
        }
        double best = -1;
        long bestT = fallback;
        double sum = 0;
        int lo = 0;
        for (int i = 0; i < r.imu; i++) {
            sum += magnitude(r, i);
            while (r.imuT[i] - r.imuT[lo] > winUs) {
                sum -= magnitude(r, lo);
                lo++;
            }
            double mean = sum / (i - lo + 1);
            // only full windows: a few fast samples at the start must not win
            if (mean > best && r.imuT[i] - r.imuT[0] >= winUs) {
                best = mean;
                bestT = (r.imuT[i] + r.imuT[lo]) / 2;
            }
        }
        return bestT;
    }

    private static double magnitude(ReportRecording r, int i) {
        double x = r.rateDegPerS[0][i];
        double y = r.rateDegPerS[1][i];
        double z = r.rateDegPerS[2][i];
        return Math.sqrt(x * x + y * y + z * z);
    }

    private static Image image(ReportRecording r, Settings s, Path dir, String name, String why, long fromUs, long winUs,
            GaussianSharpness gs) throws IOException {
        int w = r.config.camera().widthPx();
        int h = r.config.camera().heightPx();
        long toUs = fromUs + winUs;
        EventImage before = new EventImage(w, h);
        EventImage after = new EventImage(w, h);
        int nb = before.accumulate(r.t, r.rawX, r.rawY, r.polarity, null, r.events, fromUs, toUs);
        int na = after.accumulate(r.t, r.outX, r.outY, r.polarity, r.offArray, r.events, fromUs, toUs);
        double gain = windowGain(r, gs, fromUs, toUs);
        double a = (fromUs - r.originUs) / 1e6;
        double e = (toUs - r.originUs) / 1e6;
        String caption = String.format(Locale.ROOT, "%s: %.3f-%.3f s (%.0f ms)   S_G gain x%.3f", why, a, e, winUs / 1e3, gain);
        BufferedImage im = sideBySide(before.render(s.scale(), s.blackBackground()), after.render(s.scale(), s.blackBackground()),
                String.format(Locale.ROOT, "raw (%,d events)", nb), String.format(Locale.ROOT, "stabilized (%,d events)", na),
                caption, s.blackBackground());
        Path file = dir.resolve(name + ".png");
        ImageIO.write(im, "png", file.toFile());
        return new Image(name, file, a, e, gain, nb, na);
    }

    /** S_G gain over one window [from, to): one TimeWindows window over the events inside. */
    private static double windowGain(ReportRecording r, GaussianSharpness gs, long fromUs, long toUs) {
        int i0 = EventImage.lowerBound(r.t, r.events, fromUs);
        int i1 = EventImage.lowerBound(r.t, r.events, toUs);
        int n = i1 - i0;
        if (n < 2) {
            return Double.NaN;
        }
        long[] t = java.util.Arrays.copyOfRange(r.t, i0, i1);
        TimeWindows one = TimeWindows.of(t, n, toUs - fromUs + 1);
        SharpnessSeries raw = gs.compute(one, java.util.Arrays.copyOfRange(r.rawX, i0, i1), java.util.Arrays.copyOfRange(r.rawY, i0, i1));
        SharpnessSeries out = gs.compute(one, java.util.Arrays.copyOfRange(r.subX, i0, i1), java.util.Arrays.copyOfRange(r.subY, i0, i1));
        return SharpnessGain.of(out, raw).mean();
    }

    private static BufferedImage sideBySide(BufferedImage a, BufferedImage b, String la, String lb, String caption, boolean black) {
        int gap = 14;
        int head = 52;
        int width = a.getWidth() + gap + b.getWidth();
        BufferedImage im = new BufferedImage(width, head + a.getHeight(), BufferedImage.TYPE_INT_RGB);
        Graphics2D g = im.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setColor(new Color(245, 245, 245));
        g.fillRect(0, 0, width, head + a.getHeight());
        g.drawImage(a, 0, head, null);
        g.drawImage(b, a.getWidth() + gap, head, null);
        g.setColor(new Color(120, 120, 120));
        g.drawRect(0, head, a.getWidth() - 1, a.getHeight() - 1);
        g.drawRect(a.getWidth() + gap, head, b.getWidth() - 1, b.getHeight() - 1);
        g.setColor(Color.BLACK);
        g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, 15));
        g.drawString(caption, 4, 19);
        g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 14));
        g.drawString(la, 4, head - 8);
        g.drawString(lb, a.getWidth() + gap + 4, head - 8);
        // polarity key, right aligned
        FontMetrics fm = g.getFontMetrics();
        String on = "ON";
        String offs = "OFF";
        int x = width - 6 - fm.stringWidth(offs);
        g.drawString(offs, x, 19);
        g.setColor(EventImage.offColor());
        g.fillRect(x - 16, 8, 12, 12);
        x -= 30 + fm.stringWidth(on);
        g.setColor(Color.BLACK);
        g.drawString(on, x, 19);
        g.setColor(EventImage.onColor());
        g.fillRect(x - 16, 8, 12, 12);
        g.dispose();
        return im;
    }

    private static BufferedImage motionPlot(ReportRecording r, List<Image> images, String sourceName) {
        int m = r.imu;
        double[] ts = new double[m];
        double[][] rate = new double[3][m];
        double[] tx = new double[m];
        double[] ty = new double[m];
        double[] roll = new double[m];
        for (int i = 0; i < m; i++) {
            ts[i] = (r.imuT[i] - r.originUs) / 1e6;
            for (int a = 0; a < 3; a++) {
                rate[a][i] = r.rateDegPerS[a][i];
            }
            tx[i] = r.txPx[i];
            ty[i] = r.tyPx[i];
            roll[i] = r.rollDeg[i];
        }
        Color cx = new Color(200, 40, 40);
        Color cy = new Color(30, 130, 40);
        Color cz = new Color(40, 70, 200);
        TimeSeriesPlot p = new TimeSeriesPlot().title("Gyro and applied transform: " + sourceName)
                .panel(new TimeSeriesPlot.Panel("gyro, camera axes (deg/s)", List.of(
                        new TimeSeriesPlot.Series("x (tilt)", cx, ts, rate[0], m),
                        new TimeSeriesPlot.Series("y (pan)", cy, ts, rate[1], m),
                        new TimeSeriesPlot.Series("z (roll)", cz, ts, rate[2], m))))
                .panel(new TimeSeriesPlot.Panel("translation (px)", List.of(
                        new TimeSeriesPlot.Series("x", cx, ts, tx, m),
                        new TimeSeriesPlot.Series("y", cy, ts, ty, m))))
                .panel(new TimeSeriesPlot.Panel("roll (deg)", List.of(
                        new TimeSeriesPlot.Series("roll", cz, ts, roll, m))));
        for (Image im : images) {
            p.band(new TimeSeriesPlot.Band(im.fromS(), im.toS(), im.name()));
        }
        return p.render(1100, 190);
    }

    private static Map<String, Object> metricsMap(ReportRecording r, Settings s, QualityReport q, SharpnessGain gain,
            SharpnessSeries gRaw, SharpnessSeries gOut, TimeWindows windows, List<Image> images, String sourceName) {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("source", sourceName);
        m.put("format", r.info.format());
        m.put("sensor", r.info.sensor());
        m.put("events", r.events);
        m.put("truncatedAtEventLimit", r.truncated);
        if (s.cameraSources() != null) {
            m.put("camera", s.cameraSources());
        }
        Map<String, Object> sg = new LinkedHashMap<>();
        sg.put("windowMs", s.metricsWindowUs() / 1e3);
        sg.put("windows", q.windows());
        sg.put("raw", q.gaussianRaw());
        sg.put("stabilized", q.gaussianStabilized());
        sg.put("gain", q.gaussianGain());
        sg.put("windowStartS", windowStarts(r, windows));
        sg.put("perWindowRaw", gRaw.perWindow());
        sg.put("perWindowStabilized", gOut.perWindow());
        sg.put("perWindowGain", gain.perWindowRatio());
        m.put("gaussianSharpness", sg);
        Map<String, Object> np = new LinkedHashMap<>();
        np.put("raw", q.nearestRaw());
        np.put("stabilized", q.nearestStabilized());
        np.put("ratio", q.nearestStabilized() / q.nearestRaw());
        np.put("note", "nearest-pixel S is not a quality measure for sub-pixel output (docs/metrics.md)");
        m.put("nearestPixelSharpness", np);
        Map<String, Object> off = new LinkedHashMap<>();
        off.put("events", q.offArrayEvents());
        off.put("fraction", q.offArrayFraction());
        m.put("offArray", off);
        List<Object> ims = new ArrayList<>();
        for (Image im : images) {
            Map<String, Object> e = new LinkedHashMap<>();
            e.put("file", im.file().getFileName().toString());
            e.put("fromS", im.fromS());
            e.put("toS", im.toS());
            e.put("rawEvents", im.rawEvents());
            e.put("stabilizedEvents", im.stabilizedEvents());
            e.put("gain", im.gain());
            ims.add(e);
        }
        m.put("images", ims);
        m.put("stabilizer", statsMap(r.stats));
        m.put("parameters", parameters(r.config, s));
        return m;
    }

    private static double[] windowStarts(ReportRecording r, TimeWindows w) {
        double[] a = new double[w.windowCount()];
        for (int k = 0; k < a.length; k++) {
            a[k] = (w.originUs() + k * w.windowUs() - r.originUs) / 1e6;
        }
        return a;
    }

    static Map<String, Object> statsMap(StabilizerStats st) {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("eventsIn", st.eventsIn);
        m.put("offArray", st.offArray);
        m.put("interpolated", st.interpolated);
        m.put("extrapolated", st.extrapolated);
        m.put("held", st.held);
        m.put("beforeImu", st.beforeImu);
        m.put("imuUsed", st.imuUsed);
        m.put("imuRepeated", st.imuRepeated);
        m.put("imuGaps", st.imuGaps);
        m.put("resets", st.resets);
        return m;
    }

    private static Object orInf(double v) {
        return Double.isInfinite(v) ? "inf" : (Object) v;
    }

    static Map<String, Object> parameters(StabilizerConfig c, Settings s) {
        Map<String, Object> m = new LinkedHashMap<>();
        CameraGeometry g = c.camera();
        m.put("widthPx", g.widthPx());
        m.put("heightPx", g.heightPx());
        m.put("fxPx", g.fxPx());
        m.put("fyPx", g.fyPx());
        m.put("cxPx", g.cxPx());
        m.put("cyPx", g.cyPx());
        m.put("warpModel", c.warpModel().name());
        m.put("integration", c.integration().name());
        m.put("timing", c.timing().name());
        m.put("tauPanTiltMs", orInf(c.tauPanTiltMs()));
        m.put("tauRollMs", orInf(c.tauRollMs()));
        m.put("resetLimitDeg", orInf(c.resetLimitDeg()));
        m.put("imuDelayUs", c.imuDelayUs());
        m.put("gyroAxes", c.axisMapping().name());
        m.put("biasDegPerS", c.biasDegPerS());
        m.put("offArrayPolicy", s.offArrayPolicy());
        m.put("holdBack", s.holdBack());
        m.put("imageWindowMs", s.imageWindowUs() / 1e3);
        return m;
    }
}

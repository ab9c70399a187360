package io.github.imusteadicam.report;

import java.awt.Color;
import java.awt.image.BufferedImage;

/**
 * An accumulated event image in the style of the paper's Fig. 4/5 (and jAER's viewer): over a time
 * window each pixel shows the sign of its net polarity, ON red and OFF green, and a colour that
 * saturates with the count, on a white or black background; upscaled by an integer factor with
 * nearest-neighbour pixels so single events stay visible.
 */
public final class EventImage {
    /** Net count at which a pixel's colour is fully saturated. */
    static final int SATURATION_EVENTS = 3;

    private final int widthPx;
    private final int heightPx;
    private final int[] net;

    public EventImage(int widthPx, int heightPx) {
        this.widthPx = widthPx;
        this.heightPx = heightPx;
        this.net = new int[widthPx * heightPx];
    }

    /** Adds the events in [fromUs, toUs) whose position is on the array. Returns how many were drawn. */
    public int accumulate(long[] t, int[] x, int[] y, byte[] polarity, byte[] skip, int n, long fromUs, long toUs) {
        int drawn = 0;
        int i = lowerBound(t, n, fromUs);
        for (; i < n && t[i] < toUs; i++) {
            if (skip != null && skip[i] != 0) {
                continue;
            }
            int xi = x[i];
            int yi = y[i];
            if (xi < 0 || yi < 0 || xi >= widthPx || yi >= heightPx) {
                continue;
            }
            net[yi * widthPx + xi] += polarity[i] != 0 ? 1 : -1;
            drawn++;
        }
        return drawn;
    }

    /** First index with t >= value (t sorted; ties and small disorder only shift the window edge). */
    static int lowerBound(long[] t, int n, long value) {
        int lo = 0;
        int hi = n;
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (t[mid] < value) {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        return lo;
    }

    /** The colour of a pixel with this net count. */
    static int rgb(int count, boolean blackBackground) {
        if (count == 0) {
            return blackBackground ? 0x000000 : 0xFFFFFF;
        }
        double f = Math.min(1.0, Math.abs(count) / (double) SATURATION_EVENTS);
        // full colours: ON red (220, 30, 30), OFF green (20, 160, 40)
        int[] full = count > 0 ? new int[] {220, 30, 30} : new int[] {20, 160, 40};
        int bg = blackBackground ? 0 : 255;
        double w = 0.35 + 0.65 * f;
        int r = (int) Math.round(bg + (full[0] - bg) * w);
        int g = (int) Math.round(bg + (full[1] - bg) * w);
        int b = (int) Math.round(bg + (full[2] - bg) * w);
        return (r << 16) | (g << 8) | b;
    }

    public BufferedImage render(int scale, boolean blackBackground) {
        BufferedImage im = new BufferedImage(widthPx * scale, heightPx * scale, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < heightPx; y++) {
            for (int x = 0; x < widthPx; x++) {
                int c = rgb(net[y * widthPx + x], blackBackground);
                for (int dy = 0; dy < scale; dy++) {
                    for (int dx = 0; dx < scale; dx++) {
                        im.setRGB(x * scale + dx, y * scale + dy, c);
                    }
                }
            }
        }
        return im;
    }

    static Color onColor() {
        return new Color(220, 30, 30);
    }

    static Color offColor() {
        return new Color(20, 160, 40);
    }
}

package io.github.imusteadicam.sim;

/**
 * The target of the paper's Fig. 5: a black cross (two perpendicular bars) centred on white paper.
 * Edges are blurred over {@code edgeWidthM} (about one pixel at the image scale) so that the
 * intensity, and hence the log intensity, changes continuously.
 */
public final class CrossTexture implements Texture {
    public static final double WHITE = 1.0;
    public static final double BLACK = 0.05;

    private final double halfLengthM;
    private final double halfWidthM;
    private final double edgeWidthM;
    private final double whiteIntensity;
    private final double blackIntensity;
    /** The outline of the sharp cross, 12 vertices, x then y. */
    private final double[] outlineM;

    public CrossTexture(double barLengthM, double barWidthM, double edgeWidthM, double whiteIntensity,
            double blackIntensity) {
        if (!(barWidthM > 0) || !(barLengthM > barWidthM) || !(edgeWidthM > 0)) {
            throw new IllegalArgumentException("need barLength > barWidth > 0 and edgeWidth > 0");
        }
        this.halfLengthM = barLengthM / 2;
        this.halfWidthM = barWidthM / 2;
        this.edgeWidthM = edgeWidthM;
        this.whiteIntensity = whiteIntensity;
        this.blackIntensity = blackIntensity;
        double a = halfLengthM;
        double b = halfWidthM;
        outlineM = new double[] {
            b, -a, b, -b, a, -b, a, b, b, b, b, a, -b, a, -b, b, -a, b, -a, -b, -b, -b, -b, -a};
    }

    /** The paper's cross: bars 4 cm long and 6 mm wide, white 1.0, black 0.05. */
    public static CrossTexture paperFig5(double edgeWidthM) {
        return new CrossTexture(0.04, 0.006, edgeWidthM, WHITE, BLACK);
    }

    @Override
    public double intensity(double xM, double yM) {
        double ax = Math.abs(xM);
        double ay = Math.abs(yM);
        double e = edgeWidthM;
        double horizontal = SmoothEdge.coverage(halfLengthM - ax, e) * SmoothEdge.coverage(halfWidthM - ay, e);
        double vertical = SmoothEdge.coverage(halfWidthM - ax, e) * SmoothEdge.coverage(halfLengthM - ay, e);
        double black = 1 - (1 - horizontal) * (1 - vertical);
        return whiteIntensity + (blackIntensity - whiteIntensity) * black;
    }

    /**
     * White where the box lies wholly outside both blurred bars (every smoothstep factor that matters is
     * exactly 0 there, so {@link #intensity} returns white exactly); NaN otherwise.
     */
    @Override
    public double uniformIntensity(double xMinM, double yMinM, double xMaxM, double yMaxM) {
        double ax = nearestAbs(xMinM, xMaxM);
        double ay = nearestAbs(yMinM, yMaxM);
        double reach = edgeWidthM * 0.5 * (1 + 1e-6);
        boolean offHorizontal = ax > halfLengthM + reach || ay > halfWidthM + reach;
        boolean offVertical = ax > halfWidthM + reach || ay > halfLengthM + reach;
        return offHorizontal && offVertical ? whiteIntensity : Double.NaN;
    }

    /** The smallest |v| over [lo, hi]. */
    private static double nearestAbs(double lo, double hi) {
        return lo > 0 ? lo : hi < 0 ? -hi : 0;
    }

    /** Distance in metres from a plane point to the outline of the (sharp) cross. */
    public double distanceToOutlineM(double xM, double yM) {
        double best = Double.POSITIVE_INFINITY;
        int n = outlineM.length / 2;
        for (int i = 0; i < n; i++) {
            int j = (i + 1) % n;
            double x0 = outlineM[2 * i];
            double y0 = outlineM[2 * i + 1];
            double dx = outlineM[2 * j] - x0;
            double dy = outlineM[2 * j + 1] - y0;
            double s = ((xM - x0) * dx + (yM - y0) * dy) / (dx * dx + dy * dy);
            s = Math.max(0, Math.min(1, s));
            double ex = xM - (x0 + s * dx);
            double ey = yM - (y0 + s * dy);
            best = Math.min(best, Math.sqrt(ex * ex + ey * ey));
        }
        return best;
    }

    public double barLengthM() {
        return 2 * halfLengthM;
    }

    public double barWidthM() {
        return 2 * halfWidthM;
    }

    public double edgeWidthM() {
        return edgeWidthM;
    }
}

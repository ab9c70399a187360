package io.github.imusteadicam.metrics;

/**
 * Event positions held in arrays of any primitive type, read as doubles, so that each metric has one
 * loop for int (raw or rounded), float and double (sub-pixel) positions. Metrics are not on the
 * stabilizer's hot path; the interface call is cheap next to what they compute per event.
 */
interface PixelPositions {
    double xPx(int i);

    double yPx(int i);

    /** How many positions both arrays hold. */
    int length();

    static PixelPositions of(double[] x, double[] y) {
        return new PixelPositions() {
            public double xPx(int i) {
                return x[i];
            }

            public double yPx(int i) {
                return y[i];
            }

            public int length() {
                return Math.min(x.length, y.length);
            }
        };
    }

    static PixelPositions of(float[] x, float[] y) {
        return new PixelPositions() {
            public double xPx(int i) {
                return x[i];
            }

            public double yPx(int i) {
                return y[i];
            }

            public int length() {
                return Math.min(x.length, y.length);
            }
        };
    }

    static PixelPositions of(int[] x, int[] y) {
        return new PixelPositions() {
            public double xPx(int i) {
                return x[i];
            }

            public double yPx(int i) {
                return y[i];
            }

            public int length() {
                return Math.min(x.length, y.length);
            }
        };
    }
}

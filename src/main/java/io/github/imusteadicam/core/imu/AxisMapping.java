package io.github.imusteadicam.core.imu;

/**
 * A signed axis permutation that turns a source's gyro triple (in its own axes, physical units) into
 * the camera frame used everywhere in the core: x right, y down, z forward (out of the lens), right
 * handed. A positive rate about camera x tilts the view up, about y pans it right, about z rolls the
 * camera clockwise as seen from behind it.
 *
 * <p>The presets are the conventions verified on real data (see docs/algorithm.md, "Axes"):
 * <ul>
 *   <li>{@link #DAVIS_RAW}: the raw gyro words of a DAVIS AEDAT-2 file (MPU-6150 axes), already divided
 *       by the LSB scale: camera = (-gx, +gy, -gz).</li>
 *   <li>{@link #JAER_IMUSAMPLE}: jAER's {@code IMUSample} getters (tilt, pan/yaw, roll), which jAER
 *       has already sign-corrected to describe camera motion: camera = (tilt, pan, roll).</li>
 *   <li>{@link #DV_AEDAT4}: DV gyroscope x/y/z of an AEDAT-4 (and libcaer AEDAT-3.1) IMU packet
 *       from a DAVIS: camera = (-gx, +gy, -gz), the chip's axes as in the raw words. The x and y signs
 *       are measured on a real DAVIS346 recording (only those signs sharpen it); the z sign could not
 *       be measured there (no roll) and follows the raw words. Other cameras (DVXplorer) may mount
 *       their IMU differently: give a calibration's rotation with {@link #of}.</li>
 * </ul>
 */
public final class AxisMapping {
    public static final AxisMapping IDENTITY = new AxisMapping("IDENTITY", 0, 1, 2, 1, 1, 1);
    public static final AxisMapping DAVIS_RAW = new AxisMapping("DAVIS_RAW", 0, 1, 2, -1, 1, -1);
    public static final AxisMapping JAER_IMUSAMPLE = new AxisMapping("JAER_IMUSAMPLE", 0, 1, 2, 1, 1, 1);
    public static final AxisMapping DV_AEDAT4 = new AxisMapping("DV_AEDAT4", 0, 1, 2, -1, 1, -1);

    private final String name;
    private final int[] sourceAxis;
    private final double[] sign;

    private AxisMapping(String name, int sx, int sy, int sz, double gx, double gy, double gz) {
        this.name = name;
        this.sourceAxis = new int[] {sx, sy, sz};
        this.sign = new double[] {gx, gy, gz};
    }

    /**
     * A mapping in which camera axis i takes source axis {@code sourceAxis[i]} times {@code sign[i]}.
     *
     * @throws IllegalArgumentException unless the source axes are a permutation of 0, 1, 2 and every
     *     sign is +1 or -1
     */
    public static AxisMapping of(String name, int[] sourceAxis, int[] sign) {
        if (sourceAxis.length != 3 || sign.length != 3) {
            throw new IllegalArgumentException("axis mapping needs 3 axes and 3 signs");
        }
        boolean[] seen = new boolean[3];
        for (int i = 0; i < 3; i++) {
            int a = sourceAxis[i];
            if (a < 0 || a > 2 || seen[a]) {
                throw new IllegalArgumentException("source axes must be a permutation of 0,1,2: got "
                        + java.util.Arrays.toString(sourceAxis));
            }
            seen[a] = true;
            if (sign[i] != 1 && sign[i] != -1) {
                throw new IllegalArgumentException("signs must be +1 or -1: got " + java.util.Arrays.toString(sign));
            }
        }
        return new AxisMapping(name, sourceAxis[0], sourceAxis[1], sourceAxis[2], sign[0], sign[1], sign[2]);
    }

    /** The preset with this name (case-insensitive). */
    public static AxisMapping preset(String name) {
        for (AxisMapping m : presets()) {
            if (m.name.equalsIgnoreCase(name)) {
                return m;
            }
        }
        throw new IllegalArgumentException("unknown axis preset '" + name
                + "'; known: IDENTITY, DAVIS_RAW, JAER_IMUSAMPLE, DV_AEDAT4");
    }

    public static AxisMapping[] presets() {
        return new AxisMapping[] {IDENTITY, DAVIS_RAW, JAER_IMUSAMPLE, DV_AEDAT4};
    }

    public String name() {
        return name;
    }

    /** Camera-frame component {@code cameraAxis} (0 x, 1 y, 2 z) of the source triple. */
    public double toCamera(int cameraAxis, double sx, double sy, double sz) {
        int a = sourceAxis[cameraAxis];
        double v = a == 0 ? sx : a == 1 ? sy : sz;
        return sign[cameraAxis] * v;
    }

    /** Writes the camera-frame triple of a source triple into {@code out[0..2]}. */
    public void toCamera(double sx, double sy, double sz, double[] out) {
        out[0] = toCamera(0, sx, sy, sz);
        out[1] = toCamera(1, sx, sy, sz);
        out[2] = toCamera(2, sx, sy, sz);
    }

    @Override
    public String toString() {
        return name;
    }
}

package io.github.imusteadicam.io;

import io.github.imusteadicam.core.imu.AxisMapping;

/**
 * Re-expresses IMU vectors given in one source's axes in another source's axes, going through the camera
 * frame: target = M_to^T * M_from * v. Both mappings are signed permutations, so each output component is
 * one input component, possibly negated: exact in float (no 0*x terms that would change -0.0).
 * Used by writers whose format has a fixed axis convention (AEDAT-2 raw DAVIS words, AEDAT-3 libcaer).
 * The same permutation is applied to the accelerometer, which sits in the same chip as the gyro.
 */
public final class ImuAxisConversion {
    private final int[] sourceIndex = new int[3];
    private final boolean[] negate = new boolean[3];
    private final boolean identity;

    private ImuAxisConversion(AxisMapping from, AxisMapping to) {
        int[][] mf = matrix(from);
        int[][] mt = matrix(to);
        boolean id = true;
        for (int k = 0; k < 3; k++) {
            for (int a = 0; a < 3; a++) {
                int c = 0;
                for (int i = 0; i < 3; i++) {
                    c += mt[i][k] * mf[i][a];
                }
                if (c != 0) {
                    sourceIndex[k] = a;
                    negate[k] = c < 0;
                    if (a != k || c < 0) {
                        id = false;
                    }
                }
            }
        }
        identity = id;
    }

    /** Conversion from {@code from} axes (null: already in {@code to}) to {@code to} axes. */
    public static ImuAxisConversion between(AxisMapping from, AxisMapping to) {
        return new ImuAxisConversion(from == null ? to : from, to);
    }

    public boolean isIdentity() {
        return identity;
    }

    /** Component {@code k} (0..2) of the converted vector (x, y, z). */
    public float component(int k, float x, float y, float z) {
        int a = sourceIndex[k];
        float v = a == 0 ? x : a == 1 ? y : z;
        return negate[k] ? -v : v;
    }

    /** m[i][a]: camera component i = sum over a of m[i][a] * source component a. */
    private static int[][] matrix(AxisMapping m) {
        int[][] r = new int[3][3];
        for (int i = 0; i < 3; i++) {
            for (int a = 0; a < 3; a++) {
                r[i][a] = (int) Math.round(m.toCamera(i, a == 0 ? 1 : 0, a == 1 ? 1 : 0, a == 2 ? 1 : 0));
            }
        }
        return r;
    }
}

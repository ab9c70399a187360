package io.github.imusteadicam.sim;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

/** The closed-form body rate must integrate back to the orientation, and the signs must match the convention. */
class MotionConsistencyTest {

    private static List<CameraMotion> motions() {
        return List.of(ShakeMotion.paperFig5(), PanMotion.sweeps(1_000_000, 30, 2),
                PanMotion.sweeps(3_000_000, 40, 0), PanMotion.constantRate(-25));
    }

    @Test
    void rk4IntegrationOfBodyRateReproducesOrientationOverOneSecond() {
        double h = 2e-5;
        for (CameraMotion m : motions()) {
            double[] q = {1, 0, 0, 0};
            double[] r = new double[9];
            double[] rTrue = new double[9];
            m.orientation(0, rTrue);
            assertEquals(0, Rotation3.angleBetween(Rotation3.identity(), rTrue), 1e-15, "R(0) = I");
            double maxErr = 0;
            int steps = (int) Math.round(1.0 / h);
            for (int k = 0; k < steps; k++) {
                rk4Step(m, k * h, h, q);
                if ((k + 1) % 500 == 0) {
                    Rotation3.fromQuaternion(q, r);
                    m.orientation((k + 1) * h, rTrue);
                    maxErr = Math.max(maxErr, Rotation3.angleBetween(r, rTrue));
                }
            }
            assertTrue(maxErr < 1e-6, "integrated vs closed-form orientation differ by " + maxErr + " rad");
        }
    }

    /** q' = 0.5 q (x) (0, w): body rate acts on the right because dR/dt = R [w]x. */
    private static void rk4Step(CameraMotion m, double t, double h, double[] q) {
        double[] k1 = derivative(m, t, q);
        double[] k2 = derivative(m, t + h / 2, axpy(q, k1, h / 2));
        double[] k3 = derivative(m, t + h / 2, axpy(q, k2, h / 2));
        double[] k4 = derivative(m, t + h, axpy(q, k3, h));
        double n = 0;
        for (int i = 0; i < 4; i++) {
            q[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
            n += q[i] * q[i];
        }
        n = Math.sqrt(n);
        for (int i = 0; i < 4; i++) {
            q[i] /= n;
        }
    }

    private static double[] derivative(CameraMotion m, double t, double[] q) {
        double[] w = new double[3];
        m.bodyRateRadPerS(t, w);
        double[] out = new double[4];
        Rotation3.quaternionMultiply(q, new double[] {0, w[0], w[1], w[2]}, out);
        for (int i = 0; i < 4; i++) {
            out[i] *= 0.5;
        }
        return out;
    }

    private static double[] axpy(double[] q, double[] d, double s) {
        return new double[] {q[0] + s * d[0], q[1] + s * d[1], q[2] + s * d[2], q[3] + s * d[3]};
    }

    @Test
    void centralDifferenceOfOrientationMatchesBodyRate() {
        double h = 1e-6;
        for (CameraMotion m : motions()) {
            double maxErr = 0;
            double[] a = new double[9];
            double[] b = new double[9];
            double[] d = new double[9];
            double[] rv = new double[3];
            double[] w = new double[3];
            for (double t = 0.0013; t < 1; t += 0.0371) {
                m.orientation(t - h / 2, a);
                m.orientation(t + h / 2, b);
                Rotation3.multiplyTransposeA(a, b, d);
                Rotation3.log(d, rv);
                m.bodyRateRadPerS(t, w);
                for (int i = 0; i < 3; i++) {
                    maxErr = Math.max(maxErr, Math.abs(rv[i] / h - w[i]));
                }
            }
            assertTrue(maxErr < 1e-6, "finite-difference rate differs by " + maxErr + " rad/s");
        }
    }

    @Test
    void rateBoundsHold() {
        for (CameraMotion m : motions()) {
            double[] w = new double[3];
            double[] w2 = new double[3];
            double maxRate = 0;
            double maxAccel = 0;
            for (double t = 0; t < 3; t += 1e-4) {
                m.bodyRateRadPerS(t, w);
                m.bodyRateRadPerS(t + 1e-6, w2);
                maxRate = Math.max(maxRate, Math.sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]));
                double dx = w2[0] - w[0];
                double dy = w2[1] - w[1];
                double dz = w2[2] - w[2];
                maxAccel = Math.max(maxAccel, Math.sqrt(dx * dx + dy * dy + dz * dz) / 1e-6);
            }
            assertTrue(maxRate <= m.maxRateRadPerS() * (1 + 1e-12), "rate " + maxRate);
            assertTrue(maxAccel <= m.maxAngularAccelerationRadPerS2() * 1.001, "accel " + maxAccel);
        }
    }

    @Test
    void rotationSignsFollowTheCameraConvention() {
        // Pan right (+y): the optical axis turns toward +x of the reference frame.
        double[] r = new double[9];
        PanMotion.constantRate(10).orientation(1.0, r);
        double[] z = {0, 0, 1};
        Rotation3.apply(r, z, z);
        assertTrue(z[0] > 0.17 && z[0] < 0.18, "optical axis x after a 10 deg pan right: " + z[0]);
        // Tilt up (+x): the optical axis turns toward -y (up).
        Rotation3.rotX(Math.toRadians(10), r);
        double[] z2 = {0, 0, 1};
        Rotation3.apply(r, z2, z2);
        assertTrue(z2[1] < -0.17, "optical axis y after a tilt up: " + z2[1]);
        // Roll clockwise seen from behind (+z): camera x (right) turns toward +y (down).
        Rotation3.rotZ(Math.toRadians(10), r);
        double[] x = {1, 0, 0};
        Rotation3.apply(r, x, x);
        assertTrue(x[1] > 0.17, "camera x after a clockwise roll: " + x[1]);
    }

    @Test
    void expAndLogAreInverse() {
        double[][] vectors = {{0, 0, 0}, {1e-9, -2e-9, 3e-9}, {0.3, -0.2, 0.1}, {0, 3.0, 0}, {-1.2, 2.1, 0.4}};
        for (double[] v : vectors) {
            double[] r = new double[9];
            double[] back = new double[3];
            Rotation3.exp(v, r);
            Rotation3.log(r, back);
            assertArrayEquals(v, back, 1e-12);
        }
    }
}

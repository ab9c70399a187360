package io.github.imusteadicam.batch;

/** The input cannot be stabilized as asked (no IMU, calibration refused); the message says why. */
public final class StabilizationRefusedException extends Exception {
    private static final long serialVersionUID = 1L;

    public StabilizationRefusedException(String message) {
        super(message);
    }
}

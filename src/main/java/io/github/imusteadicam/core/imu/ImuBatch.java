package io.github.imusteadicam.core.imu;

import java.util.Arrays;

/**
 * A reusable batch of 6-axis IMU samples in struct-of-arrays form, in the axes and units of the SOURCE
 * (as the file or device reports them, converted to physical units but not remapped). An
 * {@link AxisMapping} turns the gyro triple into the camera frame.
 */
public final class ImuBatch {
    public long[] timestampUs;
    public float[] gyroXDegPerS;
    public float[] gyroYDegPerS;
    public float[] gyroZDegPerS;
    public float[] accelXG;
    public float[] accelYG;
    public float[] accelZG;
    public float[] temperatureC;
    public int size;

    public ImuBatch(int capacity) {
        if (capacity < 0) {
            throw new IllegalArgumentException("capacity must be >= 0, got " + capacity);
        }
        timestampUs = new long[capacity];
        gyroXDegPerS = new float[capacity];
        gyroYDegPerS = new float[capacity];
        gyroZDegPerS = new float[capacity];
        accelXG = new float[capacity];
        accelYG = new float[capacity];
        accelZG = new float[capacity];
        temperatureC = new float[capacity];
    }

    public int capacity() {
        return timestampUs.length;
    }

    public void ensureCapacity(int n) {
        if (n <= timestampUs.length) {
            return;
        }
        int c = Math.max(n, timestampUs.length + (timestampUs.length >> 1) + 16);
        timestampUs = Arrays.copyOf(timestampUs, c);
        gyroXDegPerS = Arrays.copyOf(gyroXDegPerS, c);
        gyroYDegPerS = Arrays.copyOf(gyroYDegPerS, c);
        gyroZDegPerS = Arrays.copyOf(gyroZDegPerS, c);
        accelXG = Arrays.copyOf(accelXG, c);
        accelYG = Arrays.copyOf(accelYG, c);
        accelZG = Arrays.copyOf(accelZG, c);
        temperatureC = Arrays.copyOf(temperatureC, c);
    }

    public void clear() {
        size = 0;
    }

    /** Appends one sample, growing the arrays when full. */
    public void add(long tUs, float gx, float gy, float gz, float ax, float ay, float az, float tempC) {
        if (size == timestampUs.length) {
            ensureCapacity(size + 1);
        }
        int i = size++;
        timestampUs[i] = tUs;
        gyroXDegPerS[i] = gx;
        gyroYDegPerS[i] = gy;
        gyroZDegPerS[i] = gz;
        accelXG[i] = ax;
        accelYG[i] = ay;
        accelZG[i] = az;
        temperatureC[i] = tempC;
    }
}

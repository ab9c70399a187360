package io.github.imusteadicam.io;

import java.io.IOException;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/** Everything a reader delivers, concatenated, for assertions. Test helper. */
public final class RecordingContents {
    public long[] eventTs = new long[0];
    public int[] x = new int[0];
    public int[] y = new int[0];
    public byte[] pol = new byte[0];
    public int events;
    public long[] imuTs = new long[0];
    public float[][] imu = new float[7][0]; // gx gy gz ax ay az temp
    public int imuSamples;
    public final List<RecordingChunk.PassThrough> passThrough = new ArrayList<>();
    public final List<Integer> chunkEventCounts = new ArrayList<>();

    /** Reads to the end (or to the first exception, which is rethrown after recording what came before). */
    public static RecordingContents readAll(RecordingReader r, RecordingContents into) throws IOException {
        RecordingChunk c = new RecordingChunk(16, 4);
        while (r.read(c)) {
            into.add(c);
        }
        return into;
    }

    public static RecordingContents readAll(RecordingReader r) throws IOException {
        return readAll(r, new RecordingContents());
    }

    public void add(RecordingChunk c) {
        chunkEventCounts.add(c.events.size);
        int n = c.events.size;
        eventTs = Arrays.copyOf(eventTs, events + n);
        x = Arrays.copyOf(x, events + n);
        y = Arrays.copyOf(y, events + n);
        pol = Arrays.copyOf(pol, events + n);
        System.arraycopy(c.events.timestampUs, 0, eventTs, events, n);
        System.arraycopy(c.events.xPx, 0, x, events, n);
        System.arraycopy(c.events.yPx, 0, y, events, n);
        System.arraycopy(c.events.polarity, 0, pol, events, n);
        events += n;
        int m = c.imu.size;
        imuTs = Arrays.copyOf(imuTs, imuSamples + m);
        System.arraycopy(c.imu.timestampUs, 0, imuTs, imuSamples, m);
        float[][] src = {c.imu.gyroXDegPerS, c.imu.gyroYDegPerS, c.imu.gyroZDegPerS, c.imu.accelXG, c.imu.accelYG,
            c.imu.accelZG, c.imu.temperatureC};
        for (int k = 0; k < 7; k++) {
            imu[k] = Arrays.copyOf(imu[k], imuSamples + m);
            System.arraycopy(src[k], 0, imu[k], imuSamples, m);
        }
        imuSamples += m;
        passThrough.addAll(c.passThrough);
    }
}

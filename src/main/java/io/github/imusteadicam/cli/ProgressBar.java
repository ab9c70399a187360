package io.github.imusteadicam.cli;

import java.io.PrintWriter;
import java.util.Locale;
import java.util.concurrent.atomic.AtomicLongArray;

/**
 * A one-line progress bar on stderr: bytes read over the total size of the inputs, redrawn with a
 * carriage return a few times a second by a daemon thread. Disabled, it does nothing.
 */
final class ProgressBar implements AutoCloseable {
    private static final int WIDTH = 30;
    private static final long REDRAW_MS = 250;

    private final PrintWriter err;
    private final long totalBytes;
    private final AtomicLongArray bytesPerFile;
    private final Thread thread;
    private final long startNs = System.nanoTime();
    private volatile boolean running = true;

    ProgressBar(PrintWriter err, long[] fileSizes, boolean enabled) {
        this.err = err;
        long t = 0;
        for (long s : fileSizes) {
            t += s;
        }
        this.totalBytes = Math.max(1, t);
        this.bytesPerFile = new AtomicLongArray(fileSizes.length);
        if (enabled) {
            thread = new Thread(this::loop, "steadicam-progress");
            thread.setDaemon(true);
            thread.start();
        } else {
            thread = null;
        }
    }

    /** Bytes of file {@code i} read so far. */
    void update(int i, long bytes) {
        bytesPerFile.set(i, bytes);
    }

    private void loop() {
        while (running) {
            draw();
            try {
                Thread.sleep(REDRAW_MS);
            } catch (InterruptedException e) {
                return;
            }
        }
    }

    private long done() {
        long d = 0;
        for (int i = 0; i < bytesPerFile.length(); i++) {
            d += bytesPerFile.get(i);
        }
        return d;
    }

    private synchronized void draw() {
        err.print("\r" + line(done(), totalBytes, (System.nanoTime() - startNs) / 1e9));
        err.flush();
    }

    /** The bar's text for {@code done} of {@code total} bytes after {@code seconds}. */
    static String line(long done, long total, double seconds) {
        double f = Math.min(1.0, (double) done / Math.max(1, total));
        int filled = (int) Math.round(f * WIDTH);
        String bar = "#".repeat(filled) + ".".repeat(WIDTH - filled);
        double mbPerS = seconds > 0 ? done / 1e6 / seconds : 0;
        return String.format(Locale.ROOT, "[%s] %3.0f%%  %.1f / %.1f MB  %.1f MB/s", bar, 100 * f, done / 1e6,
                total / 1e6, mbPerS);
    }

    @Override
    public void close() {
        if (thread == null) {
            return;
        }
        running = false;
        thread.interrupt();
        try {
            thread.join(1000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        draw();
        err.println();
    }
}

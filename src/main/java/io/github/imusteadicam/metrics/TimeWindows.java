package io.github.imusteadicam.metrics;

/**
 * Consecutive, equal time windows over a set of events, and which events fall in each.
 *
 * <p>Rule: window k covers {@code [originUs + k*windowUs, originUs + (k+1)*windowUs)}, with {@code originUs}
 * the earliest timestamp (the first event's, for time-ordered input). Every window up to the one holding
 * the latest event is kept; that last, partial window is kept only if it holds at least half a window of
 * data, i.e. {@code 2 * (latestUs - itsStartUs) >= windowUs}. Events in a dropped last window belong to no
 * window. Consequence: a recording shorter than half a window yields no window at all.
 *
 * <p>Input need not be time-ordered (one pass detects order; unordered input is bucketed with a counting
 * sort into one index array, allocated here once). Build once and pass the same instance to every metric
 * that must be compared window by window (e.g. raw and stabilized sharpness).
 */
public final class TimeWindows {
    /** 10 ms. */
    public static final long DEFAULT_WINDOW_US = 10_000;

    private final long originUs;
    private final long windowUs;
    private final int windowCount;
    private final int eventCount;
    /** Window k holds positions {@code start[k] .. start[k+1]-1} of {@link #order} (or of the input if sorted). */
    private final int[] start;
    /** Event indices grouped by window; null when the input was time-ordered (then position == index). */
    private final int[] order;

    private TimeWindows(long originUs, long windowUs, int windowCount, int eventCount, int[] start, int[] order) {
        this.originUs = originUs;
        this.windowUs = windowUs;
        this.windowCount = windowCount;
        this.eventCount = eventCount;
        this.start = start;
        this.order = order;
    }

    /** Windows of {@code windowUs} over the first {@code n} timestamps, by the rule in the class comment. */
    public static TimeWindows of(long[] timestampUs, int n, long windowUs) {
        if (windowUs <= 0) {
            throw new IllegalArgumentException("windowUs must be > 0, got " + windowUs);
        }
        if (n < 0 || n > timestampUs.length) {
            throw new IllegalArgumentException("n out of range: " + n);
        }
        if (n == 0) {
            return new TimeWindows(0, windowUs, 0, 0, new int[1], null);
        }
        long minUs = timestampUs[0];
        long maxUs = timestampUs[0];
        boolean ordered = true;
        for (int i = 1; i < n; i++) {
            long t = timestampUs[i];
            if (t < timestampUs[i - 1]) {
                ordered = false;
            }
            if (t < minUs) {
                minUs = t;
            } else if (t > maxUs) {
                maxUs = t;
            }
        }
        long lastIndex = (maxUs - minUs) / windowUs;
        long lastDataUs = (maxUs - minUs) - lastIndex * windowUs;
        long count = lastIndex + (2 * lastDataUs >= windowUs ? 1 : 0);
        if (count > Integer.MAX_VALUE - 1) {
            throw new IllegalArgumentException("too many windows: " + count);
        }
        int windows = (int) count;
        int[] start = new int[windows + 1];
        int[] order = null;
        if (ordered) {
            // Window boundaries are positions in the input; one forward scan finds them.
            int i = 0;
            for (int k = 0; k < windows; k++) {
                start[k] = i;
                long endUs = minUs + (k + 1) * windowUs;
                while (i < n && timestampUs[i] < endUs) {
                    i++;
                }
            }
            start[windows] = i;
        } else {
            for (int i = 0; i < n; i++) {
                long k = (timestampUs[i] - minUs) / windowUs;
                if (k < windows) {
                    start[(int) k + 1]++;
                }
            }
            for (int k = 0; k < windows; k++) {
                start[k + 1] += start[k];
            }
            order = new int[start[windows]];
            int[] fill = new int[windows];
            for (int i = 0; i < n; i++) {
                long k = (timestampUs[i] - minUs) / windowUs;
                if (k < windows) {
                    order[start[(int) k] + fill[(int) k]++] = i;
                }
            }
        }
        return new TimeWindows(minUs, windowUs, windows, n, start, order);
    }

    /** Windows of the default 10 ms. */
    public static TimeWindows of(long[] timestampUs, int n) {
        return of(timestampUs, n, DEFAULT_WINDOW_US);
    }

    public long originUs() {
        return originUs;
    }

    public long windowUs() {
        return windowUs;
    }

    /** Number of kept windows. */
    public int windowCount() {
        return windowCount;
    }

    /** Number of input events (in a window or not); position arrays must hold at least this many. */
    public int eventCount() {
        return eventCount;
    }

    /** Events that fall in a kept window. */
    public int eventsInWindows() {
        return start[windowCount];
    }

    /** First position of window k, for {@link #eventIndex(int)}. */
    public int windowStart(int k) {
        return start[k];
    }

    /** One past the last position of window k. */
    public int windowEnd(int k) {
        return start[k + 1];
    }

    /** The event index at a position between {@link #windowStart} and {@link #windowEnd}. */
    public int eventIndex(int position) {
        return order == null ? position : order[position];
    }

    /** Whether two instances describe the same windows (same origin, length and count). */
    public boolean sameGridAs(TimeWindows other) {
        return originUs == other.originUs && windowUs == other.windowUs && windowCount == other.windowCount;
    }
}

package io.github.imusteadicam.jaer;

import java.util.Locale;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;
import java.util.logging.Level;
import net.sf.jaer.eventprocessing.EventFilter;

/**
 * Unexpected exceptions caught at the filter's entry points (any thread): counted, the first logged with
 * its cause, and the count and the last one shown in the status.
 */
final class FaultCounter {
    private final AtomicLong faults = new AtomicLong();
    private final AtomicBoolean logged = new AtomicBoolean();
    private volatile String last;

    /** Counts an exception caught in {@code where}; logs the first with its cause. */
    void count(String where, Throwable e) {
        faults.incrementAndGet();
        last = where + ": " + e;
        if (logged.compareAndSet(false, true)) {
            EventFilter.log.log(Level.WARNING, "ImuSteadicam: unexpected " + e + " in " + where + "; the filter carries on (packets "
                    + "pass unchanged while it recurs) and counts further errors in its status", e);
        }
    }

    long count() {
        return faults.get();
    }

    /** {@code status}, followed by the count of errors and the last one when there were any. */
    String appendTo(String status) {
        long n = faults.get();
        return n == 0 ? status : status + String.format(Locale.ROOT, "; %,d internal error%s, packets passed unchanged "
                + "(last: %s; see the log)", n, n == 1 ? "" : "s", last);
    }
}

package io.github.imusteadicam.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** The one hold-back rule: events at or after the newest IMU sample wait, at most the cap of them. */
class HoldBackTest {
    private static final long[] T = {10, 20, 30, 30, 40, 50, 60};

    @Test
    void anEventAtTheNewestSampleWaitsForTheNext() {
        assertTrue(HoldBack.waits(100, 100));
        assertTrue(HoldBack.waits(101, 100));
        assertFalse(HoldBack.waits(99, 100));
    }

    @Test
    void underTheCapTheTailFromTheCoveredTimeWaits() {
        assertEquals(40, HoldBack.waitFromUs(T, T.length, 40, 3), "40, 50, 60 wait: exactly the cap");
        assertEquals(70, HoldBack.waitFromUs(T, T.length, 70, 0), "nothing waits: the cap does not matter");
    }

    @Test
    void overTheCapTheOldestGoOnAndAtMostTheCapWait() {
        assertEquals(60, HoldBack.waitFromUs(T, T.length, 25, 1), "only 60 waits");
        assertEquals(40, HoldBack.waitFromUs(T, T.length, 25, 3), "40, 50, 60 wait");
        // the cap would split the two events at t=30: both go on, so fewer than the cap wait
        assertEquals(31, HoldBack.waitFromUs(T, T.length, 25, 4));
        assertEquals(Long.MAX_VALUE, HoldBack.waitFromUs(T, T.length, 25, 0), "a cap of 0 holds nothing");
        assertEquals(1 << 20, HoldBack.MAX_HELD_EVENTS);
    }
}

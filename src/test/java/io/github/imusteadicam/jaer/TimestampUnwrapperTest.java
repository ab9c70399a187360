package io.github.imusteadicam.jaer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class TimestampUnwrapperTest {

    @Test
    void continuesAcrossTheIntOverflow() {
        TimestampUnwrapper u = new TimestampUnwrapper(100_000);
        long start = Integer.MAX_VALUE - 1500L;
        for (long t = start; t < start + 5_000_000_000L; t += 1000) { // more than one full 2^32 wrap
            assertEquals(t, u.unwrap((int) t));
            assertFalse(u.jumped());
        }
        assertEquals(0, u.jumps());
    }

    @Test
    void stepsTakenByTheCallerAndAdvanceToContinueTheSameTimeline() {
        TimestampUnwrapper u = new TimestampUnwrapper(100_000);
        TimestampUnwrapper ref = new TimestampUnwrapper(100_000);
        int base = Integer.MAX_VALUE - 300;
        long baseUs = u.unwrap(base);
        ref.unwrap(base);
        // a caller's run of events across the overflow, unwrapped against the run's first event
        int[] raws = {base + 100, base + 50, base + 400, base + 900};
        long t = 0;
        for (int raw : raws) {
            t = TimestampUnwrapper.step(baseUs, base, raw);
            assertEquals(ref.unwrap(raw), t);
        }
        assertEquals((long) Integer.MAX_VALUE + 600, t);
        u.advanceTo(base + 900, t);
        assertEquals(ref.unwrap(base + 2000), u.unwrap(base + 2000));
        assertFalse(u.jumped());
        int back = base + 2000 - 1_000_000; // 1 s back from the advanced state: a jump
        assertEquals(back, u.unwrap(back));
        assertTrue(u.jumped());
        assertEquals(1, u.jumps());
    }

    @Test
    void smallBackwardStepsAreNotJumps() {
        TimestampUnwrapper u = new TimestampUnwrapper(100_000);
        assertEquals(500_000, u.unwrap(500_000));
        assertEquals(450_000, u.unwrap(450_000));
        assertFalse(u.jumped());
        assertEquals(400_001, u.unwrap(400_001)); // 99.999 ms back from 500 ms: still the same timeline
        assertFalse(u.jumped());
    }

    @Test
    void aLargeBackwardStepIsAJumpAndRestartsAtTheRawValue() {
        TimestampUnwrapper u = new TimestampUnwrapper(100_000);
        u.unwrap(Integer.MAX_VALUE - 10);
        long after = u.unwrap(Integer.MIN_VALUE + 10); // across the overflow: +21 us
        assertEquals((long) Integer.MAX_VALUE + 11, after);
        u.unwrap(Integer.MIN_VALUE + 5_000_000); // 2^31 + 5 s
        // back to 3 us is +2^31 - 5 s in int arithmetic: indistinguishable from a forward step, so not a jump
        assertEquals((1L << 32) + 3, u.unwrap(3), "read as raw 3 of the next 2^32 epoch");
        assertFalse(u.jumped());
        u.unwrap(7_000_000);
        assertEquals(3, u.unwrap(3), "7 s back to 3 us: a timestamp reset");
        assertTrue(u.jumped());
        assertEquals(1, u.jumps());
        assertEquals(1003, u.unwrap(1003));
        assertFalse(u.jumped());
    }

    @Test
    void alignsToAnotherClockOfTheSameSource() {
        TimestampUnwrapper imu = new TimestampUnwrapper(1_000_000);
        TimestampUnwrapper events = new TimestampUnwrapper(100_000);
        imu.unwrap(Integer.MAX_VALUE - 100);
        imu.unwrap(Integer.MIN_VALUE + 100); // wrapped: value 2^31 + 100
        events.restartOn(imu);
        assertEquals((long) Integer.MAX_VALUE + 151, events.unwrap(Integer.MIN_VALUE + 150), "started on imu's timeline");
        events.unwrap(5_000_000);
        events.unwrap(0); // jump
        assertTrue(events.jumped());
        imu.unwrap(5);
        assertEquals(imu.lastUs() - 5, events.alignTo(imu));
    }

    @Test
    void rejectsANonPositiveThreshold() {
        assertThrows(IllegalArgumentException.class, () -> new TimestampUnwrapper(0));
    }
}

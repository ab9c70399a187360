package io.github.imusteadicam.batch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.imusteadicam.core.Stabilizer;
import io.github.imusteadicam.core.StabilizerConfig;
import io.github.imusteadicam.core.StabilizerStats;
import io.github.imusteadicam.core.warp.OutputMode;
import io.github.imusteadicam.eval.SimulatedEvaluation;
import io.github.imusteadicam.io.RecordingChunk;
import io.github.imusteadicam.sim.SimulatedRecording;
import io.github.imusteadicam.sim.SimulationPresets;
import org.junit.jupiter.api.Test;

/** The feeding loop: hold-back turns extrapolation into interpolation, loses nothing and keeps time order. */
class ChunkStabilizerTest {
    static final SimulatedRecording REC = SimulationPresets.paperFig5Shake(7, 300_000).collect();

    /** Runs the recording through in 10 ms slices; returns the counts and checks the output order. */
    static StabilizerStats run(boolean holdBack, long[] written) {
        StabilizerConfig cfg = new StabilizerConfig(SimulatedEvaluation.geometryOf(REC.camera()));
        ChunkStabilizer feeder = new ChunkStabilizer(new Stabilizer(cfg), OutputMode.FLAG, holdBack);
        RecordingChunk chunk = new RecordingChunk(1024, 64);
        long last = Long.MIN_VALUE;
        try (SimulatedRecordingReader r = new SimulatedRecordingReader(REC, "sim")) {
            while (true) {
                boolean more = r.read(chunk);
                if (more) {
                    feeder.process(chunk);
                } else {
                    feeder.flush();
                }
                for (RecordingChunk out = feeder.next(); out != null; out = feeder.next()) {
                    for (int i = 0; i < out.events.size; i++) {
                        assertTrue(out.events.timestampUs[i] >= last, "events leave in time order");
                        last = out.events.timestampUs[i];
                    }
                    written[0] += out.events.size;
                    written[1] += out.imu.size;
                }
                if (!more) {
                    break;
                }
            }
        }
        return feeder.stabilizer().stats();
    }

    @Test
    void holdBackInterpolatesWhatTheSliceEdgeWouldExtrapolate() {
        long[] with = new long[2];
        long[] without = new long[2];
        StabilizerStats h = run(true, with);
        StabilizerStats n = run(false, without);
        assertEquals(REC.size(), with[0], "every event written once");
        assertEquals(REC.size(), without[0]);
        assertEquals(REC.imu.size, with[1], "every IMU sample written once");
        assertTrue(n.extrapolated > 1000, "slices end after the newest IMU sample: " + n);
        // only the events after the last IMU sample of the file remain extrapolated
        long lastImu = REC.imu.timestampUs[REC.imu.size - 1];
        long afterLastImu = 0;
        for (int i = 0; i < REC.size(); i++) {
            afterLastImu += REC.events.timestampUs[i] >= lastImu ? 1 : 0;
        }
        assertEquals(afterLastImu, h.extrapolated + h.held, "with hold-back " + h + " / without " + n);
        assertEquals(n.interpolated + n.extrapolated + n.held, h.interpolated + h.extrapolated + h.held);
    }

    @Test
    void heldEventsAreBounded() {
        StabilizerConfig cfg = new StabilizerConfig(SimulatedEvaluation.geometryOf(REC.camera()));
        ChunkStabilizer feeder = new ChunkStabilizer(new Stabilizer(cfg), OutputMode.DROP, true, 100);
        RecordingChunk chunk = new RecordingChunk(1024, 64);
        try (SimulatedRecordingReader r = new SimulatedRecordingReader(REC, "sim")) {
            while (r.read(chunk)) {
                feeder.process(chunk);
                while (feeder.next() != null) {
                    // written
                }
                assertTrue(feeder.heldEvents() <= 100, "held " + feeder.heldEvents());
            }
        }
    }

    /**
     * AEDAT-4's packets: each chunk's IMU lags its events by 10 ms, as when an IMU packet follows the
     * events packet it overlaps. Whatever the feeder returns, written chunk after chunk (each merged in
     * time order by the writer), must be one stream in time order: no record older than one written before.
     */
    @Test
    void imuThatLagsTheEventsStillLeavesInTimeOrder() {
        ChunkStabilizer feeder = new ChunkStabilizer(new Stabilizer(new StabilizerConfig(
                SimulatedEvaluation.geometryOf(REC.camera()))), OutputMode.FLAG, true);
        RecordingChunk chunk = new RecordingChunk(1024, 64);
        long newestWritten = Long.MIN_VALUE;
        int imuWritten = 0;
        for (int k = 0; k <= 10; k++) {
            chunk.clear();
            if (k < 10) {
                for (long t = k * 20_000L; t < (k + 1) * 20_000L; t += 100) {
                    chunk.events.add(t, 50, 50, true);
                }
                for (long t = Math.max(0, k * 20_000L - 10_000); t < (k + 1) * 20_000L - 10_000; t += 1000) {
                    chunk.imu.add(t, 0, 0, 0, 0, -1, 0, 25);
                }
                feeder.process(chunk);
            } else {
                feeder.flush();
            }
            for (RecordingChunk out = feeder.next(); out != null; out = feeder.next()) {
                long oldest = Long.MAX_VALUE;
                long newest = Long.MIN_VALUE;
                for (int i = 0; i < out.events.size; i++) {
                    oldest = Math.min(oldest, out.events.timestampUs[i]);
                    newest = Math.max(newest, out.events.timestampUs[i]);
                }
                for (int j = 0; j < out.imu.size; j++) {
                    oldest = Math.min(oldest, out.imu.timestampUs[j]);
                    newest = Math.max(newest, out.imu.timestampUs[j]);
                }
                imuWritten += out.imu.size;
                if (oldest != Long.MAX_VALUE) {
                    assertTrue(oldest >= newestWritten, "a record at " + oldest + " us after one at " + newestWritten);
                    newestWritten = Math.max(newestWritten, newest);
                }
            }
        }
        assertEquals(190, imuWritten, "every IMU sample written once");
    }
}

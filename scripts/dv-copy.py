#!/usr/bin/env python3
"""Copies the events and IMU samples of an AEDAT-4 file with dv-processing (dv.io.MonoCameraRecording to
dv.io.MonoCameraWriter, LZ4 as DV records): the reference speed for `steadicam stabilize` on the same file.

usage: dv-copy.py IN.aedat4 OUT.aedat4     prints: events, IMU samples, wall seconds, M events/s
Needs dv-processing 2.0.4 (pip), e.g. in the venv that .ci/dv-check.sh makes under target/dv-venv.
"""
import sys
import time

import dv_processing as dv


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    start = time.perf_counter()
    rec = dv.io.MonoCameraRecording(sys.argv[1])
    config = dv.io.MonoCameraWriter.EventOnlyConfig(rec.getCameraName(), rec.getEventResolution(), dv.CompressionType.LZ4)
    has_imu = rec.isImuStreamAvailable()
    if has_imu:
        config.addImuStream()
    writer = dv.io.MonoCameraWriter(sys.argv[2], config)
    events = 0
    imus = 0
    pending_imu = None
    while True:
        batch = rec.getNextEventBatch()
        if batch is None:
            break
        writer.writeEvents(batch)
        events += len(batch)
        # the IMU up to the batch's end, so that both streams go out interleaved in time as they came
        while has_imu:
            if pending_imu is None:
                pending_imu = rec.getNextImuBatch()
                if pending_imu is None:
                    has_imu = False
                    break
            if len(pending_imu) > 0 and pending_imu[0].timestamp > batch.getHighestTime():
                break
            for s in pending_imu:
                writer.writeImu(s)
            imus += len(pending_imu)
            pending_imu = None
    while has_imu:
        b = pending_imu if pending_imu is not None else rec.getNextImuBatch()
        pending_imu = None
        if b is None:
            break
        for s in b:
            writer.writeImu(s)
        imus += len(b)
    del writer  # closes the file: writes its data table
    wall = time.perf_counter() - start
    print(f"{events} events, {imus} IMU samples, {wall:.3f} s, {events / wall / 1e6:.2f} M events/s")


if __name__ == "__main__":
    main()

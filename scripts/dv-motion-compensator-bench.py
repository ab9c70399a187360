#!/usr/bin/env python3
"""Times dv-processing 2.0.4's dv.kinematics.MotionCompensator against this project's core warp on one file.

Usage (from the project folder, after `mvn -B -q -Pbench package -DskipTests` and with dv-processing 2.0.4
in a venv, e.g. target/dv-venv as .ci/dv-check.sh makes it):

    target/dv-venv/bin/python scripts/dv-motion-compensator-bench.py FILE.aedat4 [--rounds 7] [--slice-us 10000]
        [--java $JAVA25_HOME/bin/java] [--focal-px 324.3]

MotionCompensator takes camera poses, not gyro rates: the file's gyro samples are integrated into one
rotation per IMU sample (quaternion, axes as stored in the file), pushed as poses in time order; the events
go in slices of --slice-us, each compensated with generateEvents() once the poses reach 20 ms past the slice
(the most look-ahead MotionCompensator asks for); the file's last 20 ms, past its last pose, are left out. The timed part per slice is accept(events) +
generateEvents(); pushing the poses is timed apart. Times are per event put in (MotionCompensator
drops the events it maps off the array; both counts are printed). Every slice must come back compensated
(getInfo().transformsAvailable), or the script stops. The core side is
io.github.imusteadicam.bench.FileWarpTimingMain (same file, same slices, its own warm-up, medians of 21
rounds) in a fresh JVM; the two alternate, --rounds times. Printed: ns per event, wall and thread CPU time,
per round and as medians, and the ratios of the CPU medians.
"""
import argparse
import math
import statistics
import subprocess
import sys
import time

import dv_processing as dv
import numpy as np


def read(path):
    rec = dv.io.MonoCameraRecording(path)
    events = dv.EventStore()
    while True:
        b = rec.getNextEventBatch()
        if b is None:
            break
        events.add(b)
    imu = []
    while True:
        b = rec.getNextImuBatch()
        if b is None:
            break
        imu.extend(b)
    return rec.getEventResolution(), events, imu


def poses(imu):
    """One camera rotation per IMU sample, the gyro (deg/s) integrated as body rates with the midpoint rule."""
    out = []
    q = np.array([1.0, 0.0, 0.0, 0.0])
    prev = None
    for s in imu:
        if prev is not None:
            dt = (s.timestamp - prev.timestamp) * 1e-6
            w = np.radians([(s.gyroscopeX + prev.gyroscopeX) / 2, (s.gyroscopeY + prev.gyroscopeY) / 2,
                            (s.gyroscopeZ + prev.gyroscopeZ) / 2])
            angle = float(np.linalg.norm(w)) * dt
            if angle > 0:
                ax = w / np.linalg.norm(w)
                h = math.sin(angle / 2)
                dq = np.array([math.cos(angle / 2), ax[0] * h, ax[1] * h, ax[2] * h])
                a1, b1, c1, d1 = q
                a2, b2, c2, d2 = dq
                q = np.array([a1 * a2 - b1 * b2 - c1 * c2 - d1 * d2, a1 * b2 + b1 * a2 + c1 * d2 - d1 * c2,
                              a1 * c2 - b1 * d2 + c1 * a2 + d1 * b2, a1 * d2 + b1 * c2 - c1 * b2 + d1 * a2])
                q /= np.linalg.norm(q)
        out.append(dv.kinematics.Transformationf(int(s.timestamp), np.zeros(3, dtype=np.float32),
                                                 (float(q[0]), float(q[1]), float(q[2]), float(q[3]))))
        prev = s
    return out


def dv_round(resolution, focal_px, events, transforms, slice_us):
    """One pass over the file; returns (wall, thread CPU, process CPU, poses' wall ns per event in, events in, out)."""
    geometry = dv.camera.CameraGeometry(focal_px, focal_px, (resolution[0] - 1) / 2, (resolution[1] - 1) / 2,
                                        resolution)
    mc = dv.kinematics.MotionCompensator(geometry)
    t0 = events.getLowestTime()
    t_end = min(events.getHighestTime(), transforms[-1].getTimestamp() - 20000)  # poses must reach past a slice
    slices = []
    t = t0
    while t <= t_end:
        slices.append(events.sliceTime(t, min(t + slice_us, t_end + 1)))
        t += slice_us
    wall = cpu = proc = pose_wall = 0
    next_pose = 0
    out = n = 0
    for s in slices:
        if s.size() == 0:
            continue
        horizon = s.getHighestTime() + 20000
        p0 = time.perf_counter_ns()
        while next_pose < len(transforms) and transforms[next_pose].getTimestamp() <= horizon:
            mc.accept(transforms[next_pose])
            next_pose += 1
        pose_wall += time.perf_counter_ns() - p0
        c0 = time.thread_time_ns()
        q0 = time.process_time_ns()
        w0 = time.perf_counter_ns()
        mc.accept(s)
        compensated = mc.generateEvents()
        wall += time.perf_counter_ns() - w0
        cpu += time.thread_time_ns() - c0
        proc += time.process_time_ns() - q0
        if not mc.getInfo().transformsAvailable:
            sys.exit("MotionCompensator did not compensate the slice at %d us (no poses around it)" % s.getLowestTime())
        out += compensated.size()
        n += s.size()
    return wall / n, cpu / n, proc / n, pose_wall / n, n, out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("file")
    ap.add_argument("--rounds", type=int, default=7)
    ap.add_argument("--slice-us", type=int, default=10000)
    ap.add_argument("--focal-px", type=float, default=324.3, help="focal length in pixels (simulated 6 mm lens)")
    ap.add_argument("--java", default="java")
    ap.add_argument("--classpath", default="target/benchmarks.jar")
    a = ap.parse_args()
    resolution, events, imu = read(a.file)
    transforms = poses(imu)
    print("file %s: %d events, %d IMU samples, %dx%d px; slices of %d us; dv-processing %s"
          % (a.file, events.size(), len(imu), resolution[0], resolution[1], a.slice_us, dv.__version__))
    dv_wall, dv_cpu, core = [], [], {}
    for r in range(a.rounds):
        dv_round(resolution, a.focal_px, events, transforms, a.slice_us)  # warm-up pass
        w, c, pc, p, n, out = dv_round(resolution, a.focal_px, events, transforms, a.slice_us)
        dv_wall.append(w)
        dv_cpu.append(c)
        print("round %d MotionCompensator: wall %.2f, thread CPU %.2f, process CPU %.2f ns/event (poses %.2f ns/event apart), "
              "%d events in, %d out" % (r + 1, w, c, pc, p, n, out), flush=True)
        res = subprocess.run([a.java, "--enable-native-access=ALL-UNNAMED", "-cp", a.classpath,
                              "io.github.imusteadicam.bench.FileWarpTimingMain", a.file, str(a.slice_us)],
                             capture_output=True, text=True)
        if res.returncode != 0:
            sys.exit("FileWarpTimingMain failed (exit %d; is %s built?):\n%s" % (res.returncode, a.classpath, res.stderr))
        for line in res.stdout.splitlines():
            print("round %d %s" % (r + 1, line), flush=True)
            parts = line.split()
            model = parts[1]
            cpu = float(line.split("thread CPU ")[1].split()[0])
            copy = float(line.split("copy baseline thread CPU ")[1].split()[0])
            core.setdefault(model, []).append((cpu, copy))
    mc_cpu = statistics.median(dv_cpu)
    print("MotionCompensator medians of %d rounds: wall %.2f, thread CPU %.2f ns/event"
          % (a.rounds, statistics.median(dv_wall), mc_cpu))
    for model, v in core.items():
        cpu = statistics.median(x[0] for x in v)
        copy = statistics.median(x[1] for x in v)
        print("core %s medians of %d JVMs: thread CPU %.2f ns/event; MotionCompensator / core %.1fx; core / copy %.2fx"
              % (model, len(v), cpu, mc_cpu / cpu, cpu / copy))


if __name__ == "__main__":
    main()

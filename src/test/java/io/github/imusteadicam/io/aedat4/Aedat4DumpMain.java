package io.github.imusteadicam.io.aedat4;

import java.nio.file.Path;
import java.util.Arrays;

/** Prints what the reader sees in AEDAT-4 files (a developer aid, not a test). */
public final class Aedat4DumpMain {
    private Aedat4DumpMain() {}

    public static void main(String[] args) throws Exception {
        for (String a : args) {
            Aedat4Summary s = Aedat4Summary.of(Path.of(a));
            System.out.println("== " + a + " " + s.info.sensor() + " " + s.info.widthPx() + "x" + s.info.heightPx() + " imu=" + s.info.hasImu());
            System.out.printf("events %d t0 %d t1 %d on %d x %d..%d y %d..%d sumx %d sumy %d chunks %d%n", s.events, s.t0, s.t1,
                    s.eventsOn, s.xMin, s.xMax, s.yMin, s.yMax, s.sumX, s.sumY, s.chunks);
            s.firstEvents.forEach(e -> System.out.println("  ev " + Arrays.toString(e)));
            System.out.printf("imu %d t0 %d t1 %d%n", s.imu, s.imuT0, s.imuT1);
            String[] names = {"temp", "ax", "ay", "az", "gx", "gy", "gz"};
            for (int k = 0; k < 7; k++) {
                System.out.printf("  %s min %.4f max %.4f mean %.4f%n", names[k], s.min[k], s.max[k], s.mean(k));
            }
            for (int i = 0; i < s.firstImu.size(); i++) {
                System.out.println("  imu " + s.firstImuT[i] + " " + Arrays.toString(s.firstImu.get(i)));
            }
            System.out.println("triggers " + s.triggers + " frames " + s.frames + " other " + s.otherPackets);
            s.firstTriggers.forEach(t -> System.out.println("  trig " + t.timestampUs() + " type " + t.payload()[0]));
        }
    }
}

package io.github.imusteadicam.io;

import io.github.imusteadicam.core.imu.AxisMapping;

/**
 * What a recording's header says.
 *
 * @param format the file's format; null for a recording made in memory (the simulator's), which
 *     {@link #formatName()} calls "simulated"
 * @param sensor sensor or camera name as the header gives it (e.g. "DAVIS240C", "DAVIS346_00000002")
 * @param widthPx sensor width in pixels (0 when unknown)
 * @param heightPx sensor height in pixels (0 when unknown)
 * @param hasImu whether the header declares an IMU stream (a file may still contain none)
 * @param gyroAxes the mapping of this source's gyro axes to the camera frame
 * @param gyroLsbPerDegPerS the gyro scale used to convert raw words (0 when the format stores floats)
 * @param accelLsbPerG the accelerometer scale (0 when the format stores floats)
 * @param headerText the header as text (AEDAT-2 comment lines, AEDAT-4 XML description), for {@code info}
 */
public record RecordingInfo(
        RecordingFormat format,
        String sensor,
        int widthPx,
        int heightPx,
        boolean hasImu,
        AxisMapping gyroAxes,
        double gyroLsbPerDegPerS,
        double accelLsbPerG,
        String headerText) {

    /** The format as summaries, reports and provenance print it: "AEDAT-2.0" etc., or "simulated". */
    public String formatName() {
        return format != null ? format.formatName() : "simulated";
    }
}

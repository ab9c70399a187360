package io.github.imusteadicam.io;

import java.util.Locale;

/**
 * The iniVation sensors this package knows by name: pixel array size, which AEDAT-2 address layout jAER
 * uses for them, and their names in jAER ({@code # AEChip:} class) and cAER ({@code #Source} line).
 *
 * @param name canonical short name
 * @param widthPx pixel columns
 * @param heightPx pixel rows
 * @param dvs128Addresses true for the DVS128 AEDAT-2 layout (x bits 1..7, y bits 8..14, bit 0 = OFF),
 *     false for the DAVIS layout (y bits 22..30, x bits 12..21, polarity bit 11, IMU and APS words)
 * @param hasImu whether the camera has an IMU
 * @param jaerChipClass fully qualified jAER AEChip class for a written AEDAT-2 header
 * @param caerName the name cAER writes in an AEDAT-3.1 {@code #Source} line
 */
public record SensorModel(String name, int widthPx, int heightPx, boolean dvs128Addresses, boolean hasImu,
        String jaerChipClass, String caerName) {

    private static final String DAVIS_PKG = "eu.seebetter.ini.chips.davis.";

    // Sizes from jAER's chip classes (WIDTH_PIXELS/HEIGHT_PIXELS) and libcaer.
    public static final SensorModel DVS128 = new SensorModel("DVS128", 128, 128, true, false,
            "ch.unizh.ini.jaer.chip.retina.DVS128", "DVS128");
    public static final SensorModel DAVIS240 = new SensorModel("DAVIS240C", 240, 180, false, true,
            DAVIS_PKG + "DAVIS240C", "DAVIS240C");
    public static final SensorModel DAVIS346 = new SensorModel("DAVIS346B", 346, 260, false, true,
            DAVIS_PKG + "Davis346B", "DAVIS346B");
    public static final SensorModel DAVIS128 = new SensorModel("DAVIS128", 128, 128, false, true,
            DAVIS_PKG + "Davis128", "DAVIS128");
    public static final SensorModel DAVIS208 = new SensorModel("DAVIS208", 208, 192, false, true,
            DAVIS_PKG + "Davis208PixelParade", "DAVIS208");
    public static final SensorModel DAVIS640 = new SensorModel("DAVIS640", 640, 480, false, true,
            DAVIS_PKG + "Davis640", "DAVIS640");

    private static final SensorModel[] ALL = {DVS128, DAVIS240, DAVIS346, DAVIS128, DAVIS208, DAVIS640};

    /**
     * The model for a jAER chip class name (simple or qualified, e.g. "DAVIS240C", "Davis346red"), a cAER
     * source name (e.g. "DAVIS346Cbsi") or a DV camera name (e.g. "DAVIS346_00000002"); null if unknown.
     */
    public static SensorModel byName(String sensorName) {
        if (sensorName == null) {
            return null;
        }
        String s = sensorName.trim();
        int dot = s.lastIndexOf('.');
        s = s.substring(dot + 1).toLowerCase(Locale.ROOT);
        if (s.startsWith("dvs128")) {
            return DVS128;
        }
        if (s.startsWith("davis240") || s.startsWith("dvs240")) {
            return DAVIS240;
        }
        if (s.startsWith("davis346")) {
            return DAVIS346;
        }
        if (s.startsWith("davis128")) {
            return DAVIS128;
        }
        if (s.startsWith("davis208")) {
            return DAVIS208;
        }
        if (s.startsWith("davis640")) {
            return DAVIS640;
        }
        return null;
    }

    /** A DAVIS model with this array size (for writing a stream of unknown sensor name); null if none. */
    public static SensorModel davisBySize(int widthPx, int heightPx) {
        for (SensorModel m : ALL) {
            // 128x128 is ambiguous (DVS128 or DAVIS128): only chosen by name
            if (!m.dvs128Addresses && m != DAVIS128 && m.widthPx == widthPx && m.heightPx == heightPx) {
                return m;
            }
        }
        return null;
    }
}

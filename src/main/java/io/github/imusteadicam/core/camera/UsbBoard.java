package io.github.imusteadicam.core.camera;

/**
 * The USB boards of iniVation's event cameras: vendor id 0x152A (Thesycon) and the product ids of
 * libcaer's device sources. A board may carry several sensors ({@link SensorPreset#usbBoard}).
 */
public enum UsbBoard {
    DVS128(0x8400, "DVS128"),
    DVXPLORER(0x8419, "DVXplorer"),
    DAVIS_FX3(0x841A, "DAVIS (FX3 board: DAVIS346, DAVIS640)"),
    DAVIS_FX2(0x841B, "DAVIS (FX2 board: DAVIS240A/B/C)");

    public static final int VENDOR_THESYCON = 0x152A;

    public final int productId;
    /** What a user is told the device is. */
    public final String label;

    UsbBoard(int productId, String label) {
        this.productId = productId;
        this.label = label;
    }

    /** The board with these ids, or null when they are not an event camera known here. */
    public static UsbBoard byIds(int vendorId, int productId) {
        if ((vendorId & 0xFFFF) != VENDOR_THESYCON) {
            return null;
        }
        for (UsbBoard b : values()) {
            if (b.productId == (productId & 0xFFFF)) {
                return b;
            }
        }
        return null;
    }
}

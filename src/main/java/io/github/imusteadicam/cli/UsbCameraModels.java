package io.github.imusteadicam.cli;

/**
 * Event cameras by USB vendor/product id. iniVation devices use the Thesycon vendor id 0x152A with
 * product ids from libcaer's device sources: DVS128 0x8400, DVXplorer 0x8419, DAVIS FX3 0x841A,
 * DAVIS FX2 (DAVIS240 A/B/C) 0x841B.
 */
final class UsbCameraModels {
    static final int VENDOR_THESYCON = 0x152A;

    /** iniVation's documented udev rule (file /etc/udev/rules.d/65-inivation.rules). */
    static final String UDEV_RULE = "SUBSYSTEM==\"usb\", ATTR{idVendor}==\"152a\", ATTR{idProduct}==\"84[0-1]?\", MODE=\"0666\"";

    private UsbCameraModels() {}

    /** The model name, or null when the ids are not an event camera known here. */
    static String modelOf(int vendorId, int productId) {
        if ((vendorId & 0xFFFF) != VENDOR_THESYCON) {
            return null;
        }
        switch (productId & 0xFFFF) {
            case 0x8400:
                return "DVS128";
            case 0x8419:
                return "DVXplorer";
            case 0x841A:
                return "DAVIS (FX3 board: DAVIS346, DAVIS640)";
            case 0x841B:
                return "DAVIS (FX2 board: DAVIS240A/B/C)";
            default:
                return null;
        }
    }

    /** One line per camera: ids, model, bus and address. */
    static String describe(int vendorId, int productId, int bus, int address) {
        String m = modelOf(vendorId, productId);
        return String.format(java.util.Locale.ROOT, "%04x:%04x  %s  (bus %03d, device %03d)", vendorId & 0xFFFF,
                productId & 0xFFFF, m != null ? m : "unknown", bus, address);
    }

    /** What to do when the camera is there but cannot be opened. */
    static String accessDeniedHelp(String camera) {
        return "cannot open " + camera + ": permission denied. Allow USB access to iniVation cameras with a udev rule:\n"
                + "  echo '" + UDEV_RULE + "' | sudo tee /etc/udev/rules.d/65-inivation.rules\n"
                + "  sudo udevadm control --reload-rules && sudo udevadm trigger\n"
                + "then unplug and plug in the camera again.";
    }
}

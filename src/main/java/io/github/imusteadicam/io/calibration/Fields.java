package io.github.imusteadicam.io.calibration;

import java.util.regex.Pattern;

/** Number parsing shared by the JSON and XML readers: plain decimal numbers only, each error naming its field. */
final class Fields {
    /** A decimal number as JSON, ptree and OpenCV write it ("243.1", "0.", "-3.5e-01"); no NaN, no hex, no suffix. */
    private static final Pattern DECIMAL = Pattern.compile("[+-]?(\\d+\\.?\\d*|\\.\\d+)([eE][+-]?\\d+)?");
    private static final Pattern INTEGER = Pattern.compile("[+-]?\\d{1,18}");

    private final String source;

    Fields(String source) {
        this.source = source;
    }

    String source() {
        return source;
    }

    CalibrationFileException error(String field, String reason) {
        return new CalibrationFileException(source, field, reason);
    }

    double decimal(String text, String field) throws CalibrationFileException {
        String t = text.trim();
        if (!DECIMAL.matcher(t).matches()) {
            throw error(field, "not a number: '" + abbreviate(t) + "'");
        }
        double v = Double.parseDouble(t);
        if (!Double.isFinite(v)) {
            throw error(field, "out of range: '" + abbreviate(t) + "'");
        }
        return v;
    }

    long integer(String text, String field) throws CalibrationFileException {
        String t = text.trim();
        if (!INTEGER.matcher(t).matches()) {
            throw error(field, "not an integer: '" + abbreviate(t) + "'");
        }
        return Long.parseLong(t);
    }

    int positiveSize(String text, String field) throws CalibrationFileException {
        long v = integer(text, field);
        if (v <= 0 || v > 65535) {
            throw error(field, "an array size must be 1..65535 pixels, got " + v);
        }
        return (int) v;
    }

    static String abbreviate(String s) {
        return s.length() <= 40 ? s : s.substring(0, 40) + "...";
    }
}

package io.github.imusteadicam.io;

import io.github.imusteadicam.TestData;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

/** Shared test data and hand-built AEDAT files. */
public final class TestFiles {
    private TestFiles() {}

    public static final String DAVIS240_HEADER = "#!AER-DAT2.0\r\n"
            + "# This is a raw AE data file - do not edit\r\n"
            + "# AEChip: eu.seebetter.ini.chips.davis.DAVIS240C\r\n"
            + "#                <entry key=\"ImuGyroScale\" value=\"GyroFullScaleDegPerSec1000\"/>\r\n"
            + "#                <entry key=\"ImuAccelScale\" value=\"ImuAccelScaleG8\"/>\r\n";

    /** The real DAVIS240C recording (see {@link TestData}: skips or fails when it is missing). */
    public static Path translBoxes() {
        return TestData.file(TestData.TRANSL_BOXES);
    }

    /** Builds an AEDAT-2 file: the header text, then (address, timestamp) pairs, then {@code tail} raw bytes. */
    public static Path aedat2(Path dir, String name, String header, int[] addrTs, byte[] tail) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        out.write(header.getBytes(StandardCharsets.ISO_8859_1));
        ByteBuffer b = ByteBuffer.allocate(addrTs.length * 4).order(ByteOrder.BIG_ENDIAN);
        for (int v : addrTs) {
            b.putInt(v);
        }
        out.write(b.array());
        if (tail != null) {
            out.write(tail);
        }
        Path p = dir.resolve(name);
        Files.write(p, out.toByteArray());
        return p;
    }

    public static int dvs(int rawx, int rawy, boolean on) {
        return (rawy << 22) | (rawx << 12) | (on ? 1 << 11 : 0);
    }

    public static int imuWord(int code, int value) {
        return 0x80000C00 | (code << 28) | ((value & 0xFFFF) << 12);
    }

    /** Seven IMU (address, timestamp) pairs for one sample. */
    public static int[] imuSample(int ts, int ax, int ay, int az, int temp, int gx, int gy, int gz) {
        int[] v = {ax, ay, az, temp, gx, gy, gz};
        int[] r = new int[14];
        for (int c = 0; c < 7; c++) {
            r[2 * c] = imuWord(c, v[c]);
            r[2 * c + 1] = ts;
        }
        return r;
    }

    public static int[] concat(int[]... parts) {
        int n = 0;
        for (int[] p : parts) {
            n += p.length;
        }
        int[] r = new int[n];
        int i = 0;
        for (int[] p : parts) {
            System.arraycopy(p, 0, r, i, p.length);
            i += p.length;
        }
        return r;
    }

    public static String aedat3Header(String source) {
        return "#!AER-DAT3.1\r\n#Format: RAW\r\n#Source 1: " + source + "\r\n#Start-Time: 2017-01-01 12:00:00 (TZ+0100)\r\n"
                + "#!END-HEADER\r\n";
    }

    /** A little-endian AEDAT-3 packet header. */
    public static void packetHeader(ByteBuffer b, int type, int size, int overflow, int number, int valid) {
        b.putShort((short) type).putShort((short) 1).putInt(size).putInt(4).putInt(overflow).putInt(number)
                .putInt(number).putInt(valid);
    }

    public static ByteBuffer le(int capacity) {
        return ByteBuffer.allocate(capacity).order(ByteOrder.LITTLE_ENDIAN);
    }

    public static Path write(Path dir, String name, String header, ByteBuffer body) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        out.write(header.getBytes(StandardCharsets.ISO_8859_1));
        out.write(body.array(), 0, body.position());
        Path p = dir.resolve(name);
        Files.write(p, out.toByteArray());
        return p;
    }
}

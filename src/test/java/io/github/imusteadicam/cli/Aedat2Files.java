package io.github.imusteadicam.cli;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

/** Hand-built DAVIS240C AEDAT-2 files for the bad-input tests. */
final class Aedat2Files {
    static final String DAVIS240_HEADER = "#!AER-DAT2.0\r\n"
            + "# AEChip: eu.seebetter.ini.chips.davis.DAVIS240C\r\n"
            + "#                <entry key=\"ImuGyroScale\" value=\"GyroFullScaleDegPerSec1000\"/>\r\n";
    static final String DVS128_HEADER = "#!AER-DAT2.0\r\n# AEChip: ch.unizh.ini.jaer.chip.retina.DVS128\r\n";

    private final ByteArrayOutputStream body = new ByteArrayOutputStream();
    private final String header;

    Aedat2Files(String header) {
        this.header = header;
    }

    Aedat2Files record(int address, int timestampUs) {
        ByteBuffer b = ByteBuffer.allocate(8).order(ByteOrder.BIG_ENDIAN).putInt(address).putInt(timestampUs);
        body.writeBytes(b.array());
        return this;
    }

    Aedat2Files event(int rawx, int rawy, boolean on, int t) {
        return record((rawy << 22) | (rawx << 12) | (on ? 1 << 11 : 0), t);
    }

    /** One 7-word IMU sample (gyro raw words; 32.8 LSB per deg/s). */
    Aedat2Files imu(int t, int gx, int gy, int gz) {
        int[] v = {0, 0, 4096, 0, gx, gy, gz};
        for (int c = 0; c < 7; c++) {
            record(0x80000C00 | (c << 28) | ((v[c] & 0xFFFF) << 12), t);
        }
        return this;
    }

    /** A slow pan: an IMU sample every 1 ms and {@code eventsPerMs} events in between, for {@code ms} ms. */
    Aedat2Files pan(int ms, int eventsPerMs) {
        for (int k = 0; k < ms; k++) {
            int t = 1000 + 1000 * k;
            imu(t, 0, 328, 0);
            for (int e = 0; e < eventsPerMs; e++) {
                event((k + e) % 200 + 20, (e * 7) % 140 + 20, (e & 1) == 0, t + 1 + e * (999 / Math.max(1, eventsPerMs)));
            }
        }
        return this;
    }

    Aedat2Files raw(byte[] bytes) {
        body.writeBytes(bytes);
        return this;
    }

    Path write(Path file) throws IOException {
        ByteArrayOutputStream all = new ByteArrayOutputStream();
        all.writeBytes(header.getBytes(StandardCharsets.ISO_8859_1));
        all.writeBytes(body.toByteArray());
        Files.write(file, all.toByteArray());
        return file;
    }

    int bodyBytes() {
        return body.size();
    }

    static int headerBytes(String header) {
        return header.getBytes(StandardCharsets.ISO_8859_1).length;
    }
}

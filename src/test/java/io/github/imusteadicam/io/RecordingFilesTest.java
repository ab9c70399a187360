package io.github.imusteadicam.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.imusteadicam.core.imu.AxisMapping;
import io.github.imusteadicam.io.aedat2.Aedat2Reader;
import io.github.imusteadicam.io.aedat2.Aedat2Writer;
import io.github.imusteadicam.io.aedat3.Aedat3Reader;
import io.github.imusteadicam.io.aedat3.Aedat3Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class RecordingFilesTest {
    @TempDir
    Path dir;

    Path file(String name, String text) throws Exception {
        Path p = dir.resolve(name);
        Files.write(p, text.getBytes(StandardCharsets.ISO_8859_1));
        return p;
    }

    @Test
    void detectsFormatByMagicNotExtension() throws Exception {
        assertEquals("AEDAT-2.0", RecordingFiles.detectFormat(file("a.bin", TestFiles.DAVIS240_HEADER)));
        assertEquals("AEDAT-3.1", RecordingFiles.detectFormat(file("b.aedat", TestFiles.aedat3Header("DAVIS240C"))));
        assertEquals("AEDAT-4.0", RecordingFiles.detectFormat(file("c.aedat", "#!AER-DAT4.0\r\n\0\0\0\0")));
        assertInstanceOf(Aedat2Reader.class, RecordingFiles.open(file("d.aedat3", TestFiles.DAVIS240_HEADER)));
        assertInstanceOf(Aedat3Reader.class, RecordingFiles.open(file("e.aedat", TestFiles.aedat3Header("DAVIS240C"))));
    }

    @Test
    void rejectsUnknownMagicWithFileAndOffset() throws Exception {
        Path p = file("x.aedat", "#!AER-DAT3.0\r\n");
        RecordingFormatException e = assertThrows(RecordingFormatException.class, () -> RecordingFiles.open(p));
        assertEquals(0, e.byteOffset());
        assertTrue(e.getMessage().contains("x.aedat") && e.getMessage().contains("unsupported AEDAT version"), e.getMessage());
        Path q = file("y.aedat", "hello\n");
        assertTrue(assertThrows(RecordingFormatException.class, () -> RecordingFiles.open(q)).getMessage()
                .contains("not an AEDAT file"));
    }

    @Test
    void writerByExtensionOrFormatName() throws Exception {
        RecordingInfo info = new RecordingInfo("AEDAT-2.0", "DAVIS240C", 240, 180, true, AxisMapping.DAVIS_RAW, 32.8, 4096,
                "");
        try (RecordingWriter w = RecordingFiles.create(dir.resolve("o.aedat"), info, null)) {
            assertInstanceOf(Aedat2Writer.class, w);
        }
        try (RecordingWriter w = RecordingFiles.create(dir.resolve("o.aedat3"), info, null)) {
            assertInstanceOf(Aedat3Writer.class, w);
        }
        try (RecordingWriter w = RecordingFiles.create(dir.resolve("o.dat"), info, "aedat-3.1")) {
            assertInstanceOf(Aedat3Writer.class, w);
        }
        try (RecordingWriter w = RecordingFiles.create(dir.resolve("o.aedat3"), info, "2")) {
            assertInstanceOf(Aedat2Writer.class, w);
        }
        assertThrows(IllegalArgumentException.class, () -> RecordingFiles.create(dir.resolve("o.txt"), info, null));
        assertThrows(IllegalArgumentException.class, () -> RecordingFiles.create(dir.resolve("o.aedat"), info, "aedat5"));
    }

    @Test
    void aedat2WriterRejectsSensorsWithoutAJaerLayout() {
        RecordingInfo info = new RecordingInfo("AEDAT-4.0", "DVXplorer_DXA00093", 640, 480 + 1, true,
                AxisMapping.DV_AEDAT4, 0, 0, "");
        assertThrows(IllegalArgumentException.class, () -> Aedat2Writer.create(dir.resolve("z.aedat"), info));
    }
}

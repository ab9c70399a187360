package io.github.imusteadicam.jaer.it;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import eu.seebetter.ini.chips.davis.DAVIS240C;
import java.io.EOFException;
import java.io.File;
import net.sf.jaer.aemonitor.AEPacketRaw;
import net.sf.jaer.event.EventPacket;
import net.sf.jaer.event.PacketBundle;
import net.sf.jaer.eventio.AEFileInputStreamInterface;
import net.sf.jaer.eventprocessing.FilterChain;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * Real jAER 3.3 file playback of a DAVIS240C AEDAT-2 recording, the way the viewer does it: 20 ms time slices
 * ({@code readPacketByTime}), {@code extractBundle}, {@code FilterChain.filterBundle}; and the legacy path
 * ({@code extractPacket} -> mixed ApsDvsEventPacket -> {@code filterPacket}).
 * <p>
 * The independent decoder (decode_output.txt next to the file) finds 4833 IMU samples and 162771 DVS events.
 * jAER delivers fewer, by its known bugs: the last partial time slice is dropped at end of file
 * (AEFileInputStream throws EOFException and loses the events read so far), and an IMU sample split across
 * two raw packets is lost together with the DVS events after it.
 * The file: system property steadicam.it.aedat, default the translBoxes recording found by TestData.
 */
class RealJaerFilePlaybackIT {

    static final int DECODER_IMU = 4833;
    static final int DECODER_DVS = 162771;
    static File file;
    static DAVIS240C chip;

    @BeforeAll
    static void setUp() {
        String given = System.getProperty("steadicam.it.aedat");
        file = given != null ? new File(given) : io.github.imusteadicam.TestData.file(io.github.imusteadicam.TestData.TRANSL_BOXES).toFile();
        assumeTrue(file.isFile(), "test recording not found: " + file);
        chip = new DAVIS240C();
    }

    @Test
    void typedPlaybackDeliversImuBeforePolarity() throws Exception {
        FilterChain chain = new FilterChain(chip);
        RecordingFilter f = new RecordingFilter(chip);
        chain.add(f);
        f.setFilterEnabled(true);
        AEFileInputStreamInterface in = chip.constuctFileInputStream(file, null);
        int slices = 0;
        try {
            while (true) {
                AEPacketRaw raw;
                try {
                    raw = in.readPacketByTime(20_000);
                } catch (EOFException eof) {
                    break; // jAER drops the partial last slice here
                }
                if (raw == null || raw.getNumEvents() == 0) {
                    break;
                }
                PacketBundle b = chip.getEventExtractor().extractBundle(raw);
                if (b != null && !b.isEmpty()) {
                    chain.filterBundle(b);
                    slices++;
                }
            }
        } finally {
            in.close();
        }
        System.out.printf("typed playback (%s): slices=%d imuDelivered=%d imuUnique=%d dvs=%d (decoder: %d IMU, %d DVS); order prefix %s%n",
                in.getClass().getSimpleName(), slices, f.imuDelivered, f.imuUnique, f.polarityEvents, DECODER_IMU, DECODER_DVS,
                f.order.substring(0, Math.min(12, f.order.length())));
        assertTrue(f.order.toString().startsWith("IP"), "DAVIS extractor puts the IMU packet before the polarity packet");
        assertEquals(f.imuDelivered, f.imuUnique, "AEDAT-2 playback delivers every IMU sample once");
        assertTrue(f.imuDelivered <= DECODER_IMU && f.imuDelivered > DECODER_IMU - 100, "IMU samples: " + f.imuDelivered);
        assertTrue(f.polarityEvents <= DECODER_DVS && f.polarityEvents > DECODER_DVS - 2000, "DVS events: " + f.polarityEvents);
    }

    @Test
    void legacyPlaybackCarriesImuInsideApsDvsPackets() throws Exception {
        FilterChain chain = new FilterChain(chip);
        RecordingFilter f = new RecordingFilter(chip);
        chain.add(f);
        f.setFilterEnabled(true);
        AEFileInputStreamInterface in = chip.constuctFileInputStream(file, null);
        String packetClass = null;
        try {
            while (true) {
                AEPacketRaw raw;
                try {
                    raw = in.readPacketByTime(20_000);
                } catch (EOFException eof) {
                    break;
                }
                if (raw == null || raw.getNumEvents() == 0) {
                    break;
                }
                EventPacket<?> p = chip.getEventExtractor().extractPacket(raw);
                packetClass = p.getClass().getSimpleName() + "<" + p.getEventClass().getSimpleName() + ">";
                chain.filterPacket(p);
            }
        } finally {
            in.close();
        }
        System.out.printf("legacy playback: packet=%s imu=%d dvs=%d other=%d%n", packetClass, f.legacyImu, f.legacyDvs, f.legacyOther);
        assertEquals("ApsDvsEventPacket<ApsDvsEvent>", packetClass);
        assertTrue(f.legacyImu <= DECODER_IMU && f.legacyImu > DECODER_IMU - 100, "IMU samples: " + f.legacyImu);
        assertTrue(f.legacyDvs <= DECODER_DVS && f.legacyDvs > DECODER_DVS - 2000, "DVS events: " + f.legacyDvs);
    }
}

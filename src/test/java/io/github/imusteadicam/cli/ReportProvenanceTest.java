package io.github.imusteadicam.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.google.gson.JsonArray;
import com.google.gson.JsonElement;
import com.google.gson.JsonObject;
import com.google.gson.JsonParser;
import io.github.imusteadicam.batch.RunProvenance;
import io.github.imusteadicam.core.camera.ParameterSource;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** metrics.json says what made the report (tool, version, command, camera with sources) and what made its input. */
class ReportProvenanceTest {
    private static final String USER = ParameterSource.USER.label();
    private static final String DEFAULT = ParameterSource.DEFAULT.label();

    @TempDir
    Path tmp;

    @Test
    void metricsJsonCarriesTheRunsAndTheInputsProvenance() throws Exception {
        Path sim = tmp.resolve("shake.aedat4");
        CliRun s = CliRun.of("simulate", "--preset", "fig5", "--seconds", "0.3", "-o", sim.toString());
        assertEquals(0, s.exitCode(), s.toString());
        Path dir = tmp.resolve("rep");
        CliRun r = CliRun.of("report", sim.toString(), "-o", dir.toString(), "--focal-mm", "6", "--bias", "2,0,0");
        assertEquals(0, r.exitCode(), r.toString());
        JsonObject m = JsonParser.parseString(Files.readString(dir.resolve("metrics.json"))).getAsJsonObject();

        JsonObject p = m.getAsJsonObject("provenance");
        assertTrue(p.get("tool").getAsString().startsWith("imu-steadicam " + RunProvenance.version() + " (Java "), p.toString());
        assertEquals("steadicam report " + sim + " -o " + dir + " --focal-mm 6 --bias 2,0,0", p.get("command").getAsString());
        assertTrue(p.get("created").getAsString().matches("\\d{4}-\\d\\d-\\d\\dT\\d\\d:\\d\\d:\\d\\dZ"), p.toString());
        assertEquals("shake.aedat4 (AEDAT-4.0, DAVIS240C 240x180)", p.get("input").getAsString());
        assertEquals("AEDAT-4.0", m.get("format").getAsString(), "the format as the input's summary names it");
        // 6 mm / 18.5 um = 324.32 px, given by the user; the centre is the default; the bias the user's
        assertEquals("324.32 324.32 (" + USER + ": --focal-mm 6.0)", p.get("camera.focalLengthPx").getAsString());
        assertEquals("119.50 89.50 (" + DEFAULT + ": array centre)", p.get("camera.principalPointPx").getAsString());
        assertEquals("2.0000 0.0000 0.0000 (" + USER + ": --bias)", p.get("imu.gyroBiasDegPerS").getAsString());
        assertTrue(p.get("stabilizer").getAsString().startsWith("model "), p.toString());

        JsonObject cam = m.getAsJsonObject("camera");
        assertEquals(324.324, cam.get("fxPx").getAsDouble(), 1e-3);
        assertEquals(USER, cam.get("focalSource").getAsString());
        assertEquals(DEFAULT, cam.get("centreSource").getAsString());
        assertEquals(USER, cam.get("biasSource").getAsString());

        JsonArray in = m.getAsJsonArray("inputProvenance");
        String simulator = null;
        String inputCommand = null;
        for (JsonElement e : in) {
            JsonObject o = e.getAsJsonObject();
            if (o.has("simulator")) {
                simulator = o.get("simulator").getAsString();
            }
            if (o.has("command")) {
                inputCommand = o.get("command").getAsString();
            }
        }
        assertEquals("preset fig5, sensor davis240, seed 1, 0.300 s", simulator, in.toString());
        assertEquals("steadicam simulate --preset fig5 --seconds 0.3 -o " + sim, inputCommand);
    }

    @Test
    void aRecordingWithoutOursHasNoInputProvenance() throws Exception {
        Path dir = tmp.resolve("rep");
        Path in = CliRun.translBoxes();
        CliRun r = CliRun.of("report", in.toString(), "-o", dir.toString(), "--window-ms", "40");
        assertEquals(0, r.exitCode(), r.toString());
        JsonObject m = JsonParser.parseString(Files.readString(dir.resolve("metrics.json"))).getAsJsonObject();
        assertFalse(m.has("inputProvenance"), m.keySet().toString());
        assertEquals(in.getFileName() + " (AEDAT-2.0, DAVIS240C 240x180)", m.getAsJsonObject("provenance").get("input").getAsString());
        assertEquals("AEDAT-2.0", m.get("format").getAsString());
    }
}

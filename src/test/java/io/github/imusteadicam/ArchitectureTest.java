package io.github.imusteadicam;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/** The layering rule of docs/architecture.md, checked on the sources. */
class ArchitectureTest {
    private static final Path ROOT = Path.of("src/main/java/io/github/imusteadicam");
    private static final Pattern REF = Pattern.compile("\\b(?:import\\s+(?:static\\s+)?)?((?:io\\.github\\.imusteadicam|net\\.sf\\.jaer|eu\\.seebetter|com\\.jogamp|picocli|com\\.google|net\\.jpountz|com\\.github|org\\.usb4java|org\\.hipparchus)[\\w.]*)");

    private static List<String> violations(String layer, List<String> allowedPrefixes) throws IOException {
        return violations(layer, allowedPrefixes, null);
    }

    /** As above, leaving out the files under {@code except} (a sub-folder of the layer checked on its own). */
    private static List<String> violations(String layer, List<String> allowedPrefixes, String except) throws IOException {
        List<String> bad = new ArrayList<>();
        Path skip = except == null ? null : ROOT.resolve(except);
        try (Stream<Path> files = Files.walk(ROOT.resolve(layer))) {
            for (Path f : (Iterable<Path>) files.filter(p -> p.toString().endsWith(".java")
                    && (skip == null || !p.startsWith(skip)))::iterator) {
                for (String line : Files.readAllLines(f)) {
                    String code = line.strip().replaceAll("\"(?:[^\"\\\\]|\\\\.)*\"", "\"\"");
                    if (code.startsWith("*") || code.startsWith("//") || code.startsWith("/*")) {
                        continue;
                    }
                    Matcher m = REF.matcher(code);
                    while (m.find()) {
                        String ref = m.group(1);
                        if (allowedPrefixes.stream().noneMatch(ref::startsWith)) {
                            bad.add(f + ": " + ref);
                        }
                    }
                }
            }
        }
        return bad;
    }

    @Test
    void coreDependsOnNothingElse() throws IOException {
        assertTrue(Files.isDirectory(ROOT.resolve("core")), "run from the project root");
        assertEquals(List.of(), violations("core", List.of("io.github.imusteadicam.core"), "core/calibration"));
    }

    @Test
    void onlyTheCoreCalibrationUsesALibraryTheOptimizer() throws IOException {
        assertEquals(List.of(), violations("core/calibration", List.of("io.github.imusteadicam.core", "org.hipparchus")));
    }

    @Test
    void simAndMetricsDependOnlyOnTheCore() throws IOException {
        for (String layer : List.of("sim", "metrics")) {
            if (Files.isDirectory(ROOT.resolve(layer))) {
                assertEquals(List.of(), violations(layer, List.of("io.github.imusteadicam.core", "io.github.imusteadicam." + layer)), layer);
            }
        }
    }

    @Test
    void ioDoesNotReachIntoEdgesAboveIt() throws IOException {
        assertEquals(List.of(), violations("io", List.of("io.github.imusteadicam.core", "io.github.imusteadicam.io",
                "com.google.flatbuffers", "net.jpountz", "com.github.luben", "com.google.gson")));
    }

    /** The format packages use the core, io's shared part and the codec libraries, never each other. */
    @Test
    void formatPackagesDoNotDependOnEachOther() throws IOException {
        String io = "io.github.imusteadicam.io.";
        for (String f : List.of("aedat2", "aedat3", "aedat4")) {
            assertTrue(Files.isDirectory(ROOT.resolve("io/" + f)), f);
            List<String> bad = new ArrayList<>(violations("io/" + f, List.of("io.github.imusteadicam.core", io,
                    "com.google.flatbuffers", "net.jpountz", "com.github.luben")));
            for (String v : violations("io/" + f, List.of())) {
                String ref = v.substring(v.lastIndexOf(": ") + 2);
                boolean subPackage = ref.startsWith(io) && Character.isLowerCase(ref.charAt(io.length()));
                if (subPackage && !ref.equals(io + f) && !ref.startsWith(io + f + ".")) {
                    bad.add(v);
                }
            }
            assertEquals(List.of(), bad, f);
        }
    }

    /** Only RecordingFormat, io's front door, names the format packages; every other class goes through it. */
    @Test
    void onlyRecordingFormatNamesTheFormatPackages() throws IOException {
        List<String> bad = new ArrayList<>();
        for (String layer : List.of("io", "batch", "report", "cli", "jaer", "eval")) {
            for (String v : violations(layer, List.of())) {
                String file = v.substring(0, v.lastIndexOf(": "));
                String ref = v.substring(v.lastIndexOf(": ") + 2);
                boolean inFormatPackage = file.contains("/io/aedat");
                if (ref.startsWith("io.github.imusteadicam.io.aedat") && !inFormatPackage
                        && !file.endsWith("io/RecordingFormat.java")) {
                    bad.add(v);
                }
            }
        }
        assertEquals(List.of(), bad);
    }

    @Test
    void batchAndReportStayBelowTheCli() throws IOException {
        assertEquals(List.of(), violations("batch", List.of("io.github.imusteadicam.core", "io.github.imusteadicam.io",
                "io.github.imusteadicam.sim", "io.github.imusteadicam.batch")));
        assertEquals(List.of(), violations("report", List.of("io.github.imusteadicam.core", "io.github.imusteadicam.io",
                "io.github.imusteadicam.metrics", "io.github.imusteadicam.batch", "io.github.imusteadicam.report")));
    }
}

package io.github.imusteadicam.build;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Build check (failsafe, after package): bin/steadicam finds Java, refuses one older than 17, and runs the jar. */
class LauncherIT {
    static final Path LAUNCHER = Path.of("bin/steadicam").toAbsolutePath();

    @TempDir
    Path tmp;

    record Run(int code, String out, String err) {}

    static Run run(Map<String, String> env, String... args) throws Exception {
        Assumptions.assumeFalse(System.getProperty("os.name").toLowerCase().contains("win"), "POSIX launcher");
        List<String> cmd = new ArrayList<>(List.of("/bin/sh", LAUNCHER.toString()));
        cmd.addAll(List.of(args));
        ProcessBuilder pb = new ProcessBuilder(cmd);
        pb.environment().putAll(env);
        pb.environment().put("STEADICAM_JAR", Path.of(System.getProperty("steadicam.buildDir", "target"))
                .resolve("steadicam.jar").toAbsolutePath().toString());
        Process p = pb.start();
        p.getOutputStream().close();
        byte[] out = p.getInputStream().readAllBytes();
        byte[] err = p.getErrorStream().readAllBytes();
        assertTrue(p.waitFor(60, TimeUnit.SECONDS));
        return new Run(p.exitValue(), new String(out, StandardCharsets.UTF_8), new String(err, StandardCharsets.UTF_8));
    }

    @Test
    void runsTheJarWithTheJavaOfJavaHome() throws Exception {
        Run r = run(Map.of("JAVA_HOME", System.getProperty("java.home")), "--version");
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().startsWith("steadicam "), r.out());
        Run h = run(Map.of("JAVA_HOME", System.getProperty("java.home")), "--help");
        assertTrue(h.out().contains("Commands:") && h.out().contains("stabilize"), h.out());
    }

    @Test
    void refusesAJavaOlderThan17WithAClearMessage() throws Exception {
        Path jdk = Files.createDirectories(tmp.resolve("jdk11/bin")).getParent();
        Path java = jdk.resolve("bin/java");
        Files.writeString(java, "#!/bin/sh\necho should not run\n");
        assertTrue(java.toFile().setExecutable(true));
        Files.writeString(jdk.resolve("release"), "JAVA_VERSION=\"11.0.2\"\n");
        Run r = run(Map.of("JAVA_HOME", jdk.toString()), "--version");
        assertEquals(1, r.code());
        assertTrue(r.err().contains("version 11.0.2; steadicam needs Java 17 or newer"), r.err());
        assertFalse(r.out().contains("should not run"));
        Run missing = run(Map.of("JAVA_HOME", tmp.resolve("nothing").toString()), "--version");
        assertEquals(1, missing.code());
        assertTrue(missing.err().contains("JAVA_HOME is " + tmp.resolve("nothing")), missing.err());
    }

    /**
     * JDK 25 warns about native access unless it is allowed: an AEDAT-4 command through the launcher prints none.
     * The JDK 25 is the one $JAVA25_HOME names; without it the case is skipped.
     */
    @Test
    void noRestrictedMethodWarningsOnJdk25() throws Exception {
        String home = System.getenv("JAVA25_HOME");
        Assumptions.assumeTrue(home != null && !home.isBlank(), "JAVA25_HOME is not set: set it to a JDK 25 folder to run this case");
        Path jdk25 = Path.of(home);
        assertTrue(Files.isExecutable(jdk25.resolve("bin/java")), "JAVA25_HOME is " + jdk25 + ", which has no bin/java");
        Path out = tmp.resolve("s.aedat4");
        Run sim = run(Map.of("JAVA_HOME", jdk25.toString()), "simulate", "--preset", "fig5", "--seconds", "0.05", "-o", out.toString());
        assertEquals(0, sim.code(), sim.err());
        Run r = run(Map.of("JAVA_HOME", jdk25.toString()), "info", out.toString());
        assertEquals(0, r.code(), r.err());
        assertFalse(sim.err().contains("WARNING") || r.err().contains("WARNING"), sim.err() + r.err());
    }
}

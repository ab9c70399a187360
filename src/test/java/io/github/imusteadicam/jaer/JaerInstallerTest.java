package io.github.imusteadicam.jaer;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.zip.ZipEntry;
import java.util.zip.ZipFile;
import java.util.zip.ZipOutputStream;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Installs into a fake jAER folder that the test builds: dist/jAER.jar with allowlists, jars/, VERSION.txt. */
class JaerInstallerTest {
    @TempDir
    Path tmp;
    Path home;
    Path plugin;
    byte[] originalJar;

    static void writeJar(Path jar, String[][] entries) throws IOException {
        try (ZipOutputStream out = new ZipOutputStream(Files.newOutputStream(jar))) {
            for (String[] e : entries) {
                out.putNextEntry(new ZipEntry(e[0]));
                out.write(e[1].getBytes(StandardCharsets.UTF_8));
                out.closeEntry();
            }
        }
    }

    static String entry(Path jar, String name) throws IOException {
        try (ZipFile z = new ZipFile(jar.toFile()); InputStream in = z.getInputStream(z.getEntry(name))) {
            return new String(in.readAllBytes(), StandardCharsets.UTF_8);
        }
    }

    @BeforeEach
    void fakeJaer() throws IOException {
        home = tmp.resolve("jAER");
        Files.createDirectories(home.resolve("dist"));
        Files.createDirectories(home.resolve("jars"));
        Files.createDirectories(home.resolve("lib"));
        Files.writeString(home.resolve("VERSION.txt"), "3.3.0\n");
        writeJar(home.resolve("dist/jAER.jar"), new String[][] {
            {"META-INF/MANIFEST.MF", "Manifest-Version: 1.0\n"},
            {JaerInstaller.ALLOWLISTS.get(0), "net.sf.jaer.eventprocessing.filter.Steadicam\nnet.sf.jaer.eventprocessing.filter.BackgroundActivityFilter\n"},
            {JaerInstaller.ALLOWLISTS.get(1), "net.sf.jaer.eventprocessing.filter.Steadicam\n"},
            {"net/sf/jaer/Some.class", "not really a class"},
        });
        originalJar = Files.readAllBytes(home.resolve("dist/jAER.jar"));
        plugin = tmp.resolve("imu-steadicam-0.1.0.jar");
        writeJar(plugin, new String[][] {{"io/github/imusteadicam/jaer/ImuSteadicam.class", "filter"}});
    }

    @Test
    void installAddsTheJarAndTheClassNameToBothAllowlistsAndKeepsABackup() throws IOException {
        JaerInstaller inst = new JaerInstaller(home);
        assertFalse(inst.isInstalled());
        inst.install(plugin, false);
        assertTrue(inst.isInstalled());
        Path jar = home.resolve("dist/jAER.jar");
        for (String list : JaerInstaller.ALLOWLISTS) {
            String text = entry(jar, list);
            assertTrue(text.contains("net.sf.jaer.eventprocessing.filter.Steadicam"), "existing names kept");
            assertEquals(1, Arrays.stream(text.split("\n")).filter(JaerInstaller.FILTER_CLASS::equals).count());
        }
        assertEquals("not really a class", entry(jar, "net/sf/jaer/Some.class"));
        assertArrayEquals(Files.readAllBytes(plugin), Files.readAllBytes(home.resolve("jars/imu-steadicam.jar")));
        assertArrayEquals(originalJar, Files.readAllBytes(home.resolve("dist/" + JaerInstaller.BACKUP_NAME)));
    }

    @Test
    void installPutsEveryPresetIntoJaersFilterSettingsFolderAndUninstallTakesThemOutButKeepsEditedOnes() throws IOException {
        java.util.List<String> presets;
        try (java.util.stream.Stream<Path> s = Files.list(Path.of("filters"))) {
            presets = s.map(p -> p.getFileName().toString()).filter(n -> n.endsWith(".xml")).sorted().toList();
        }
        assertTrue(presets.size() >= 6, presets.toString());
        JaerInstaller inst = new JaerInstaller(home);
        String out = inst.install(plugin, false).toString();
        Path dir = home.resolve("filterSettings");
        for (String n : presets) {
            Path installed = dir.resolve("ImuSteadicam-" + n);
            assertArrayEquals(Files.readAllBytes(Path.of("filters", n)), Files.readAllBytes(installed), n);
            assertTrue(out.contains(installed.getFileName().toString()), out);
        }
        Path edited = dir.resolve("ImuSteadicam-" + presets.get(0));
        Files.writeString(edited, "my own settings");
        String again = inst.install(plugin, false).toString();
        assertTrue(again.contains("kept " + edited), again);
        assertEquals("my own settings", Files.readString(edited));
        String removed = inst.uninstall().toString();
        assertTrue(removed.contains("kept " + edited), removed);
        assertEquals("my own settings", Files.readString(edited));
        for (String n : presets.subList(1, presets.size())) {
            assertFalse(Files.exists(dir.resolve("ImuSteadicam-" + n)), n);
        }
    }

    @Test
    void installIsIdempotent() throws IOException {
        JaerInstaller inst = new JaerInstaller(home);
        inst.install(plugin, false);
        byte[] once = Files.readAllBytes(home.resolve("dist/jAER.jar"));
        String second = inst.install(plugin, false).toString();
        assertTrue(second.contains("already"), second);
        assertArrayEquals(once, Files.readAllBytes(home.resolve("dist/jAER.jar")));
        assertArrayEquals(originalJar, Files.readAllBytes(home.resolve("dist/" + JaerInstaller.BACKUP_NAME)));
    }

    @Test
    void uninstallRestoresTheOriginalJar() throws IOException {
        JaerInstaller inst = new JaerInstaller(home);
        inst.install(plugin, false);
        inst.uninstall();
        assertArrayEquals(originalJar, Files.readAllBytes(home.resolve("dist/jAER.jar")));
        assertFalse(Files.exists(home.resolve("jars/imu-steadicam.jar")));
        assertFalse(Files.exists(home.resolve("dist/" + JaerInstaller.BACKUP_NAME)));
        assertFalse(inst.isInstalled());
    }

    @Test
    void uninstallAfterAJaerUpdateOnlyRemovesTheName() throws IOException {
        JaerInstaller inst = new JaerInstaller(home);
        inst.install(plugin, false);
        // A jAER update replaces jAER.jar with a new one that (here) still lists the filter.
        writeJar(home.resolve("dist/jAER.jar"), new String[][] {
            {JaerInstaller.ALLOWLISTS.get(0), "a.New\n" + JaerInstaller.FILTER_CLASS + "\n"},
            {JaerInstaller.ALLOWLISTS.get(1), "a.New\n"},
        });
        inst.uninstall();
        assertEquals("a.New\n", entry(home.resolve("dist/jAER.jar"), JaerInstaller.ALLOWLISTS.get(0)));
    }

    @Test
    void aFolderThatIsNotJaerIsRefusedClearly() throws IOException {
        Path empty = Files.createDirectories(tmp.resolve("notjaer"));
        JaerInstaller.InstallException e = assertThrows(JaerInstaller.InstallException.class,
                () -> new JaerInstaller(empty).install(plugin, false));
        assertTrue(e.getMessage().contains("not a jAER folder") && e.getMessage().contains("jAER.jar"), e.getMessage());
        writeJar(home.resolve("dist/jAER.jar"), new String[][] {{"x.txt", "x"}});
        e = assertThrows(JaerInstaller.InstallException.class, () -> new JaerInstaller(home).install(plugin, false));
        assertTrue(e.getMessage().contains("allowlist"), e.getMessage());
    }

    @Test
    void anUnknownVersionNeedsForce() throws IOException {
        Files.writeString(home.resolve("VERSION.txt"), "2.9.1\n");
        JaerInstaller inst = new JaerInstaller(home);
        JaerInstaller.InstallException e = assertThrows(JaerInstaller.InstallException.class, () -> inst.install(plugin, false));
        assertTrue(e.getMessage().contains("2.9.1") && e.getMessage().contains("--force"), e.getMessage());
        inst.install(plugin, true);
        assertTrue(inst.isInstalled());
    }

    @Test
    void aReadOnlyInstallIsRefusedBeforeAnythingIsWritten() throws IOException {
        Path dist = home.resolve("dist").toAbsolutePath().normalize();
        JaerInstaller inst = new JaerInstaller(home, p -> !p.equals(dist));
        JaerInstaller.InstallException e = assertThrows(JaerInstaller.InstallException.class, () -> inst.install(plugin, false));
        assertTrue(e.getMessage().contains("read-only") && e.getMessage().contains(dist.toString()), e.getMessage());
        assertArrayEquals(originalJar, Files.readAllBytes(home.resolve("dist/jAER.jar")));
        assertFalse(Files.exists(home.resolve("jars/imu-steadicam.jar")));
    }

    @Test
    void aJarWithoutTheFilterIsNotAPluginJar() throws IOException {
        Path other = tmp.resolve("other.jar");
        writeJar(other, new String[][] {{"x/Y.class", "y"}});
        JaerInstaller.InstallException e = assertThrows(JaerInstaller.InstallException.class,
                () -> new JaerInstaller(home).install(other, false));
        assertTrue(e.getMessage().contains("not the plugin jar"), e.getMessage());
        try (OutputStream ignored = Files.newOutputStream(tmp.resolve("touch"))) {
            // nothing: only to show the temp dir is writable
        }
    }
}

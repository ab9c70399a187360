package io.github.imusteadicam.jaer;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.AccessDeniedException;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.attribute.PosixFileAttributeView;
import java.nio.file.attribute.PosixFileAttributes;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Enumeration;
import java.util.HexFormat;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Properties;
import java.util.zip.ZipEntry;
import java.util.zip.ZipFile;
import java.util.zip.ZipOutputStream;

/**
 * Installs the plugin into a jAER folder and takes it out again. jAER 3.3 loads only the filters
 * named in allowlists inside its jAER.jar, so installing is two steps: copy the plugin jar into
 * DIR/jars (the launcher puts every jar there on the class path) and add the filter's class name to
 * both allowlists, after keeping a backup of the original jAER.jar. Both steps are idempotent; a
 * jAER update replaces jAER.jar and undoes the second one, so install again after updating. The
 * ready-made settings (filters/ of the project, bundled in the jar) go into DIR/filterSettings, the folder
 * jAER's filter window opens for "Import preferences..." (jAER runs from DIR). A rewritten jAER.jar keeps
 * the original's POSIX permissions and owner; the backup is taken anew whenever jAER.jar changed since
 * the last install, so that uninstall gives back the jAER of the last update.
 *
 * <p>Uses no jAER types: it edits files only.
 */
public final class JaerInstaller {
    public static final String FILTER_CLASS = "io.github.imusteadicam.jaer.ImuSteadicam";
    public static final List<String> ALLOWLISTS = List.of(
            "net/sf/jaer/util/allowed-subclasses/net.sf.jaer.eventprocessing.EventFilter2D.txt",
            "net/sf/jaer/util/allowed-subclasses/net.sf.jaer.eventprocessing.EventFilter.txt");
    /** jAER versions whose allowlist mechanism this installer knows. */
    public static final List<String> KNOWN_VERSION_PREFIXES = List.of("3.3");
    static final String PLUGIN_JAR_NAME = "imu-steadicam.jar";
    static final String BACKUP_NAME = "jAER.jar.imu-steadicam-backup";
    static final String RECORD_NAME = "imu-steadicam.install.properties";
    /** Where the ready-made settings are in the jar (copied there from filters/ by the build). */
    static final String PRESET_RESOURCES = "io/github/imusteadicam/jaer/presets";
    /** jAER's default folder for filter settings files, relative to the folder jAER runs in. */
    static final String SETTINGS_DIR = "filterSettings";
    /** Prefix of the installed settings files' names, so that they sort together and are known as ours. */
    static final String PRESET_PREFIX = "ImuSteadicam-";

    /** What an install or uninstall did, for the command's output. */
    public record Outcome(List<String> actions) {
        @Override
        public String toString() {
            return String.join(System.lineSeparator(), actions);
        }
    }

    /** A jAER folder that cannot be installed into; the message says what and where. */
    public static final class InstallException extends IOException {
        private static final long serialVersionUID = 1L;

        public InstallException(String message) {
            super(message);
        }
    }

    private final Path jaerHome;
    private final Path jaerJar;
    private final Path jarsDir;
    private final java.util.function.Predicate<Path> writable;
    private final Replacer replacer;

    /**
     * Puts a file written beside {@code target} in its place. The seam through which tests simulate what
     * jAER running on Windows causes: a jar it holds open cannot be replaced.
     */
    interface Replacer {
        void replace(Path written, Path target) throws IOException;
    }

    /** What {@code steadicam jaer status} reports. */
    public record Status(Kind kind, Path jaerHome, String jaerVersion, List<Path> bypassingAllowlists) {
        public enum Kind {
            NOT_INSTALLED,
            INSTALLED,
            /** In dist/jAER.jar, but jAER's development launchers read other allowlists that lack the filter. */
            INSTALLED_BUT_BYPASSED
        }

        @Override
        public String toString() {
            String where = " in " + jaerHome + " (jAER " + jaerVersion + ")";
            return switch (kind) {
                case NOT_INSTALLED -> "not installed" + where;
                case INSTALLED -> "installed" + where;
                case INSTALLED_BUT_BYPASSED -> "installed" + where + " for jAER started from dist/jAER.jar; " + bypassNote(bypassingAllowlists);
            };
        }

        static String bypassNote(List<Path> lists) {
            return "NOT for jAER's development launchers (scripts/run-jaer-fast.sh and .bat, run-jaer-usb-trace.bat): they put "
                    + "build/classes first on the class path, and its allowlist " + lists.get(0) + " does not list " + FILTER_CLASS
                    + ", so jAER drops the filter. Start jAER from dist/jAER.jar, or add the class name to "
                    + String.join(" and ", lists.stream().map(Path::toString).toList()) + " (jAER's build writes them anew)";
        }
    }

    public JaerInstaller(Path jaerHome) {
        this(jaerHome, Files::isWritable, JaerInstaller::atomicReplace);
    }

    /** With a writability probe (tests run as root, for whom every file is writable). */
    JaerInstaller(Path jaerHome, java.util.function.Predicate<Path> writable) {
        this(jaerHome, writable, JaerInstaller::atomicReplace);
    }

    /** With a writability probe and the way files are replaced (tests simulate a locked jar). */
    JaerInstaller(Path jaerHome, java.util.function.Predicate<Path> writable, Replacer replacer) {
        this.writable = writable;
        this.replacer = replacer;
        this.jaerHome = jaerHome.toAbsolutePath().normalize();
        this.jaerJar = this.jaerHome.resolve("dist").resolve("jAER.jar");
        this.jarsDir = this.jaerHome.resolve("jars");
    }

    /** The jAER version from DIR/VERSION.txt (or "unknown"). */
    public String jaerVersion() throws IOException {
        Path v = jaerHome.resolve("VERSION.txt");
        return Files.isRegularFile(v) ? Files.readString(v, StandardCharsets.UTF_8).strip() : "unknown";
    }

    /** Installs {@code pluginJar}; {@code force} accepts a jAER version this installer does not know. */
    public Outcome install(Path pluginJar, boolean force) throws IOException {
        checkJaerFolder();
        checkVersion(force);
        checkPluginJar(pluginJar);
        checkWritable();
        List<String> actions = new ArrayList<>();
        backUp(actions);
        // the allowlists first: when jAER.jar is locked or denied, nothing else has been installed yet
        if (rewriteAllowlists(true, actions)) {
            actions.add("added " + FILTER_CLASS + " to the filter allowlists in " + jaerJar);
        } else {
            actions.add(FILTER_CLASS + " was already in the allowlists of " + jaerJar);
        }
        Path target = jarsDir.resolve(PLUGIN_JAR_NAME);
        Path written = jarsDir.resolve(PLUGIN_JAR_NAME + ".part");
        try {
            Files.copy(pluginJar, written, StandardCopyOption.REPLACE_EXISTING);
            keepAccess(jaerJar, written, actions); // whoever may start jAER may load the plugin
            replace(written, target);
        } catch (AccessDeniedException e) {
            throw notWritable(jarsDir, "The allowlists in jAER.jar list the filter already; run the command again "
                    + "with the rights to write " + jarsDir + ", or uninstall");
        } finally {
            Files.deleteIfExists(written);
        }
        actions.add("copied " + pluginJar + " to " + target);
        installPresets(actions);
        Properties record = new Properties();
        record.setProperty("jaerJarSha256", sha256(jaerJar));
        record.setProperty("filterClass", FILTER_CLASS);
        try (OutputStream out = Files.newOutputStream(jarsDir.resolve(RECORD_NAME))) {
            record.store(out, "written by steadicam jaer install; used by steadicam jaer uninstall");
        }
        Status status = status();
        if (status.kind() == Status.Kind.INSTALLED_BUT_BYPASSED) {
            actions.add("note: " + Status.bypassNote(status.bypassingAllowlists()));
        }
        return new Outcome(actions);
    }

    /**
     * Backs up jAER.jar unless the backup is of the jar this installer last wrote from: a jAER.jar that
     * changed since (a jAER update) is backed up anew, so uninstall restores the updated jAER.
     */
    private void backUp(List<String> actions) throws IOException {
        Path backup = jaerJar.resolveSibling(BACKUP_NAME);
        String why;
        if (!Files.exists(backup)) {
            why = "";
        } else {
            String written = recordedJarSha();
            if (written != null ? written.equals(sha256(jaerJar)) : listsFilter()) {
                return; // the backup is of the jar before our edit (no record: the jar already lists the filter)
            }
            why = " (jAER.jar changed since the last install; the older backup is replaced)";
        }
        Path part = jaerJar.resolveSibling(BACKUP_NAME + ".part");
        try {
            Files.copy(jaerJar, part, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.COPY_ATTRIBUTES);
            Files.move(part, backup, StandardCopyOption.REPLACE_EXISTING);
        } catch (AccessDeniedException e) {
            throw notWritable(jaerJar.getParent(), "Nothing was changed");
        } finally {
            Files.deleteIfExists(part);
        }
        actions.add("backed up " + jaerJar + " to " + backup + why);
    }

    /** The SHA-256 of the jAER.jar the last install wrote, or null without an install record. */
    private String recordedJarSha() throws IOException {
        Path recordFile = jarsDir.resolve(RECORD_NAME);
        if (!Files.isRegularFile(recordFile)) {
            return null;
        }
        Properties record = new Properties();
        try (InputStream in = Files.newInputStream(recordFile)) {
            record.load(in);
        }
        return record.getProperty("jaerJarSha256");
    }

    /**
     * Takes the plugin out: restores the backed-up jAER.jar when the current one is the jar this
     * installer wrote, else (jAER was updated since) only removes the class name from the allowlists.
     */
    public Outcome uninstall() throws IOException {
        checkJaerFolder();
        checkWritable();
        List<String> actions = new ArrayList<>();
        Path backup = jaerJar.resolveSibling(BACKUP_NAME);
        Path recordFile = jarsDir.resolve(RECORD_NAME);
        String writtenSha = recordedJarSha();
        if (Files.isRegularFile(backup) && writtenSha != null && writtenSha.equals(sha256(jaerJar))) {
            keepAccess(jaerJar, backup, actions);
            replace(backup, jaerJar);
            actions.add("restored " + jaerJar + " from " + backup);
        } else {
            if (rewriteAllowlists(false, actions)) {
                actions.add("removed " + FILTER_CLASS + " from the allowlists in " + jaerJar);
            } else {
                actions.add(FILTER_CLASS + " was not in the allowlists of " + jaerJar);
            }
            if (Files.deleteIfExists(backup)) {
                actions.add("deleted the outdated backup " + backup + " (jAER.jar changed since the install)");
            }
        }
        if (Files.deleteIfExists(jarsDir.resolve(PLUGIN_JAR_NAME))) {
            actions.add("deleted " + jarsDir.resolve(PLUGIN_JAR_NAME));
        }
        uninstallPresets(actions);
        Files.deleteIfExists(recordFile);
        return new Outcome(actions);
    }

    /**
     * Copies the bundled settings into DIR/filterSettings as ImuSteadicam-NAME.xml. A file of that name
     * with other contents (the user edited it) is kept and said so.
     */
    private void installPresets(List<String> actions) throws IOException {
        Map<String, byte[]> presets = bundledPresets();
        if (presets.isEmpty()) {
            actions.add("no ready-made settings in this build (filters/ was not bundled)");
            return;
        }
        Path dir = jaerHome.resolve(SETTINGS_DIR);
        Files.createDirectories(dir);
        List<String> written = new ArrayList<>();
        for (Map.Entry<String, byte[]> p : presets.entrySet()) {
            Path target = dir.resolve(PRESET_PREFIX + p.getKey());
            if (Files.isRegularFile(target) && !Arrays.equals(Files.readAllBytes(target), p.getValue())) {
                actions.add("kept " + target + ": it differs from this version's " + p.getKey() + " (edited?)");
                continue;
            }
            Files.write(target, p.getValue());
            written.add(target.getFileName().toString());
        }
        if (!written.isEmpty()) {
            actions.add("settings for File > Import preferences... in jAER's filter window: " + String.join(", ", written)
                    + " in " + dir);
        }
    }

    /** Deletes the installed settings files that are unchanged; edited ones are kept and said so. */
    private void uninstallPresets(List<String> actions) throws IOException {
        Path dir = jaerHome.resolve(SETTINGS_DIR);
        for (Map.Entry<String, byte[]> p : bundledPresets().entrySet()) {
            Path target = dir.resolve(PRESET_PREFIX + p.getKey());
            if (!Files.isRegularFile(target)) {
                continue;
            }
            if (Arrays.equals(Files.readAllBytes(target), p.getValue())) {
                Files.delete(target);
                actions.add("deleted " + target);
            } else {
                actions.add("kept " + target + ": it was changed after the install");
            }
        }
    }

    /** The ready-made settings bundled with this class (file name to bytes), read from its jar or classes folder. */
    static Map<String, byte[]> bundledPresets() throws IOException {
        Map<String, byte[]> out = new java.util.TreeMap<>();
        java.security.CodeSource src = JaerInstaller.class.getProtectionDomain().getCodeSource();
        if (src == null) {
            return out;
        }
        Path here;
        try {
            here = Path.of(src.getLocation().toURI());
        } catch (java.net.URISyntaxException | IllegalArgumentException e) {
            return out;
        }
        if (Files.isDirectory(here)) {
            Path dir = here.resolve(PRESET_RESOURCES);
            if (Files.isDirectory(dir)) {
                try (java.util.stream.Stream<Path> s = Files.list(dir)) {
                    for (Path p : (Iterable<Path>) s.filter(f -> f.getFileName().toString().endsWith(".xml"))::iterator) {
                        out.put(p.getFileName().toString(), Files.readAllBytes(p));
                    }
                }
            }
        } else if (Files.isRegularFile(here)) {
            try (ZipFile zip = new ZipFile(here.toFile())) {
                Enumeration<? extends ZipEntry> e = zip.entries();
                while (e.hasMoreElements()) {
                    ZipEntry z = e.nextElement();
                    String n = z.getName();
                    if (n.startsWith(PRESET_RESOURCES + "/") && n.endsWith(".xml") && n.indexOf('/', PRESET_RESOURCES.length() + 1) < 0) {
                        try (InputStream in = zip.getInputStream(z)) {
                            out.put(n.substring(PRESET_RESOURCES.length() + 1), in.readAllBytes());
                        }
                    }
                }
            }
        }
        return out;
    }

    /** True when the plugin jar is in DIR/jars and the class name is in both allowlists. */
    public boolean isInstalled() throws IOException {
        checkJaerFolder();
        return Files.isRegularFile(jarsDir.resolve(PLUGIN_JAR_NAME)) && listsFilter();
    }

    /**
     * Whether the filter is installed, and whether jAER's development launchers would bypass the install:
     * they run from DIR/build/classes, whose own allowlists (a jAER source tree's) come first on their class path.
     */
    public Status status() throws IOException {
        if (!isInstalled()) {
            return new Status(Status.Kind.NOT_INSTALLED, jaerHome, jaerVersion(), List.of());
        }
        List<Path> bypassing = new ArrayList<>();
        for (String name : ALLOWLISTS) {
            Path list = jaerHome.resolve("build").resolve("classes").resolve(name);
            if (Files.isRegularFile(list) && !Files.readAllLines(list, StandardCharsets.UTF_8).stream()
                    .map(String::strip).toList().contains(FILTER_CLASS)) {
                bypassing.add(list);
            }
        }
        return new Status(bypassing.isEmpty() ? Status.Kind.INSTALLED : Status.Kind.INSTALLED_BUT_BYPASSED,
                jaerHome, jaerVersion(), List.copyOf(bypassing));
    }

    /** True when both allowlists in jAER.jar list the filter. */
    private boolean listsFilter() throws IOException {
        try (ZipFile zip = new ZipFile(jaerJar.toFile())) {
            for (String name : ALLOWLISTS) {
                if (!lines(zip, zip.getEntry(name)).contains(FILTER_CLASS)) {
                    return false;
                }
            }
        }
        return true;
    }

    private void checkJaerFolder() throws IOException {
        if (!Files.isDirectory(jaerHome)) {
            throw new InstallException("not a folder: " + jaerHome);
        }
        if (!Files.isRegularFile(jaerJar)) {
            throw new InstallException("not a jAER folder: " + jaerJar + " is missing (expected an installed jAER or a "
                    + "jAER build with dist/jAER.jar, jars/ and lib/)");
        }
        if (!Files.isDirectory(jarsDir)) {
            throw new InstallException("not a jAER folder: " + jarsDir + " is missing");
        }
        try (ZipFile zip = new ZipFile(jaerJar.toFile())) {
            for (String name : ALLOWLISTS) {
                if (zip.getEntry(name) == null) {
                    throw new InstallException(jaerJar + " has no filter allowlist " + name
                            + ": this jAER loads filters differently and is not supported");
                }
            }
            Enumeration<? extends ZipEntry> e = zip.entries();
            while (e.hasMoreElements()) {
                String n = e.nextElement().getName();
                if (n.startsWith("META-INF/") && (n.endsWith(".SF") || n.endsWith(".RSA") || n.endsWith(".DSA"))) {
                    throw new InstallException(jaerJar + " is signed (" + n + "); editing it would break the signature");
                }
            }
        } catch (java.util.zip.ZipException ze) {
            throw new InstallException("not a jAER folder: " + jaerJar + " is not a readable jar (" + ze.getMessage() + ")");
        }
    }

    private void checkVersion(boolean force) throws IOException {
        String v = jaerVersion();
        boolean known = KNOWN_VERSION_PREFIXES.stream().anyMatch(v::startsWith);
        if (!known && !force) {
            throw new InstallException("jAER version '" + v + "' in " + jaerHome.resolve("VERSION.txt")
                    + " is not one this installer knows (" + String.join(", ", KNOWN_VERSION_PREFIXES)
                    + ".x); use --force to install anyway");
        }
    }

    private static void checkPluginJar(Path pluginJar) throws IOException {
        if (!Files.isRegularFile(pluginJar)) {
            throw new InstallException("plugin jar not found: " + pluginJar + " (build it with mvn package)");
        }
        String entry = FILTER_CLASS.replace('.', '/') + ".class";
        try (ZipFile zip = new ZipFile(pluginJar.toFile())) {
            if (zip.getEntry(entry) == null) {
                throw new InstallException(pluginJar + " does not contain " + entry + ": not the plugin jar");
            }
        }
    }

    private void checkWritable() throws IOException {
        for (Path p : List.of(jaerJar.getParent(), jaerJar, jarsDir)) {
            if (!writable.test(p)) {
                throw notWritable(p, "Nothing was changed");
            }
        }
    }

    /** The not-writable case (Program Files on Windows, a system folder elsewhere), with what to do. */
    private static InstallException notWritable(Path p, String changed) {
        return new InstallException("not writable for this user: " + p + ". The jAER folder needs administrator rights: "
                + "under C:\\Program Files run the command from a prompt opened with \"Run as administrator\"; elsewhere run it "
                + "as the folder's owner (e.g. with sudo), or install into a copy of jAER in a folder of your own. " + changed);
    }

    /** Replaces {@code target} by {@code written}; a jar jAER holds open or a denied replace is explained. */
    private void replace(Path written, Path target) throws IOException {
        try {
            replacer.replace(written, target);
        } catch (AccessDeniedException e) {
            throw new InstallException("cannot replace " + target + ": access denied. Either jAER is running and holds it "
                    + "open (Windows locks a jar in use): close jAER and run the command again; or the folder needs "
                    + "administrator rights (under C:\\Program Files: a prompt opened with \"Run as administrator\"; elsewhere "
                    + "the folder's owner, e.g. sudo), or install into a copy of jAER in a folder of your own. "
                    + target.getFileName() + " was not changed");
        } catch (FileSystemException e) {
            String reason = String.valueOf(e.getReason());
            if (reason.contains("another process") || reason.toLowerCase(java.util.Locale.ROOT).contains("lock")) {
                throw new InstallException("cannot replace " + target + ": it is in use (" + reason + "). jAER is probably "
                        + "running: close jAER (and any other program that has the file open) and run the command again. "
                        + target.getFileName() + " was not changed");
            }
            throw e;
        }
    }

    private static void atomicReplace(Path written, Path target) throws IOException {
        Files.move(written, target, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
    }

    /**
     * Gives {@code file} the POSIX permissions, owner and group of {@code model} (a fresh temporary file is
     * 0600 and owned by whoever runs the installer). An owner that cannot be kept (only root gives files
     * away) is said in {@code actions}. Without POSIX attributes (Windows) the folder's inherited ACL applies.
     */
    private static void keepAccess(Path model, Path file, List<String> actions) throws IOException {
        PosixFileAttributeView from = Files.getFileAttributeView(model, PosixFileAttributeView.class);
        PosixFileAttributeView to = Files.getFileAttributeView(file, PosixFileAttributeView.class);
        if (from == null || to == null) {
            return;
        }
        PosixFileAttributes a = from.readAttributes();
        PosixFileAttributes b = to.readAttributes();
        try {
            if (!a.owner().equals(b.owner())) {
                to.setOwner(a.owner());
            }
            if (!a.group().equals(b.group())) {
                to.setGroup(a.group());
            }
        } catch (FileSystemException e) {
            actions.add("could not keep the owner " + a.owner().getName() + ":" + a.group().getName() + " of " + model
                    + " for " + file.getFileName() + " (" + e.getReason() + "); its permissions are kept");
        }
        to.setPermissions(a.permissions()); // after the owner: changing the owner may clear set-id bits
    }

    /** Adds (or removes) the class name in both allowlists; returns true when the jar changed. */
    private boolean rewriteAllowlists(boolean add, List<String> actions) throws IOException {
        Map<String, byte[]> replaced = new LinkedHashMap<>();
        try (ZipFile zip = new ZipFile(jaerJar.toFile())) {
            for (String name : ALLOWLISTS) {
                List<String> lines = lines(zip, zip.getEntry(name));
                boolean has = lines.contains(FILTER_CLASS);
                if (add && !has) {
                    lines.add(FILTER_CLASS);
                } else if (!add && has) {
                    lines.removeIf(FILTER_CLASS::equals);
                } else {
                    continue;
                }
                replaced.put(name, (String.join("\n", lines) + "\n").getBytes(StandardCharsets.UTF_8));
            }
        }
        if (replaced.isEmpty()) {
            return false;
        }
        Path tmp;
        try {
            tmp = Files.createTempFile(jaerJar.getParent(), "jAER.jar.", ".tmp");
        } catch (AccessDeniedException e) {
            throw notWritable(jaerJar.getParent(), "jAER.jar was not changed");
        }
        try {
            copyJarReplacing(jaerJar, tmp, replaced);
            keepAccess(jaerJar, tmp, actions);
            replace(tmp, jaerJar);
        } finally {
            Files.deleteIfExists(tmp);
        }
        return true;
    }

    private static void copyJarReplacing(Path src, Path dst, Map<String, byte[]> replaced) throws IOException {
        try (ZipFile zip = new ZipFile(src.toFile()); ZipOutputStream out = new ZipOutputStream(Files.newOutputStream(dst))) {
            Enumeration<? extends ZipEntry> entries = zip.entries();
            while (entries.hasMoreElements()) {
                ZipEntry e = entries.nextElement();
                ZipEntry copy = new ZipEntry(e.getName());
                copy.setTime(e.getTime());
                byte[] body = replaced.get(e.getName());
                out.putNextEntry(copy);
                if (body != null) {
                    out.write(body);
                } else {
                    try (InputStream in = zip.getInputStream(e)) {
                        in.transferTo(out);
                    }
                }
                out.closeEntry();
            }
        }
    }

    private static List<String> lines(ZipFile zip, ZipEntry entry) throws IOException {
        List<String> out = new ArrayList<>();
        try (InputStream in = zip.getInputStream(entry)) {
            for (String l : new String(in.readAllBytes(), StandardCharsets.UTF_8).split("\\R")) {
                if (!l.isBlank()) {
                    out.add(l.strip());
                }
            }
        }
        return out;
    }

    private static String sha256(Path p) throws IOException {
        try {
            MessageDigest md = MessageDigest.getInstance("SHA-256");
            try (InputStream in = Files.newInputStream(p)) {
                byte[] buf = new byte[1 << 16];
                for (int r; (r = in.read(buf)) > 0; ) {
                    md.update(buf, 0, r);
                }
            }
            return HexFormat.of().formatHex(md.digest());
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException(e);
        }
    }
}

package io.github.imusteadicam.build;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;

/**
 * bin/steadicam.cmd read as text, beside bin/steadicam: the same jar locations, the same Java command,
 * the Java 17 check, and the cmd.exe pitfalls it must avoid (a path with parentheses expanded inside a
 * block, the quote stripping of {@code for /f}, a "!" in an argument eaten by delayed expansion). It
 * does not run the script: that needs Windows.
 */
class WindowsLauncherTest {
    private static final Path CMD = Path.of("bin/steadicam.cmd");
    private static final Path SH = Path.of("bin/steadicam");

    private static String cmd() throws Exception {
        return Files.readString(CMD, StandardCharsets.UTF_8);
    }

    private static List<String> cmdLines() throws Exception {
        return List.of(cmd().split("\r\n", -1));
    }

    @Test
    void everyLineEndsWithCrLf() throws Exception {
        String s = cmd();
        assertFalse(s.replace("\r\n", "").contains("\n"), "a bare LF in " + CMD + " (cmd.exe misreads such lines)");
        assertTrue(s.endsWith("\r\n"));
    }

    @Test
    void looksForTheJarWhereThePosixLauncherDoes() throws Exception {
        List<String> posix = new ArrayList<>();
        Matcher m = Pattern.compile("\"\\$here/([^\"]*steadicam\\.jar)\"").matcher(Files.readString(SH));
        while (m.find()) {
            posix.add(m.group(1));
        }
        List<String> windows = new ArrayList<>();
        Matcher w = Pattern.compile("if not defined JAR if exist \"%HERE%([^\"]*steadicam\\.jar)\"").matcher(cmd());
        while (w.find()) {
            windows.add(w.group(1).replace('\\', '/'));
        }
        assertEquals(List.of("steadicam.jar", "../steadicam.jar", "../target/steadicam.jar"), posix);
        assertEquals(posix, windows);
        assertTrue(cmd().contains("set \"JAR=%STEADICAM_JAR%\""), "STEADICAM_JAR first");
    }

    @Test
    void runsJavaWithTheSameOptionsAsThePosixLauncher() throws Exception {
        String posix = Files.readString(SH).lines().filter(l -> l.startsWith("exec ")).findFirst().orElseThrow()
                .substring("exec ".length()).replace("\"$java\"", "JAVA").replace("${STEADICAM_JAVA_OPTS:-}", "OPTS")
                .replace("\"$jar\"", "JAR").replace("\"$@\"", "ARGS");
        List<String> lines = cmdLines();
        int run = -1;
        for (int i = 0; i < lines.size(); i++) {
            if (lines.get(i).contains("%*")) {
                assertEquals(-1, run, "one line passes the arguments");
                run = i;
            }
        }
        String windows = lines.get(run).replace("\"%JAVA%\"", "JAVA").replace("%STEADICAM_JAVA_OPTS%", "OPTS")
                .replace("\"%JAR%\"", "JAR").replace("%*", "ARGS");
        assertEquals("JAVA --enable-native-access=ALL-UNNAMED OPTS -jar JAR ARGS", posix);
        assertEquals(posix, windows);
        assertEquals("exit /b %ERRORLEVEL%", lines.get(run + 1), "java's exit code is the launcher's");
        String lastSetlocal = null;
        for (int i = 0; i < run; i++) {
            if (lines.get(i).startsWith("setlocal")) {
                lastSetlocal = lines.get(i);
            }
        }
        assertEquals("setlocal DisableDelayedExpansion", lastSetlocal, "a '!' in an argument must reach the program");
    }

    @Test
    void findsJavaThroughJavaHomeThenThePathAndRequires17() throws Exception {
        String s = cmd();
        int home = s.indexOf("if defined JAVA_HOME goto javahome");
        int path = s.indexOf("('where java 2^>nul')");
        int version = s.indexOf("-version");
        int check = s.indexOf("if !MAJOR! LSS 17 (");
        int run = s.indexOf("--enable-native-access");
        assertTrue(home >= 0 && path > home && version > path && check > version && run > check,
                "JAVA_HOME, then the PATH, then the version, then the check, then the run");
        assertTrue(s.contains("set \"JAVA=!JAVA_HOME!\\bin\\java.exe\""), s);
        for (String message : List.of("steadicam needs Java 17 or newer", "no Java found", "JAVA_HOME is ")) {
            assertTrue(s.contains(message), message);
            assertTrue(Files.readString(SH).contains(message), "the POSIX launcher says the same: " + message);
        }
        // 1.8.0_292 is Java 8: the second number is the major version when the first is 1
        assertTrue(s.contains("if \"%%a\"==\"1\" set \"MAJOR=%%b\""), s);
    }

    /** cmd /c strips the first and the last quote of a command line that starts with one. */
    @Test
    void noForCommandStartsWithAQuote() throws Exception {
        Matcher m = Pattern.compile("in \\('([^']*)'\\)").matcher(cmd());
        int n = 0;
        while (m.find()) {
            assertFalse(m.group(1).startsWith("\""), m.group());
            n++;
        }
        assertEquals(2, n, "where java, java -version");
    }

    /**
     * Inside a parenthesised block a variable expanded early (%VAR%) is pasted in before the block is
     * parsed, so "C:\Program Files (x86)\..." would close the block; inside blocks only !VAR! and the
     * loop variables (%%a) may be used.
     */
    @Test
    void noEarlyExpansionInsideABlock() throws Exception {
        Pattern early = Pattern.compile("(?<!%)%[A-Za-z_][A-Za-z0-9_]*%");
        int depth = 0;
        int inBlock = 0;
        for (String line : cmdLines()) {
            String t = line.strip();
            if (t.toLowerCase().startsWith("rem ") || t.startsWith("::")) {
                continue;
            }
            String code = t.replace("^(", "").replace("^)", "").replaceAll("\"[^\"]*\"", "\"\"")
                    .replaceAll("'[^']*'", "''");
            int open = code.length() - code.replace("(", "").length();
            int close = code.length() - code.replace(")", "").length();
            boolean inside = depth > 0 || open > close;
            if (inside) {
                inBlock++;
                Matcher m = early.matcher(t);
                assertFalse(m.find(), "early expansion " + (m.hitEnd() ? "" : m.group()) + " in a block: " + line);
            }
            depth += open - close;
            assertTrue(depth >= 0, line);
        }
        assertEquals(0, depth, "balanced parentheses");
        assertTrue(inBlock > 10, "found the blocks: " + inBlock + " lines");
    }
}

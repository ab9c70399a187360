package io.github.imusteadicam.cli;

import static org.junit.jupiter.api.Assertions.fail;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;

/** Runs the real command line with captured output, and finds the shared recordings. */
record CliRun(int exitCode, String out, String err) {

    static CliRun of(String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        picocli.CommandLine cl = SteadicamCli.commandLine();
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(err, true));
        int code = cl.execute(args);
        return new CliRun(code, out.toString(), err.toString());
    }

    @Override
    public String toString() {
        return "exit " + exitCode + "\n--- out\n" + out + "--- err\n" + err;
    }

    /** A recording of ../shared/data; fails (does not skip) when it is missing. */
    static Path shared(String relative) {
        Path p = Path.of(System.getProperty("user.dir")).resolve("../shared/data").resolve(relative).normalize();
        if (!Files.isRegularFile(p)) {
            fail("test data missing: " + p + " (the shared/ data folder must sit beside the project checkout)");
        }
        return p;
    }

    static Path translBoxes() {
        return shared("davis240c-translBoxes/IMU_translBoxes.aedat");
    }

    /** Names of the files in {@code dir} (hidden temporaries included). */
    static java.util.List<String> names(Path dir) throws IOException {
        try (Stream<Path> s = Files.list(dir)) {
            return s.map(p -> p.getFileName().toString()).sorted().toList();
        }
    }
}

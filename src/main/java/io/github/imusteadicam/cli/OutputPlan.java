package io.github.imusteadicam.cli;

import io.github.imusteadicam.batch.OutputFiles;
import io.github.imusteadicam.io.RecordingFormat;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

/**
 * Which output file each input goes to, checked before anything is written: inputs exist, no output is
 * an input (real paths), no two inputs share an output, the output folder exists, existing outputs are
 * replaced only with --force, and every output's format is known.
 */
final class OutputPlan {
    private OutputPlan() {}

    /** The extension of a format name (for outputs named after their input). */
    static String extensionOf(String format) {
        return RecordingFormat.byName(format).extension();
    }

    /** {@code in}'s name without its extension, plus the suffix, plus the extension (of --format if given). */
    static String outputName(Path in, String suffix, String format) {
        String name = in.getFileName().toString();
        int dot = name.lastIndexOf('.');
        String stem = dot > 0 ? name.substring(0, dot) : name;
        String ext = format != null ? extensionOf(format) : dot > 0 ? name.substring(dot) : "";
        return stem + suffix + ext;
    }

    static List<Path> plan(List<Path> inputs, Path out, String suffix, String format, boolean force) throws IOException {
        for (Path in : inputs) {
            if (!Files.exists(in)) {
                throw new UsageException("input not found: " + in);
            }
            if (!Files.isRegularFile(in)) {
                throw new UsageException("input is not a file: " + in);
            }
        }
        if (format != null) {
            try {
                RecordingFormat.byName(format);
            } catch (IllegalArgumentException e) {
                throw new UsageException(e.getMessage());
            }
        }
        boolean toFolder = inputs.size() > 1 || Files.isDirectory(out);
        List<Path> outputs = new ArrayList<>();
        if (toFolder) {
            if (!Files.isDirectory(out)) {
                throw new UsageException((Files.exists(out) ? "-o must name a folder when there are several inputs, and "
                        + out + " is a file" : "output folder does not exist: " + out) + " (create it first)");
            }
            for (Path in : inputs) {
                outputs.add(out.resolve(outputName(in, suffix, format)));
            }
        } else {
            Path parent = out.toAbsolutePath().getParent();
            if (!Files.isDirectory(parent)) {
                throw new UsageException(Files.exists(parent) ? "cannot write " + out + ": " + parent + " is not a folder"
                        : "cannot write " + out + ": folder " + parent + " does not exist");
            }
            outputs.add(out);
        }
        Set<Path> seen = new HashSet<>();
        for (Path o : outputs) {
            for (Path in : inputs) {
                if (OutputFiles.sameFile(in, o)) {
                    throw new UsageException("refusing to overwrite the input " + in + " (the output " + o + " is the same file)");
                }
            }
            if (!seen.add(o.toAbsolutePath().normalize())) {
                throw new UsageException("two inputs would be written to the same output " + o + "; use separate runs");
            }
            if (format == null) {
                try {
                    RecordingFormat.forExtension(o);
                } catch (IllegalArgumentException e) {
                    throw new UsageException(e.getMessage() + " with --format");
                }
            }
            if (Files.isDirectory(o)) {
                throw new UsageException("output " + o + " is a folder");
            }
            if (Files.exists(o) && !force) {
                throw new UsageException("output exists: " + o + " (give --force to replace it)");
            }
        }
        return outputs;
    }
}

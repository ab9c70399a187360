package io.github.imusteadicam.io;

import io.github.imusteadicam.io.aedat2.Aedat2Reader;
import io.github.imusteadicam.io.aedat2.Aedat2Writer;
import io.github.imusteadicam.io.aedat3.Aedat3Reader;
import io.github.imusteadicam.io.aedat3.Aedat3Writer;
import io.github.imusteadicam.io.aedat4.Aedat4Reader;
import io.github.imusteadicam.io.aedat4.Aedat4Writer;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;

/** Opens a recording by its magic line and creates a writer by extension or format name. */
public final class RecordingFiles {
    public static final String AEDAT2 = Aedat2Reader.FORMAT;
    public static final String AEDAT3 = Aedat3Reader.FORMAT;
    public static final String AEDAT4 = "AEDAT-4.0";
    static final String AEDAT4_MAGIC = "#!AER-DAT4.0";

    private RecordingFiles() {}

    /** The format named by the file's first line ("AEDAT-2.0", "AEDAT-3.1", "AEDAT-4.0"). */
    public static String detectFormat(Path file) throws IOException {
        if (Files.size(file) == 0) {
            throw new RecordingFormatException(file, 0, "empty file");
        }
        String first = ChannelInput.firstLine(file).trim();
        if (first.equals(Aedat2Reader.MAGIC)) {
            return AEDAT2;
        }
        if (first.equals(Aedat3Reader.MAGIC)) {
            return AEDAT3;
        }
        if (first.equals(AEDAT4_MAGIC)) {
            return AEDAT4;
        }
        String why = first.startsWith("#!AER-DAT") ? "unsupported AEDAT version '" + Aedat2Reader.abbreviate(first) + "'"
                : "not an AEDAT file: first line is '" + Aedat2Reader.abbreviate(first) + "'";
        throw new RecordingFormatException(file, 0, why + " (supported: " + Aedat2Reader.MAGIC + ", "
                + Aedat3Reader.MAGIC + ", " + AEDAT4_MAGIC + ")");
    }

    public static RecordingReader open(Path file) throws IOException {
        return open(file, ReaderOptions.DEFAULT);
    }

    /** {@code options}: chunking applies to AEDAT-2/3; the AEDAT-4 reader keeps its own chunking and takes the salvage flag. */
    public static RecordingReader open(Path file, ReaderOptions options) throws IOException {
        switch (detectFormat(file)) {
            case AEDAT2:
                return Aedat2Reader.open(file, options);
            case AEDAT3:
                return Aedat3Reader.open(file, options);
            default:
                return Aedat4Reader.open(file, new Aedat4Reader.Options().salvage(options.salvage()));
        }
    }

    /**
     * A writer for {@code out}. {@code format} is "AEDAT-2.0"/"aedat2"/"2", "AEDAT-3.1"/"aedat3"/"3.1" or
     * "AEDAT-4.0"/"aedat4"/"4" (case-insensitive), or null to choose by extension: .aedat = 2.0,
     * .aedat3 = 3.1, .aedat4 = 4.0. {@code info} describes the incoming data (sensor, IMU axes, scales).
     */
    public static RecordingWriter create(Path out, RecordingInfo info, String format) throws IOException {
        return create(out, info, format, new Provenance());
    }

    /** As {@link #create(Path, RecordingInfo, String)}, with what made the file written where the format allows. */
    public static RecordingWriter create(Path out, RecordingInfo info, String format, Provenance provenance) throws IOException {
        switch (format == null ? formatForExtension(out) : normalizeFormat(format)) {
            case AEDAT2:
                return Aedat2Writer.create(out, info, provenance);
            case AEDAT3:
                return Aedat3Writer.create(out, info, provenance);
            default:
                return Aedat4Writer.create(out, info, new Aedat4Writer.Options().provenance(provenance));
        }
    }

    public static String formatForExtension(Path out) {
        String name = out.getFileName().toString().toLowerCase(Locale.ROOT);
        if (name.endsWith(".aedat")) {
            return AEDAT2;
        }
        if (name.endsWith(".aedat3")) {
            return AEDAT3;
        }
        if (name.endsWith(".aedat4")) {
            return AEDAT4;
        }
        throw new IllegalArgumentException("cannot tell the format of '" + out.getFileName()
                + "' from its extension (.aedat = AEDAT-2.0, .aedat3 = AEDAT-3.1, .aedat4 = AEDAT-4.0); give a format");
    }

    public static String normalizeFormat(String format) {
        String f = format.trim().toLowerCase(Locale.ROOT).replace("-", "").replace("_", "");
        switch (f) {
            case "aedat2.0":
            case "aedat2":
            case "2":
            case "2.0":
                return AEDAT2;
            case "aedat3.1":
            case "aedat3":
            case "3":
            case "3.1":
                return AEDAT3;
            case "aedat4.0":
            case "aedat4":
            case "4":
            case "4.0":
                return AEDAT4;
            default:
                throw new IllegalArgumentException("unknown recording format '" + format
                        + "' (known: AEDAT-2.0, AEDAT-3.1, AEDAT-4.0)");
        }
    }
}

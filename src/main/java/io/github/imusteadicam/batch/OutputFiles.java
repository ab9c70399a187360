package io.github.imusteadicam.batch;

import java.io.IOException;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;

/**
 * Output files that appear only when complete: written to a hidden temporary file in the output folder
 * (same file system, so the final rename is atomic) and moved into place at the end; deleted on failure.
 */
public final class OutputFiles {
    static final String TEMP_SUFFIX = ".part";

    private OutputFiles() {}

    /** True when {@code a} and {@code b} are the same file (real paths; a missing file equals nothing existing). */
    public static boolean sameFile(Path a, Path b) throws IOException {
        if (Files.exists(a) && Files.exists(b)) {
            return Files.isSameFile(a, b);
        }
        return a.toAbsolutePath().normalize().equals(b.toAbsolutePath().normalize());
    }

    /** Creates the temporary file for {@code out} in its folder. */
    public static Path createTemp(Path out) throws IOException {
        Path dir = out.toAbsolutePath().getParent();
        if (!Files.isDirectory(dir)) {
            throw new NoSuchFileException(dir.toString(), null,
                    Files.exists(dir) ? "the output folder is not a folder" : "the output folder does not exist");
        }
        // Files.createFile (not createTempFile, which makes the file owner-only): the output gets the
        // permissions any new file of the user gets
        java.util.concurrent.ThreadLocalRandom random = java.util.concurrent.ThreadLocalRandom.current();
        for (int attempt = 0; ; attempt++) {
            Path temp = dir.resolve("." + out.getFileName() + "." + Long.toHexString(random.nextLong() >>> 16) + TEMP_SUFFIX);
            try {
                return Files.createFile(temp);
            } catch (java.nio.file.FileAlreadyExistsException e) {
                if (attempt > 100) {
                    throw e;
                }
            }
        }
    }

    /** Moves the finished temporary file onto {@code out} (atomically where the file system can). */
    public static void commit(Path temp, Path out) throws IOException {
        try {
            Files.move(temp, out, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
        } catch (AtomicMoveNotSupportedException e) {
            Files.move(temp, out, StandardCopyOption.REPLACE_EXISTING);
        }
    }

    /** Deletes the temporary file, keeping the original failure as the one reported. */
    public static void discard(Path temp, Throwable failure) {
        try {
            Files.deleteIfExists(temp);
        } catch (IOException e) {
            failure.addSuppressed(e);
        }
    }
}

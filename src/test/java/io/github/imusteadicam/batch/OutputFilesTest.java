package io.github.imusteadicam.batch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.AccessDeniedException;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Failures while making an output name the output the user typed and its folder, never the temporary file. */
class OutputFilesTest {
    @TempDir
    Path tmp;

    @Test
    void permissionDeniedOnTheTemporaryFileNamesTheOutput() {
        Path out = tmp.resolve("o.aedat");
        Path temp = tmp.resolve(".o.aedat.123-abc.part");
        IOException e = OutputFiles.outputFailure(out, new AccessDeniedException(temp.toString()));
        assertTrue(e.getMessage().startsWith("cannot write " + out + " (output folder " + tmp + "): permission denied"),
                e.getMessage());
        assertFalse(e.getMessage().contains(".part"), e.getMessage());
    }

    @Test
    void aFullDiskNamesTheOutputLocation() {
        Path out = tmp.resolve("o.aedat");
        // what FileChannel.write throws on ENOSPC: no file in the message
        IOException e = OutputFiles.outputFailure(out, new IOException("No space left on device"));
        assertEquals("cannot write " + out + " (output folder " + tmp + "): No space left on device", e.getMessage());
    }
}

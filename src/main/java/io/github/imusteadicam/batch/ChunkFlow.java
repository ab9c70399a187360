package io.github.imusteadicam.batch;

import io.github.imusteadicam.io.RecordingChunk;
import io.github.imusteadicam.io.RecordingReader;
import io.github.imusteadicam.io.RecordingWriter;
import java.io.IOException;
import java.nio.file.Path;

/**
 * Where {@link FileStabilization} gets its chunks and puts the stabilized ones: straight from the reader
 * to the writer on the caller's thread ({@link #direct}), or through a {@link ChunkPipeline}. Both give
 * the writer the same chunks in the same order, so the output is the same file.
 */
interface ChunkFlow extends AutoCloseable {

    /** The next chunk read, or null at the end of the input; valid until the next call. */
    RecordingChunk read() throws IOException;

    /** The reader's byte position after the chunk {@link #read} returned last. */
    long position();

    /** Writes {@code chunk} (a chunk {@link #read} returned, or one of the feeder's own); the flow owns it no longer than the call. */
    void write(RecordingChunk chunk) throws IOException;

    /** Waits until every chunk given to {@link #write} is written; throws the writer's error if it had one. */
    void finish() throws IOException;

    /** Time spent reading and writing, in ns (on their threads, for the summary's split). */
    long readNs();

    long writeNs();

    /** Stops any threads and waits for them; idempotent. Closes neither the reader nor the writer. */
    @Override
    void close();

    /** Reads and writes on the calling thread: the reference path, and the one for a single core. */
    static ChunkFlow direct(RecordingReader reader, RecordingWriter writer, Path out) {
        return new ChunkFlow() {
            private final RecordingChunk chunk = new RecordingChunk(ChunkPipeline.CHUNK_EVENTS, ChunkPipeline.CHUNK_IMU);
            private long readNs;
            private long writeNs;

            @Override
            public RecordingChunk read() throws IOException {
                long t0 = System.nanoTime();
                boolean more = reader.read(chunk);
                readNs += System.nanoTime() - t0;
                return more ? chunk : null;
            }

            @Override
            public long position() {
                return reader.position();
            }

            @Override
            public void write(RecordingChunk c) throws IOException {
                long t0 = System.nanoTime();
                try {
                    writer.write(c);
                } catch (IOException e) {
                    throw OutputFiles.outputFailure(out, e);
                }
                writeNs += System.nanoTime() - t0;
            }

            @Override
            public void finish() {}

            @Override
            public long readNs() {
                return readNs;
            }

            @Override
            public long writeNs() {
                return writeNs;
            }

            @Override
            public void close() {}
        };
    }
}

package io.github.imusteadicam.batch;

import io.github.imusteadicam.io.RecordingChunk;
import io.github.imusteadicam.io.RecordingReader;
import io.github.imusteadicam.io.RecordingWriter;
import java.io.IOException;
import java.io.InterruptedIOException;
import java.nio.file.Path;
import java.util.concurrent.ArrayBlockingQueue;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.TimeUnit;

/**
 * A {@link ChunkFlow} that reads (decodes) on one thread and writes (compresses) on another while the
 * caller warps, so the three overlap: the writer's compression is most of an AEDAT-4 run. A writer with
 * {@link RecordingWriter#stages} is encoded on the caller's thread, so that its thread only compresses
 * and writes; another writes whole chunks there. The chunks and encoded chunks travel in bounded queues
 * and are recycled, so memory stays a few chunks per stage.
 *
 * <p>Errors keep the single-thread order: a reader error reaches the caller after the chunks read before
 * it, once they are written (a writer error among them wins, as it would have come first); a writer error
 * reaches the caller at its next call, wrapped as the direct flow wraps it.
 */
final class ChunkPipeline implements ChunkFlow {
    /** Chunk capacities, the same for both flows (the readers fill chunks up to their own targets). */
    static final int CHUNK_EVENTS = 1 << 16;
    static final int CHUNK_IMU = 1024;
    /** Chunks per stage: enough to ride out one slow chunk, few enough to keep the heap small. */
    private static final int DEPTH = 4;
    /** How often a waiting thread looks whether another stage failed or the pipeline stopped. */
    private static final long POLL_MS = 20;
    private static final String THREAD_PREFIX = "steadicam-pipeline-";

    /**
     * The policy: pipeline only when every file in flight can have two cores (the pipeline keeps about
     * two busy), so that {@code -j N} and the pipeline never ask for more cores than there are.
     */
    static boolean worthIt(int cores, int filesInFlight) {
        return filesInFlight >= 1 && cores >= 2 * filesInFlight;
    }

    /** A recycled chunk and the queue it goes back to when written. */
    private static final class Slot {
        final RecordingChunk chunk;
        final BlockingQueue<Slot> home;
        /** A chunk encoded by the writer's {@link RecordingWriter.Stages}, in place of {@link #chunk}. */
        final RecordingWriter.Encoded encoded;
        long positionBytes;
        Throwable failure;

        Slot(RecordingChunk chunk, BlockingQueue<Slot> home) {
            this(chunk, home, null);
        }

        Slot(RecordingChunk chunk, BlockingQueue<Slot> home, RecordingWriter.Encoded encoded) {
            this.chunk = chunk;
            this.home = home;
            this.encoded = encoded;
        }
    }

    private static final Slot END = new Slot(null, null);

    private final RecordingReader reader;
    private final RecordingWriter writer;
    /** The writer's two halves, or null: then whole chunks go to the writer's thread. */
    private final RecordingWriter.Stages stages;
    private final Path out;
    private final BlockingQueue<Slot> freeRead = new ArrayBlockingQueue<>(DEPTH);
    private final BlockingQueue<Slot> freeCopy = new ArrayBlockingQueue<>(DEPTH);
    private final BlockingQueue<Slot> freeEncoded = new ArrayBlockingQueue<>(DEPTH);
    // room for every slot and the end mark: the producers never wait to put
    private final BlockingQueue<Slot> decoded = new ArrayBlockingQueue<>(DEPTH + 1);
    private final BlockingQueue<Slot> toWrite = new ArrayBlockingQueue<>(2 * DEPTH + 1);
    private final Thread readThread;
    private final Thread writeThread;
    private volatile boolean stop;
    private volatile Throwable writeFailure;
    private Slot current;
    private boolean currentWritten;
    private long position;
    private boolean finished;
    /** Written by their own thread, read after it is joined. */
    private long readNs;
    private long writeNs;
    /** The caller's time in the writer's encoding half. */
    private long encodeNs;

    ChunkPipeline(RecordingReader reader, RecordingWriter writer, Path out) {
        this.reader = reader;
        this.writer = writer;
        this.stages = writer.stages();
        this.out = out;
        for (int i = 0; i < DEPTH; i++) {
            freeRead.add(new Slot(new RecordingChunk(CHUNK_EVENTS, CHUNK_IMU), freeRead));
            if (stages != null) {
                freeEncoded.add(new Slot(null, freeEncoded, stages.newEncoded()));
            } else {
                freeCopy.add(new Slot(new RecordingChunk(CHUNK_EVENTS, CHUNK_IMU), freeCopy));
            }
        }
        String name = out.getFileName() == null ? "" : out.getFileName().toString();
        readThread = new Thread(this::readLoop, THREAD_PREFIX + "read " + name);
        writeThread = new Thread(this::writeLoop, THREAD_PREFIX + "write " + name);
        readThread.setDaemon(true);
        writeThread.setDaemon(true);
        readThread.start();
        writeThread.start();
    }

    /** Whether {@code t} is one of the pipeline's threads (for the leak test). */
    static boolean isPipelineThread(Thread t) {
        return t.getName().startsWith(THREAD_PREFIX);
    }

    private void readLoop() {
        try {
            while (true) {
                Slot s = await(freeRead);
                if (s == null) {
                    return;
                }
                long t0 = System.nanoTime();
                boolean more = reader.read(s.chunk);
                s.positionBytes = reader.position();
                readNs += System.nanoTime() - t0;
                offer(decoded, more ? s : END);
                if (!more) {
                    return;
                }
            }
        } catch (Throwable t) {
            Slot f = new Slot(null, null);
            f.failure = t;
            decoded.offer(f);
        }
    }

    private void writeLoop() {
        try {
            while (true) {
                Slot s = await(toWrite);
                if (s == null || s == END) {
                    return;
                }
                long t0 = System.nanoTime();
                if (s.encoded != null) {
                    stages.emit(s.encoded);
                } else {
                    writer.write(s.chunk);
                }
                writeNs += System.nanoTime() - t0;
                offer(s.home, s);
            }
        } catch (IOException e) {
            writeFailure = OutputFiles.outputFailure(out, e);
        } catch (Throwable t) {
            writeFailure = t;
        }
    }

    /** A worker's wait: the next item, or null once the pipeline is stopped. */
    private Slot await(BlockingQueue<Slot> q) throws InterruptedException {
        while (!stop) {
            Slot s = q.poll(POLL_MS, TimeUnit.MILLISECONDS);
            if (s != null) {
                return s;
            }
        }
        return null;
    }

    private static void offer(BlockingQueue<Slot> q, Slot s) {
        if (!q.offer(s)) {
            throw new IllegalStateException("a pipeline queue is full although it has room for every chunk");
        }
    }

    /** The caller's wait: the next item, throwing the writer's error as soon as there is one. */
    private Slot take(BlockingQueue<Slot> q) throws IOException {
        try {
            while (true) {
                throwWriteFailure();
                Slot s = q.poll(POLL_MS, TimeUnit.MILLISECONDS);
                if (s != null) {
                    return s;
                }
                if (!readThread.isAlive() && q == decoded && decoded.isEmpty()) {
                    throw new IllegalStateException("the pipeline's reader stopped without an end or an error");
                }
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new InterruptedIOException("interrupted while stabilizing " + out);
        }
    }

    private void throwWriteFailure() throws IOException {
        Throwable t = writeFailure;
        if (t != null) {
            throw rethrow(t);
        }
    }

    private static IOException rethrow(Throwable t) {
        if (t instanceof IOException e) {
            return e;
        }
        if (t instanceof RuntimeException e) {
            throw e;
        }
        if (t instanceof Error e) {
            throw e;
        }
        return new IOException(t);
    }

    @Override
    public RecordingChunk read() throws IOException {
        if (current != null && !currentWritten) {
            offer(freeRead, current);
        }
        current = null;
        Slot s = take(decoded);
        if (s == END) {
            return null;
        }
        if (s.failure != null) {
            finish(); // the chunks read before the error are written first, as on one thread
            throw rethrow(s.failure);
        }
        current = s;
        currentWritten = false;
        position = s.positionBytes;
        return s.chunk;
    }

    @Override
    public long position() {
        return position;
    }

    @Override
    public void write(RecordingChunk chunk) throws IOException {
        throwWriteFailure();
        Slot s;
        if (stages != null) {
            s = take(freeEncoded); // encoded here; the chunk read goes back to the reader at the next read
            long t0 = System.nanoTime();
            stages.encode(chunk, s.encoded);
            encodeNs += System.nanoTime() - t0;
        } else if (current != null && chunk == current.chunk && !currentWritten) {
            s = current; // the chunk read: handed on as it is; the writer gives it back to the reader
            currentWritten = true;
        } else {
            s = take(freeCopy); // one of the feeder's own chunks, which it reuses: a copy goes on
            s.chunk.clear();
            ChunkStabilizer.append(s.chunk, chunk);
        }
        offer(toWrite, s);
    }

    @Override
    public void finish() throws IOException {
        if (!finished) {
            finished = true;
            offer(toWrite, END);
        }
        try {
            while (writeThread.isAlive()) {
                throwWriteFailure();
                writeThread.join(POLL_MS);
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new InterruptedIOException("interrupted while stabilizing " + out);
        }
        throwWriteFailure();
    }

    @Override
    public long readNs() {
        return readNs;
    }

    @Override
    public long writeNs() {
        return writeNs + encodeNs;
    }

    @Override
    public void close() {
        stop = true;
        boolean interrupted = false;
        for (Thread t : new Thread[] {readThread, writeThread}) {
            while (t.isAlive()) {
                try {
                    t.join();
                } catch (InterruptedException e) {
                    interrupted = true;
                }
            }
        }
        if (interrupted) {
            Thread.currentThread().interrupt();
        }
    }
}

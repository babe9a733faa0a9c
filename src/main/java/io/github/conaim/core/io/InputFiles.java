package io.github.conaim.core.io;

import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.channels.Channels;
import java.nio.channels.SeekableByteChannel;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.attribute.BasicFileAttributes;

/**
 * The one bounded way to open an input file. Before a byte is read, the file must be a regular
 * file (a device such as {@code /dev/zero}, a FIFO or a socket is refused, so nothing blocks or
 * reads for ever) and no larger than its kind's limit, and than what this JVM can hold
 * ({@link MemoryBudget}); the message gives both sizes with their units. Reading stops at the limit
 * even when the file grows meanwhile.
 */
public final class InputFiles {

    /** A whole text file costs about this many times its size while it is decoded and parsed. */
    static final int TEXT_COST = 8;
    /** A whole binary file costs about this many times its size: its bytes and what they decode to. */
    static final int BINARY_COST = 2;

    private InputFiles() {
    }

    /** The kinds of input file and the size each may have. */
    public enum Kind {
        /** Any text input without a kind of its own (parameter files among them). */
        TEXT("an input file", 64L << 20),
        /** A sweep design. */
        DESIGN("a sweep design", 16L << 20),
        /** A scene. */
        SCENE("a scene", 16L << 20),
        /** A checkpoint's manifest or digest file. */
        CHECKPOINT("a checkpoint file", 4L << 20),
        /** A stored run's file: summary, metrics, trajectories, attention traces. */
        RESULTS("a results file", 256L << 20),
        /** A Piagetian result or catalog. */
        PIAGET("a Piagetian file", 64L << 20),
        /** A sensor log, read line by line. */
        LOG("a sensor log", 4L << 30),
        /** A binary Q table. */
        QTABLE("a Q-table file", 8L << 30, BINARY_COST);

        private final String what;
        private final long limit;
        private final int cost;

        Kind(String what, long limit) {
            this(what, limit, TEXT_COST);
        }

        Kind(String what, long limit, int cost) {
            this.what = what;
            this.limit = limit;
            this.cost = cost;
        }

        /** @return its name for people, with an article: {@code a scene} */
        public String what() {
            return what;
        }

        /** @return the largest size in bytes a file of this kind may have */
        public long limit() {
            return limit;
        }
    }

    /** A file refused before it was read: not a regular file, or too large. The message does not name the file. */
    public static final class RefusedException extends IOException {
        private static final long serialVersionUID = 1L;

        RefusedException(String message) {
            super(message);
        }
    }

    /**
     * Checks that {@code file} may be read as {@code kind} without reading it.
     *
     * @return its size in bytes
     * @throws NoSuchFileException when it does not exist
     * @throws RefusedException    when it is a folder, a device, FIFO or socket, or too large
     */
    public static long check(Path file, Kind kind) throws IOException {
        BasicFileAttributes a = Files.readAttributes(file, BasicFileAttributes.class);
        if (a.isDirectory()) {
            throw new RefusedException("is a folder, expected " + kind.what);
        }
        if (!a.isRegularFile()) {
            throw new RefusedException("is not a regular file (a device, FIFO or socket), expected " + kind.what);
        }
        long size = a.size();
        if (size > kind.limit) {
            throw new RefusedException(MemoryBudget.size(size) + ", more than the " + MemoryBudget.size(kind.limit)
                    + " " + kind.what + " may have");
        }
        return size;
    }

    /** @return the most bytes of {@code kind} this JVM may read into memory at once */
    static long wholeLimit(Kind kind) {
        // a Java array holds at most about 2^31 bytes
        return Math.min(Math.min(kind.limit, MemoryBudget.available() / kind.cost), Integer.MAX_VALUE - 16);
    }

    /**
     * Reads a whole file of {@code kind}.
     *
     * @throws NoSuchFileException when it does not exist
     * @throws RefusedException    when it is not a regular file, or larger than its kind or this JVM allows
     */
    public static byte[] readBytes(Path file, Kind kind) throws IOException {
        long size = check(file, kind);
        long limit = wholeLimit(kind);
        if (size > limit) {
            throw new RefusedException(MemoryBudget.size(size) + ", more than the " + MemoryBudget.size(limit)
                    + " this JVM can read of " + kind.what + " (set a larger -Xmx in CONAIM_JAVA_OPTS)");
        }
        try (SeekableByteChannel ch = Files.newByteChannel(file)) {
            ByteBuffer buf = ByteBuffer.allocate((int) Math.min(limit + 1, Math.max(size + 1, 1)));
            while (buf.hasRemaining() && ch.read(buf) >= 0) {
                // fill
            }
            if (!buf.hasRemaining()) {
                // it grew past its size: read on, but never past the limit
                ByteBuffer more = ByteBuffer.allocate((int) Math.min(limit + 1, Integer.MAX_VALUE - 8));
                buf.flip();
                more.put(buf);
                while (more.hasRemaining() && ch.read(more) >= 0) {
                    // fill
                }
                if (!more.hasRemaining()) {
                    throw new RefusedException("grew past " + MemoryBudget.size(limit) + " while it was read, more than"
                            + " " + kind.what + " may have");
                }
                buf = more;
            }
            byte[] out = new byte[buf.position()];
            buf.flip().get(out);
            return out;
        }
    }

    /**
     * Reads a whole text file of {@code kind} as strict UTF-8.
     *
     * @throws TextFiles.NotTextException at the first byte that is not UTF-8 text
     * @throws RefusedException           when it is not a regular file, or too large
     */
    public static String read(Path file, Kind kind) throws IOException {
        return TextFiles.decode(readBytes(file, kind));
    }

    /**
     * Opens a file of {@code kind} to be read as a stream, after {@link #check}; the stream ends at
     * the kind's limit.
     */
    public static InputStream open(Path file, Kind kind) throws IOException {
        check(file, kind);
        InputStream in = Channels.newInputStream(Files.newByteChannel(file));
        return new BoundedStream(in, kind);
    }

    private static final class BoundedStream extends java.io.FilterInputStream {
        private final Kind kind;
        private long left;

        BoundedStream(InputStream in, Kind kind) {
            super(in);
            this.kind = kind;
            this.left = kind.limit;
        }

        @Override
        public int read() throws IOException {
            byte[] one = new byte[1];
            return read(one, 0, 1) < 0 ? -1 : one[0] & 0xff;
        }

        @Override
        public int read(byte[] b, int off, int len) throws IOException {
            int n = super.read(b, off, (int) Math.min(len, left + 1));
            if (n > 0) {
                left -= n;
                if (left < 0) {
                    throw new RefusedException("grew past " + MemoryBudget.size(kind.limit) + " while it was read,"
                            + " more than " + kind.what + " may have");
                }
            }
            return n;
        }
    }
}

package io.github.conaim.learning;

import io.github.conaim.core.io.AtomicFiles;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.Arrays;
import java.util.zip.CRC32;

/**
 * The on-disk form of a Q table: a versioned, checksummed binary file.
 *
 * <p>Layout, big-endian:
 * <pre>
 * offset size  field
 *  0      8    magic "CONAIMQT"
 *  8      4    format version (1)
 * 12      4    state count
 * 16      4    action count
 * 20      4    encoding: 0 dense (every row), 1 sparse (only rows with a non-zero bit pattern)
 * 24      4    row count (dense: = state count)
 * 28      8    payload length in bytes
 * 36      8    CRC-32 of bytes 0..35 followed by the payload
 * 44      …    payload: dense, the doubles row by row; sparse, per row an int state index
 *              (strictly increasing) then its action-count doubles
 * </pre>
 * The writer picks whichever encoding is smaller: learning visits few of the 5^8 or 5^9 states, so
 * checkpoints are usually sparse and small. Values are stored bit for bit (−0.0 included), so a
 * resumed run continues exactly.
 */
public final class QTableFile {

    /** The current format version. */
    public static final int FORMAT_VERSION = 1;

    static final byte[] MAGIC = "CONAIMQT".getBytes(StandardCharsets.US_ASCII);
    static final int HEADER_BYTES = 44;
    static final int CHECKSUMMED_HEADER_BYTES = 36;
    static final int DENSE = 0;
    static final int SPARSE = 1;
    private static final int CHUNK = 1 << 16;

    /**
     * A table read from a file.
     *
     * @param stateCount  number of states
     * @param actionCount number of actions
     * @param values      the table, row-major by state
     */
    public record Table(int stateCount, int actionCount, double[] values) {
    }

    private QTableFile() {
    }

    /**
     * Writes a table atomically: a reader sees the old file or the new one, never a part.
     *
     * @throws IOException naming the file when it cannot be written
     */
    public static void write(Path file, int stateCount, int actionCount, double[] values) throws IOException {
        if ((long) stateCount * actionCount != values.length) {
            throw new IllegalArgumentException("table of " + values.length + " values is not " + stateCount
                    + " × " + actionCount);
        }
        int nonZeroRows = 0;
        for (int s = 0; s < stateCount; s++) {
            if (!zeroRow(values, s * actionCount, actionCount)) {
                nonZeroRows++;
            }
        }
        long denseBytes = (long) stateCount * actionCount * Double.BYTES;
        long sparseBytes = (long) nonZeroRows * (Integer.BYTES + (long) actionCount * Double.BYTES);
        boolean sparse = sparseBytes < denseBytes;
        int encoding = sparse ? SPARSE : DENSE;
        int rows = sparse ? nonZeroRows : stateCount;
        long payloadBytes = sparse ? sparseBytes : denseBytes;

        ByteBuffer header = ByteBuffer.allocate(HEADER_BYTES).order(ByteOrder.BIG_ENDIAN);
        header.put(MAGIC).putInt(FORMAT_VERSION).putInt(stateCount).putInt(actionCount)
                .putInt(encoding).putInt(rows).putLong(payloadBytes);
        CRC32 crc = new CRC32();
        crc.update(header.array(), 0, CHECKSUMMED_HEADER_BYTES);
        // First pass: the checksum, which the header carries before the payload.
        try {
            emitPayload(values, stateCount, actionCount, sparse, (buf, len) -> crc.update(buf, 0, len));
        } catch (IOException e) {
            throw new IllegalStateException("checksum pass cannot fail", e);
        }
        header.putLong(crc.getValue());
        try {
            AtomicFiles.write(file, out -> {
                out.write(header.array());
                emitPayload(values, stateCount, actionCount, sparse, (buf, len) -> out.write(buf, 0, len));
            });
        } catch (UncheckedIOException e) { // AtomicFiles names the file in the message
            throw new IOException(e.getMessage(), e.getCause());
        }
    }

    private interface Sink {
        void accept(byte[] buffer, int length) throws IOException;
    }

    private static void emitPayload(double[] values, int stateCount, int actionCount, boolean sparse, Sink sink)
            throws IOException {
        int rowBytes = (sparse ? Integer.BYTES : 0) + actionCount * Double.BYTES;
        ByteBuffer buf = ByteBuffer.allocate(Math.max(CHUNK, rowBytes)).order(ByteOrder.BIG_ENDIAN);
        for (int s = 0; s < stateCount; s++) {
            int base = s * actionCount;
            if (sparse && zeroRow(values, base, actionCount)) {
                continue;
            }
            if (buf.remaining() < rowBytes) {
                sink.accept(buf.array(), buf.position());
                buf.clear();
            }
            if (sparse) {
                buf.putInt(s);
            }
            for (int a = 0; a < actionCount; a++) {
                buf.putDouble(values[base + a]);
            }
        }
        if (buf.position() > 0) {
            sink.accept(buf.array(), buf.position());
        }
    }

    private static boolean zeroRow(double[] values, int base, int actionCount) {
        for (int a = 0; a < actionCount; a++) {
            if (Double.doubleToRawLongBits(values[base + a]) != 0L) {
                return false;
            }
        }
        return true;
    }

    /**
     * Reads and checks a table.
     *
     * @throws QTableFileException naming the file and the problem: missing, shorter than its
     *                             header or its payload, trailing bytes, wrong magic or version,
     *                             inconsistent header, checksum mismatch, bad row index, non-finite value
     * @throws IOException         when the file cannot be read
     */
    public static Table read(Path file) throws IOException {
        try (FileChannel ch = FileChannel.open(file, StandardOpenOption.READ)) {
            long size = ch.size();
            if (size < HEADER_BYTES) {
                throw new QTableFileException(file, "truncated: " + size + " bytes, shorter than the "
                        + HEADER_BYTES + "-byte header");
            }
            ByteBuffer header = ByteBuffer.allocate(HEADER_BYTES).order(ByteOrder.BIG_ENDIAN);
            readFully(ch, header, file);
            header.flip();
            byte[] magic = new byte[MAGIC.length];
            header.get(magic);
            if (!java.util.Arrays.equals(magic, MAGIC)) {
                throw new QTableFileException(file, "not a conaim Q-table file (magic is \""
                        + printable(magic) + "\", expected \"CONAIMQT\")");
            }
            int version = header.getInt();
            if (version != FORMAT_VERSION) {
                throw new QTableFileException(file, "format version " + version
                        + " is not supported (this build reads version " + FORMAT_VERSION + ")");
            }
            int states = header.getInt();
            int actions = header.getInt();
            int encoding = header.getInt();
            int rows = header.getInt();
            long payloadBytes = header.getLong();
            long storedCrc = header.getLong();
            if (states <= 0 || actions <= 0 || (long) states * actions > Integer.MAX_VALUE - 8) {
                throw new QTableFileException(file, "header is corrupt: " + states + " states × " + actions + " actions");
            }
            long expectedPayload = expectedPayload(file, encoding, states, actions, rows);
            if (payloadBytes != expectedPayload) {
                throw new QTableFileException(file, "header is corrupt: payload length " + payloadBytes
                        + " bytes, the dimensions need " + expectedPayload);
            }
            long expectedSize = HEADER_BYTES + expectedPayload;
            if (size < expectedSize) {
                throw new QTableFileException(file, "truncated: " + size + " bytes, expected " + expectedSize);
            }
            if (size > expectedSize) {
                throw new QTableFileException(file, "has " + (size - expectedSize)
                        + " unexpected bytes after the table (" + size + " bytes, expected " + expectedSize + ")");
            }
            CRC32 crc = new CRC32();
            crc.update(header.array(), 0, CHECKSUMMED_HEADER_BYTES);
            ByteBuffer payload = ByteBuffer.allocate((int) expectedPayload).order(ByteOrder.BIG_ENDIAN);
            readFully(ch, payload, file);
            crc.update(payload.array(), 0, payload.capacity());
            if (crc.getValue() != storedCrc) {
                throw new QTableFileException(file, String.format(
                        "checksum mismatch (stored %08x, computed %08x): the file is corrupt", storedCrc, crc.getValue()));
            }
            payload.flip();
            double[] values = values(file, payload, encoding, states, actions, rows);
            return new Table(states, actions, values);
        } catch (NoSuchFileException e) {
            throw new QTableFileException(file, "does not exist", e);
        }
    }

    /**
     * Checks, from its header alone, that a stored table (of either learner: {@link QTableFile} or
     * {@link CstQTableFile}) has the size its declared shape gives, before anything reads, hashes or
     * decodes the rest: a file larger or smaller than its header says is refused at once, whatever
     * its size.
     *
     * @return the file's size in bytes
     * @throws QTableFileException naming the file, its size and the declared shape
     * @throws IOException         when it cannot be read
     */
    public static long requireDeclaredSize(Path file) throws IOException {
        long size;
        try {
            size = io.github.conaim.core.io.InputFiles.check(file, io.github.conaim.core.io.InputFiles.Kind.QTABLE);
        } catch (io.github.conaim.core.io.InputFiles.RefusedException e) {
            throw new QTableFileException(file, e.getMessage(), e);
        } catch (NoSuchFileException e) {
            throw new QTableFileException(file, "does not exist", e);
        }
        ByteBuffer h = ByteBuffer.allocate(CstQTableFile.HEADER_BYTES).order(ByteOrder.BIG_ENDIAN);
        try (FileChannel ch = FileChannel.open(file, StandardOpenOption.READ)) {
            while (h.hasRemaining() && ch.read(h) >= 0) {
                // fill
            }
        }
        h.flip();
        byte[] magic = new byte[MAGIC.length];
        if (h.remaining() < MAGIC.length) {
            return size; // too short for any header: the readers say so
        }
        h.get(magic);
        long expected;
        String shape;
        if (Arrays.equals(magic, MAGIC) && h.limit() >= HEADER_BYTES) {
            int states = h.getInt(12);
            int actions = h.getInt(16);
            int rows = h.getInt(24);
            if (states <= 0 || actions <= 0 || rows < 0 || rows > states) {
                throw new QTableFileException(file, "header is corrupt: " + states + " states × " + actions
                        + " actions, " + rows + " rows");
            }
            int encoding = h.getInt(20);
            expected = HEADER_BYTES + expectedPayload(file, encoding, states, actions, rows);
            shape = states + " states × " + actions + " actions, " + rows + " rows";
        } else if (Arrays.equals(magic, CstQTableFile.MAGIC) && h.limit() >= CstQTableFile.HEADER_BYTES) {
            int states = h.getInt(12);
            int actions = h.getInt(16);
            int rows = h.getInt(40);
            if (states <= 0 || actions <= 0 || actions > 64 || rows < 0 || rows > states) {
                throw new QTableFileException(file, "header is corrupt: " + states + " states × " + actions
                        + " actions, " + rows + " rows");
            }
            expected = CstQTableFile.HEADER_BYTES + (long) rows * (Integer.BYTES + Long.BYTES
                    + (long) actions * Double.BYTES);
            shape = states + " states × " + actions + " actions, " + rows + " rows";
        } else {
            // too short for its header, or not a table at all: the readers say which
            return size;
        }
        if (size != expected) {
            throw new QTableFileException(file, size + " bytes, but its header declares a table of " + expected
                    + " bytes (" + shape + ")");
        }
        return size;
    }

    /** @return the payload's length the header's dimensions need; @throws QTableFileException if they disagree */
    private static long expectedPayload(Path file, int encoding, int states, int actions, int rows)
            throws QTableFileException {
        if (encoding == DENSE) {
            if (rows != states) {
                throw new QTableFileException(file, "header is corrupt: dense table with " + rows
                        + " rows for " + states + " states");
            }
            return (long) states * actions * Double.BYTES;
        } else if (encoding == SPARSE) {
            if (rows < 0 || rows > states) {
                throw new QTableFileException(file, "header is corrupt: sparse table with " + rows
                        + " rows for " + states + " states");
            }
            return (long) rows * (Integer.BYTES + (long) actions * Double.BYTES);
        } else {
            throw new QTableFileException(file, "header is corrupt: unknown encoding " + encoding);
        }
    }

    /** @return the Q values the payload holds, every row index and value checked */
    private static double[] values(Path file, ByteBuffer payload, int encoding, int states, int actions, int rows)
            throws QTableFileException {
        double[] values = new double[states * actions];
        if (encoding == DENSE) {
            payload.asDoubleBuffer().get(values);
        } else {
            int previous = -1;
            for (int r = 0; r < rows; r++) {
                int s = payload.getInt();
                if (s <= previous || s >= states) {
                    throw new QTableFileException(file, "row " + r + " has state index " + s
                            + (s >= states ? ", outside [0, " + states + ")" : ", not after the previous row's " + previous));
                }
                previous = s;
                for (int a = 0; a < actions; a++) {
                    values[s * actions + a] = payload.getDouble();
                }
            }
        }
        for (int i = 0; i < values.length; i++) {
            if (!Double.isFinite(values[i])) {
                throw new QTableFileException(file, "Q(state " + (i / actions) + ", action " + (i % actions)
                        + ") is " + values[i] + ", not a finite number");
            }
        }
        return values;
    }

    private static void readFully(FileChannel ch, ByteBuffer buf, Path file) throws IOException {
        while (buf.hasRemaining()) {
            if (ch.read(buf) < 0) {
                throw new QTableFileException(file, "truncated while reading (the file shrank)");
            }
        }
    }

    private static String printable(byte[] bytes) {
        StringBuilder sb = new StringBuilder();
        for (byte b : bytes) {
            sb.append(b >= 0x20 && b < 0x7f ? (char) b : '?');
        }
        return sb.toString();
    }
}

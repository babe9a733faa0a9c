package io.github.conaim.learning;

import io.github.conaim.core.io.AtomicFiles;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.zip.CRC32;

/**
 * The on-disk form of a {@link QLearning} with {@link StandardOptions} that carry more than one
 * table: the tables of double Q-learning and the visit counts of the exploration bonus, all of
 * one state × action shape. A sibling of {@link QTableFile}, which stays the format of the
 * thesis's single table.
 *
 * <p>Layout, big-endian:
 * <pre>
 * offset size  field
 *  0      8    magic "CONAIMQS"
 *  8      4    format version (1)
 * 12      4    state count
 * 16      4    action count
 * 20      4    table count k (1..8)
 * 24      4    row count
 * 28      8    payload length in bytes
 * 36      8    CRC-32 of bytes 0..35 followed by the payload
 * 44      …    payload: k doubles, each table's default value; then per row (state indices strictly
 *              increasing) an int state index and, table after table, its action-count doubles
 * </pre>
 * A row is written when any table's row holds a value whose bits differ from that table's
 * default; the rows not written hold the defaults. Values are kept bit for bit and must be finite.
 */
public final class QTableSetFile {

    /** The current format version. */
    public static final int FORMAT_VERSION = 1;
    /** The most tables a file holds. */
    public static final int MAX_TABLES = 8;

    static final byte[] MAGIC = "CONAIMQS".getBytes(StandardCharsets.US_ASCII);
    static final int HEADER_BYTES = 44;
    static final int CHECKSUMMED_HEADER_BYTES = 36;

    private QTableSetFile() {
    }

    /**
     * Writes the tables atomically, each one's default its value most rows are expected to keep.
     *
     * @param tables   k tables of {@code stateCount × actionCount} values, row-major by state
     * @param defaults each table's default value
     * @throws IOException naming the file when it cannot be written
     */
    public static void write(Path file, int stateCount, int actionCount, double[][] tables, double[] defaults)
            throws IOException {
        int k = tables.length;
        if (k < 1 || k > MAX_TABLES || defaults.length != k) {
            throw new IllegalArgumentException(k + " tables and " + defaults.length + " defaults: 1.." + MAX_TABLES
                    + " tables, one default each");
        }
        for (double[] t : tables) {
            if ((long) stateCount * actionCount != t.length) {
                throw new IllegalArgumentException("table of " + t.length + " values is not " + stateCount + " × "
                        + actionCount);
            }
        }
        int rows = 0;
        for (int s = 0; s < stateCount; s++) {
            if (stored(tables, defaults, s * actionCount, actionCount)) {
                rows++;
            }
        }
        long payloadBytes = payload(k, actionCount, rows);
        if (payloadBytes > Integer.MAX_VALUE - 8) {
            throw new IllegalArgumentException("the tables need " + payloadBytes + " bytes, more than one file holds");
        }
        ByteBuffer payload = ByteBuffer.allocate((int) payloadBytes).order(ByteOrder.BIG_ENDIAN);
        for (double d : defaults) {
            payload.putDouble(d);
        }
        for (int s = 0; s < stateCount; s++) {
            int base = s * actionCount;
            if (!stored(tables, defaults, base, actionCount)) {
                continue;
            }
            payload.putInt(s);
            for (double[] t : tables) {
                for (int a = 0; a < actionCount; a++) {
                    payload.putDouble(t[base + a]);
                }
            }
        }
        ByteBuffer header = ByteBuffer.allocate(HEADER_BYTES).order(ByteOrder.BIG_ENDIAN);
        header.put(MAGIC).putInt(FORMAT_VERSION).putInt(stateCount).putInt(actionCount).putInt(k).putInt(rows)
                .putLong(payloadBytes);
        CRC32 crc = new CRC32();
        crc.update(header.array(), 0, CHECKSUMMED_HEADER_BYTES);
        crc.update(payload.array(), 0, payload.capacity());
        header.putLong(crc.getValue());
        try {
            AtomicFiles.write(file, out -> {
                out.write(header.array());
                out.write(payload.array());
            });
        } catch (UncheckedIOException e) { // AtomicFiles names the file in the message
            throw new IOException(e.getMessage(), e.getCause());
        }
    }

    private static long payload(int k, int actionCount, long rows) {
        return (long) k * Double.BYTES + rows * (Integer.BYTES + (long) k * actionCount * Double.BYTES);
    }

    private static boolean stored(double[][] tables, double[] defaults, int base, int actionCount) {
        for (int i = 0; i < tables.length; i++) {
            long d = Double.doubleToRawLongBits(defaults[i]);
            for (int a = 0; a < actionCount; a++) {
                if (Double.doubleToRawLongBits(tables[i][base + a]) != d) {
                    return true;
                }
            }
        }
        return false;
    }

    /**
     * Reads a file of {@code tables} tables of this shape.
     *
     * @return the tables, in the order written
     * @throws QTableFileException naming the file and the problem: missing, not this format, of
     *                             another version, shape or table count, truncated, corrupt
     * @throws IOException         when the file cannot be read
     */
    public static double[][] read(Path file, int stateCount, int actionCount, int tables) throws IOException {
        byte[] bytes;
        try {
            bytes = Files.readAllBytes(file);
        } catch (NoSuchFileException e) {
            throw new QTableFileException(file, "does not exist", e);
        }
        if (bytes.length < HEADER_BYTES) {
            throw new QTableFileException(file, "truncated: " + bytes.length + " bytes, shorter than the "
                    + HEADER_BYTES + "-byte header");
        }
        ByteBuffer b = ByteBuffer.wrap(bytes).order(ByteOrder.BIG_ENDIAN);
        byte[] magic = new byte[MAGIC.length];
        b.get(magic);
        if (!Arrays.equals(magic, MAGIC)) {
            String hint = Arrays.equals(magic, QTableFile.MAGIC) ? " (a single-table file of the thesis's learner)"
                    : "";
            throw new QTableFileException(file, "not a conaim Q-table set file (magic is \""
                    + new String(magic, StandardCharsets.US_ASCII).replaceAll("[^ -~]", "?")
                    + "\", expected \"CONAIMQS\")" + hint);
        }
        int version = b.getInt();
        if (version != FORMAT_VERSION) {
            throw new QTableFileException(file, "format version " + version + " is not supported (this build reads"
                    + " version " + FORMAT_VERSION + ")");
        }
        int states = b.getInt();
        int actions = b.getInt();
        int k = b.getInt();
        int rows = b.getInt();
        long payloadBytes = b.getLong();
        long storedCrc = b.getLong();
        if (states != stateCount || actions != actionCount || k != tables) {
            throw new QTableFileException(file, "holds " + k + " tables of " + states + " states × " + actions
                    + " actions, this learner has " + tables + " of " + stateCount + " × " + actionCount);
        }
        if (rows < 0 || rows > states || payloadBytes != payload(k, actions, rows)) {
            throw new QTableFileException(file, "header is corrupt: " + rows + " rows, payload length "
                    + payloadBytes + " bytes");
        }
        if (bytes.length != HEADER_BYTES + payloadBytes) {
            throw new QTableFileException(file, (bytes.length < HEADER_BYTES + payloadBytes ? "truncated: " : "too long: ")
                    + bytes.length + " bytes, expected " + (HEADER_BYTES + payloadBytes));
        }
        CRC32 crc = new CRC32();
        crc.update(bytes, 0, CHECKSUMMED_HEADER_BYTES);
        crc.update(bytes, HEADER_BYTES, (int) payloadBytes);
        if (crc.getValue() != storedCrc) {
            throw new QTableFileException(file, String.format(
                    "checksum mismatch (stored %08x, computed %08x): the file is corrupt", storedCrc, crc.getValue()));
        }
        double[][] out = new double[k][states * actions];
        for (int i = 0; i < k; i++) {
            double d = b.getDouble();
            if (!Double.isFinite(d)) {
                throw new QTableFileException(file, "table " + i + "'s default value " + d + " is not finite");
            }
            Arrays.fill(out[i], d);
        }
        int previous = -1;
        for (int r = 0; r < rows; r++) {
            int s = b.getInt();
            if (s <= previous || s >= states) {
                throw new QTableFileException(file, "row " + r + " has state " + s + ", out of order or outside [0, "
                        + states + ")");
            }
            previous = s;
            for (int i = 0; i < k; i++) {
                for (int a = 0; a < actions; a++) {
                    double v = b.getDouble();
                    if (!Double.isFinite(v)) {
                        throw new QTableFileException(file, "table " + i + " holds " + v + " at state " + s
                                + ", action " + a);
                    }
                    out[i][s * actions + a] = v;
                }
            }
        }
        return out;
    }
}

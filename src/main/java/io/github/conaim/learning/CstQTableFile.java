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
 * The on-disk form of a {@link CstQLearning}: a sibling of {@link QTableFile} that also keeps
 * which pairs are recorded, the pair the next late update will change, and the sticky action.
 *
 * <p>Layout, big-endian:
 * <pre>
 * offset size  field
 *  0      8    magic "CONAIMQC"
 *  8      4    format version (1)
 * 12      4    state count
 * 16      4    action count (1..64)
 * 20      4    pending state (−1: none)
 * 24      4    pending action (−1 exactly when there is no pending state)
 * 28      4    sticky action (−1: none)
 * 32      8    default recorded mask: the mask of every row not in the payload
 * 40      4    row count
 * 44      8    payload length in bytes
 * 52      8    CRC-32 of bytes 0..51 followed by the payload
 * 60      …    payload: per row, an int state index (strictly increasing), the long recorded
 *              mask, then its action-count doubles
 * </pre>
 * The writer takes as default mask whichever of "nothing recorded" and "all recorded" is the more
 * common, and writes only the rows that differ from (default mask, all values +0.0). Values are
 * kept bit for bit. Reading checks the header, the lengths, the checksum, the row indices, that
 * masks only name existing actions, that values are finite and that unrecorded values are +0.0;
 * each failure is a {@link QTableFileException}.
 */
public final class CstQTableFile {

    /** The current format version. */
    public static final int FORMAT_VERSION = 1;

    static final byte[] MAGIC = "CONAIMQC".getBytes(StandardCharsets.US_ASCII);
    static final int HEADER_BYTES = 60;
    static final int CHECKSUMMED_HEADER_BYTES = 52;

    /**
     * The stored state of a CST learner.
     *
     * @param stateCount    number of states
     * @param actionCount   number of actions
     * @param values        the values, row-major by state
     * @param recorded      per state, the recorded actions' bitmask
     * @param pendingState  the remembered pair's state, −1 if none
     * @param pendingAction the remembered pair's action, −1 if none
     * @param stickyAction  the previous action random choices repeat, −1 if none
     */
    public record Table(int stateCount, int actionCount, double[] values, long[] recorded, int pendingState,
            int pendingAction, int stickyAction) {
    }

    private CstQTableFile() {
    }

    /**
     * Writes atomically: a reader sees the old file or the new one, never a part.
     *
     * @throws IOException naming the file when it cannot be written
     */
    public static void write(Path file, Table t) throws IOException {
        int states = t.stateCount();
        int actions = t.actionCount();
        if ((long) states * actions != t.values().length || t.recorded().length != states) {
            throw new IllegalArgumentException("table arrays do not match " + states + " × " + actions);
        }
        long full = actions == 64 ? -1L : (1L << actions) - 1;
        int allRecorded = 0;
        for (long m : t.recorded()) {
            if (m == full) {
                allRecorded++;
            }
        }
        long defaultMask = allRecorded * 2L > states ? full : 0L;
        int rows = 0;
        for (int s = 0; s < states; s++) {
            if (differs(t, s, defaultMask)) {
                rows++;
            }
        }
        int rowBytes = Integer.BYTES + Long.BYTES + actions * Double.BYTES;
        long payloadBytes = (long) rows * rowBytes;
        if (HEADER_BYTES + payloadBytes > Integer.MAX_VALUE - 8) {
            throw new IllegalArgumentException("table too large for one file buffer: " + payloadBytes + " bytes");
        }
        ByteBuffer buf = ByteBuffer.allocate((int) (HEADER_BYTES + payloadBytes)).order(ByteOrder.BIG_ENDIAN);
        buf.put(MAGIC).putInt(FORMAT_VERSION).putInt(states).putInt(actions).putInt(t.pendingState())
                .putInt(t.pendingAction()).putInt(t.stickyAction()).putLong(defaultMask).putInt(rows)
                .putLong(payloadBytes);
        buf.position(HEADER_BYTES);
        for (int s = 0; s < states; s++) {
            if (differs(t, s, defaultMask)) {
                buf.putInt(s).putLong(t.recorded()[s]);
                for (int a = 0; a < actions; a++) {
                    buf.putDouble(t.values()[s * actions + a]);
                }
            }
        }
        byte[] bytes = buf.array();
        CRC32 crc = new CRC32();
        crc.update(bytes, 0, CHECKSUMMED_HEADER_BYTES);
        crc.update(bytes, HEADER_BYTES, (int) payloadBytes);
        buf.putLong(CHECKSUMMED_HEADER_BYTES, crc.getValue());
        try {
            AtomicFiles.writeBytes(file, bytes);
        } catch (UncheckedIOException e) { // AtomicFiles names the file in the message
            throw new IOException(e.getMessage(), e.getCause());
        }
    }

    private static boolean differs(Table t, int s, long defaultMask) {
        if (t.recorded()[s] != defaultMask) {
            return true;
        }
        int base = s * t.actionCount();
        for (int a = 0; a < t.actionCount(); a++) {
            if (Double.doubleToRawLongBits(t.values()[base + a]) != 0L) {
                return true;
            }
        }
        return false;
    }

    /**
     * Reads and checks a stored CST learner.
     *
     * @throws QTableFileException naming the file and the problem
     * @throws IOException         when the file cannot be read
     */
    public static Table read(Path file) throws IOException {
        byte[] bytes;
        try {
            bytes = io.github.conaim.core.io.InputFiles.readBytes(file, io.github.conaim.core.io.InputFiles.Kind.QTABLE);
        } catch (NoSuchFileException e) {
            throw new QTableFileException(file, "does not exist", e);
        } catch (io.github.conaim.core.io.InputFiles.RefusedException e) {
            throw new QTableFileException(file, e.getMessage(), e);
        }
        if (bytes.length >= MAGIC.length && !Arrays.equals(bytes, 0, MAGIC.length, MAGIC, 0, MAGIC.length)) {
            throw new QTableFileException(file, "not a conaim CST Q-table file (magic is not \"CONAIMQC\""
                    + (Arrays.equals(bytes, 0, MAGIC.length, QTableFile.MAGIC, 0, MAGIC.length)
                    ? "; it is a STANDARD Q-table file)" : ")"));
        }
        if (bytes.length < HEADER_BYTES) {
            throw new QTableFileException(file, "truncated: " + bytes.length + " bytes, shorter than the "
                    + HEADER_BYTES + "-byte header");
        }
        ByteBuffer buf = ByteBuffer.wrap(bytes).order(ByteOrder.BIG_ENDIAN);
        buf.position(MAGIC.length);
        int version = buf.getInt();
        if (version != FORMAT_VERSION) {
            throw new QTableFileException(file, "format version " + version
                    + " is not supported (this build reads version " + FORMAT_VERSION + ")");
        }
        int states = buf.getInt();
        int actions = buf.getInt();
        int pendingState = buf.getInt();
        int pendingAction = buf.getInt();
        int stickyAction = buf.getInt();
        long defaultMask = buf.getLong();
        int rows = buf.getInt();
        long payloadBytes = buf.getLong();
        long storedCrc = buf.getLong();
        if (states <= 0 || actions <= 0 || actions > 64 || (long) states * actions > Integer.MAX_VALUE - 8) {
            throw new QTableFileException(file, "header is corrupt: " + states + " states × " + actions + " actions");
        }
        long full = actions == 64 ? -1L : (1L << actions) - 1;
        if (pendingState < -1 || pendingState >= states || pendingAction < -1 || pendingAction >= actions
                || (pendingState < 0) != (pendingAction < 0) || stickyAction < -1 || stickyAction >= actions) {
            throw new QTableFileException(file, "header is corrupt: pending pair (" + pendingState + ", "
                    + pendingAction + "), sticky action " + stickyAction);
        }
        if ((defaultMask & ~full) != 0 || rows < 0 || rows > states) {
            throw new QTableFileException(file, "header is corrupt: default mask " + Long.toHexString(defaultMask)
                    + ", " + rows + " rows");
        }
        long rowBytes = Integer.BYTES + Long.BYTES + (long) actions * Double.BYTES;
        if (payloadBytes != rows * rowBytes) {
            throw new QTableFileException(file, "header is corrupt: payload length " + payloadBytes
                    + " bytes, " + rows + " rows need " + rows * rowBytes);
        }
        long expected = HEADER_BYTES + payloadBytes;
        if (bytes.length < expected) {
            throw new QTableFileException(file, "truncated: " + bytes.length + " bytes, expected " + expected);
        }
        if (bytes.length > expected) {
            throw new QTableFileException(file, "has " + (bytes.length - expected)
                    + " unexpected bytes after the table (" + bytes.length + " bytes, expected " + expected + ")");
        }
        CRC32 crc = new CRC32();
        crc.update(bytes, 0, CHECKSUMMED_HEADER_BYTES);
        crc.update(bytes, HEADER_BYTES, (int) payloadBytes);
        if (crc.getValue() != storedCrc) {
            throw new QTableFileException(file, String.format(
                    "checksum mismatch (stored %08x, computed %08x): the file is corrupt", storedCrc, crc.getValue()));
        }
        double[] values = new double[states * actions];
        long[] recorded = new long[states];
        Arrays.fill(recorded, defaultMask);
        buf.position(HEADER_BYTES);
        readRows(file, buf, rows, states, actions, full, values, recorded);
        return new Table(states, actions, values, recorded, pendingState, pendingAction, stickyAction);
    }

    /** Reads the payload's rows into {@code values} and {@code recorded}, every index, mask and value checked. */
    private static void readRows(Path file, ByteBuffer buf, int rows, int states, int actions, long full,
            double[] values, long[] recorded) throws QTableFileException {
        int previous = -1;
        for (int r = 0; r < rows; r++) {
            int s = buf.getInt();
            if (s <= previous || s >= states) {
                throw new QTableFileException(file, "row " + r + " has state index " + s
                        + (s >= states ? ", outside [0, " + states + ")" : ", not after the previous row's " + previous));
            }
            previous = s;
            long mask = buf.getLong();
            if ((mask & ~full) != 0) {
                throw new QTableFileException(file, "state " + s + " records actions beyond " + actions);
            }
            recorded[s] = mask;
            for (int a = 0; a < actions; a++) {
                double v = buf.getDouble();
                if (!Double.isFinite(v)) {
                    throw new QTableFileException(file, "Q(state " + s + ", action " + a + ") is " + v
                            + ", not a finite number");
                }
                if ((mask >>> a & 1L) == 0 && Double.doubleToRawLongBits(v) != 0L) {
                    throw new QTableFileException(file, "Q(state " + s + ", action " + a + ") is unrecorded but holds " + v);
                }
                values[s * actions + a] = v;
            }
        }
    }
}

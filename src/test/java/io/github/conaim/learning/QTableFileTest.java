package io.github.conaim.learning;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.stream.Stream;
import java.util.zip.CRC32;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class QTableFileTest {

    @TempDir
    Path dir;

    private static void assertBitEqual(QLearning expected, QLearning actual) {
        double[] e = expected.table();
        double[] a = actual.table();
        assertEquals(e.length, a.length);
        for (int i = 0; i < e.length; i++) {
            if (Double.doubleToRawLongBits(e[i]) != Double.doubleToRawLongBits(a[i])) {
                throw new AssertionError("cell " + i + ": " + e[i] + " != " + a[i]);
            }
        }
    }

    @Test
    void sparseRoundTripIsBitExactAndSmall() throws IOException {
        int states = 390_625; // 5^8
        QLearning q = new QLearning(states, 4, 1);
        q.setQ(-0.0, 7, 1); // −0.0 is not +0.0: its row must be kept
        q.setQ(Double.MIN_VALUE, 1000, 3);
        q.setQ(1e300, states - 1, 0);
        q.setQ(-2.5, 1000, 0);
        Path f = dir.resolve("q.bin");
        q.storeQ(f);
        // three non-zero rows, each an int index and 4 doubles
        assertEquals(QTableFile.HEADER_BYTES + 3 * (4 + 4 * 8), Files.size(f));
        QLearning back = new QLearning(states, 4, 99);
        back.setQ(5.0, 3, 3); // recovery replaces, not merges
        back.recoverQ(f);
        assertBitEqual(q, back);
    }

    @Test
    void aTableOfAnotherSizeThanItsHeaderDeclaresIsRefusedBeforeItIsRead() throws IOException {
        QLearning q = new QLearning(390_625, 4, 1);
        q.setQ(1.5, 1000, 3);
        Path f = dir.resolve("q.bin");
        q.storeQ(f);
        long size = QTableFile.HEADER_BYTES + (4 + 4 * 8);
        assertEquals(size, QTableFile.requireDeclaredSize(f));
        // grown by a megabyte of zeros: refused from its header alone, naming both sizes
        Files.write(f, new byte[1 << 20], java.nio.file.StandardOpenOption.APPEND);
        QTableFileException e = assertThrows(QTableFileException.class, () -> QTableFile.requireDeclaredSize(f));
        assertContains(e.getMessage(), (size + (1 << 20)) + " bytes, but its header declares a table of " + size
                + " bytes (390625 states × 4 actions, 1 rows)");
        // the CST learner's format too: 3 states, 2 actions, one recorded row of 4 + 8 + 2 × 8 bytes
        CstQLearning c = new CstQLearning(3, 2, 1L, CstOptions.DEFAULTS, java.util.List.of("A", "B"));
        Path g = dir.resolve("c.bin");
        c.storeQ(g);
        long cs = Files.size(g);
        assertEquals(cs, QTableFile.requireDeclaredSize(g));
        Files.write(g, new byte[8], java.nio.file.StandardOpenOption.APPEND);
        assertThrows(QTableFileException.class, () -> QTableFile.requireDeclaredSize(g));
    }

    @Test
    void denseRoundTripWhenEveryRowIsUsed() throws IOException {
        QLearning q = new QLearning(3, 2, 1);
        double[] v = {1, -2, 3.25, 4, 5e-10, -6};
        for (int i = 0; i < 6; i++) {
            q.setQ(v[i], i / 2, i % 2);
        }
        Path f = dir.resolve("dense.q");
        q.storeQ(f);
        assertEquals(QTableFile.HEADER_BYTES + 6 * 8, Files.size(f));
        QTableFile.Table t = QTableFile.read(f);
        assertEquals(3, t.stateCount());
        assertEquals(2, t.actionCount());
        assertTrue(Arrays.equals(v, t.values()));
    }

    @Test
    void anAllZeroTableIsAnEmptySparseFile() throws IOException {
        QLearning q = new QLearning(100, 3, 1);
        Path f = dir.resolve("zero.q");
        q.storeQ(f);
        assertEquals(QTableFile.HEADER_BYTES, Files.size(f));
        QLearning back = new QLearning(100, 3, 1);
        back.setQ(1, 0, 0);
        back.recoverQ(f);
        assertBitEqual(q, back);
    }

    @Test
    void writingReplacesTheOldFileAndLeavesNoTemporaryFile() throws IOException {
        Path f = dir.resolve("sub").resolve("q.bin");
        QLearning q = new QLearning(10, 3, 1);
        q.setQ(1.0, 2, 2);
        q.storeQ(f);
        q.setQ(2.0, 2, 2);
        q.storeQ(f);
        QLearning back = new QLearning(10, 3, 1);
        back.recoverQ(f);
        assertEquals(2.0, back.getQ(2, 2));
        try (Stream<Path> files = Files.list(f.getParent())) {
            assertEquals(1, files.count(), "only the table, no leftover temporary file");
        }
    }

    // ---------------------------------------------------------------- corrupt files

    private Path stored() throws IOException {
        QLearning q = new QLearning(10, 3, 1);
        q.setQ(1.0, 2, 1);
        q.setQ(-4.0, 8, 0);
        Path f = dir.resolve("t.q");
        q.storeQ(f);
        return f;
    }

    private static String problem(Path f) {
        QTableFileException e = assertThrows(QTableFileException.class, () -> QTableFile.read(f));
        assertEquals(f, e.getFile());
        assertTrue(e.getMessage().contains(f.toString()), e.getMessage());
        return e.getProblem();
    }

    private static void assertContains(String text, String part) {
        assertTrue(text.contains(part), "'" + text + "' should mention '" + part + "'");
    }

    @Test
    void missingFile() {
        assertContains(problem(dir.resolve("none.q")), "does not exist");
    }

    @Test
    void emptyFileAndShortHeader() throws IOException {
        Path f = dir.resolve("empty.q");
        Files.write(f, new byte[0]);
        assertContains(problem(f), "truncated: 0 bytes");
        Files.write(f, Arrays.copyOf(Files.readAllBytes(stored()), 20));
        assertContains(problem(f), "truncated: 20 bytes");
    }

    @Test
    void notAQTable() throws IOException {
        Path f = dir.resolve("text.q");
        Files.writeString(f, "{\"this\": \"is JSON, not a Q table at all, but long enough\"}");
        assertContains(problem(f), "not a conaim Q-table file");
    }

    @Test
    void otherFormatVersion() throws IOException {
        Path f = stored();
        byte[] b = Files.readAllBytes(f);
        ByteBuffer.wrap(b).putInt(8, 2);
        Files.write(f, b);
        assertContains(problem(f), "format version 2 is not supported");
    }

    @Test
    void truncatedPayload() throws IOException {
        Path f = stored();
        byte[] b = Files.readAllBytes(f);
        Files.write(f, Arrays.copyOf(b, b.length - 5));
        assertContains(problem(f), "truncated: " + (b.length - 5) + " bytes, expected " + b.length);
    }

    @Test
    void trailingBytes() throws IOException {
        Path f = stored();
        byte[] b = Files.readAllBytes(f);
        Files.write(f, Arrays.copyOf(b, b.length + 3));
        assertContains(problem(f), "3 unexpected bytes");
    }

    @Test
    void flippedPayloadBitFailsTheChecksum() throws IOException {
        Path f = stored();
        byte[] b = Files.readAllBytes(f);
        b[b.length - 3] ^= 0x10;
        Files.write(f, b);
        assertContains(problem(f), "checksum mismatch");
    }

    @Test
    void alteredButConsistentHeaderFailsTheChecksum() throws IOException {
        Path f = stored();
        byte[] b = Files.readAllBytes(f);
        ByteBuffer.wrap(b).putInt(12, 9); // 9 states instead of 10: the sparse rows still fit
        Files.write(f, b);
        assertContains(problem(f), "checksum mismatch");
    }

    @Test
    void inconsistentHeader() throws IOException {
        Path f = stored();
        byte[] b = Files.readAllBytes(f);
        ByteBuffer.wrap(b).putInt(20, 7);
        Files.write(f, b);
        assertContains(problem(f), "unknown encoding 7");
        b = Files.readAllBytes(stored());
        ByteBuffer.wrap(b).putLong(28, 1000);
        Files.write(f, b);
        assertContains(problem(f), "payload length 1000");
    }

    /** A file with a correct checksum around a bad payload, as a buggy writer would make. */
    private Path crafted(int states, int actions, int encoding, int rows, ByteBuffer payload) throws IOException {
        byte[] p = Arrays.copyOf(payload.array(), payload.position());
        ByteBuffer h = ByteBuffer.allocate(QTableFile.HEADER_BYTES);
        h.put(QTableFile.MAGIC).putInt(1).putInt(states).putInt(actions).putInt(encoding).putInt(rows).putLong(p.length);
        CRC32 crc = new CRC32();
        crc.update(h.array(), 0, QTableFile.CHECKSUMMED_HEADER_BYTES);
        crc.update(p);
        h.putLong(crc.getValue());
        Path f = dir.resolve("crafted.q");
        byte[] all = Arrays.copyOf(h.array(), h.capacity() + p.length);
        System.arraycopy(p, 0, all, h.capacity(), p.length);
        Files.write(f, all);
        return f;
    }

    @Test
    void badSparseRowIndices() throws IOException {
        ByteBuffer p = ByteBuffer.allocate(64);
        p.putInt(3).putDouble(1).putInt(3).putDouble(2);
        assertContains(problem(crafted(5, 1, QTableFile.SPARSE, 2, p)), "not after the previous row's 3");
        p = ByteBuffer.allocate(64);
        p.putInt(5).putDouble(1);
        assertContains(problem(crafted(5, 1, QTableFile.SPARSE, 1, p)), "state index 5, outside [0, 5)");
    }

    @Test
    void nonFiniteValue() throws IOException {
        ByteBuffer p = ByteBuffer.allocate(64);
        p.putDouble(0).putDouble(Double.NaN);
        assertContains(problem(crafted(1, 2, QTableFile.DENSE, 1, p)), "Q(state 0, action 1) is NaN");
    }

    @Test
    void otherDimensionsAreRefusedAndTheTableKept() throws IOException {
        Path f = stored(); // 10 × 3
        QLearning q = new QLearning(10, 4, 1);
        q.setQ(9.0, 1, 1);
        QTableFileException e = assertThrows(QTableFileException.class, () -> q.recoverQ(f));
        assertContains(e.getMessage(), f.toString());
        assertContains(e.getProblem(), "holds 10 states × 3 actions, this learner has 10 × 4");
        assertEquals(9.0, q.getQ(1, 1));
    }
}

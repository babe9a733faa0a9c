package io.github.conaim.core.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Range, MemoryBudget, TextFiles, JsonMessages and Digests against hand-worked values. */
class InputChecksTest {

    @TempDir
    Path dir;

    @Test
    void aRangeSaysWhatIsValidInOneWay() {
        assertNull(Range.WHEEL_SPEED.problem(12));
        assertNull(Range.WHEEL_SPEED.problem(-12));
        assertEquals("must be in [-12, 12] rad/s, got 12.5", Range.WHEEL_SPEED.problem(12.5));
        assertEquals("must be a finite number in [-12, 12] rad/s, got NaN", Range.WHEEL_SPEED.problem(Double.NaN));
        assertEquals("must be in (0, 1000000], got 0", Range.LAMBDA.problem(0));
        assertEquals("must be in [-10000, 10000] m, got -1.0E308", Range.COORDINATE.problem(-1e308));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> Range.SUB_STEPS.require("s.json: $.world.subSteps", 2e9));
        assertEquals("s.json: $.world.subSteps: must be in [1, 1000], got 2000000000", e.getMessage());
    }

    @Test
    void theMemoryBudgetRefusesWhatWouldNotFit() {
        // 10^8 states × 3 actions × 8 bytes = 2.4e9 bytes = 2.2 GiB
        long bytes = MemoryBudget.times(100_000_000L, 3, 8);
        assertEquals(2_400_000_000L, bytes);
        assertEquals("2.2 GiB", MemoryBudget.size(bytes));
        MemoryBudget.require("fits", bytes, bytes);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> MemoryBudget.require("field 'tau' = 10", bytes, 1L << 30));
        assertTrue(e.getMessage().startsWith("field 'tau' = 10: needs about 2.2 GiB, more than the 1.0 GiB"),
                e.getMessage());
        assertEquals(Long.MAX_VALUE, MemoryBudget.times(Long.MAX_VALUE / 2, 3));
        assertEquals(Long.MAX_VALUE, MemoryBudget.times(5, -1));
        assertEquals("more than 8 EiB", MemoryBudget.size(Long.MAX_VALUE));
        assertEquals("512 B", MemoryBudget.size(512));
    }

    @Test
    void textThatIsNotUtf8IsNamedWithItsByte() throws Exception {
        byte[] b = {'{', '"', 'a', (byte) 0xff, '"', '}'};
        assertEquals(3, assertThrows(TextFiles.NotTextException.class, () -> TextFiles.decode(b)).offset());
        Path f = dir.resolve("x.json");
        Files.write(f, b);
        assertEquals("not UTF-8 text at byte 3",
                assertThrows(TextFiles.NotTextException.class, () -> TextFiles.readUtf8(f)).getMessage());
        assertEquals(3, TextFiles.firstNonText(f));
        Files.write(f, new byte[] {'a', 0, 'b'});
        assertEquals(1, TextFiles.firstNonText(f));
        Files.writeString(f, "héllo\n");
        assertEquals(-1, TextFiles.firstNonText(f));
        assertEquals("héllo\n", TextFiles.readUtf8(f));
    }

    @Test
    void jacksonNoiseIsStripped() {
        assertEquals("Unexpected end-of-input: expected close marker for Array",
                JsonMessages.clean("Unexpected end-of-input: expected close marker for Array (start marker at"
                        + " [Source: REDACTED (`StreamReadFeature.INCLUDE_SOURCE_IN_LOCATION` disabled); line: 1,"
                        + " column: 14])\n at [Source: REDACTED; line: 2, column: 1]"));
        assertEquals("", JsonMessages.clean(null));
    }

    @Test
    void digestsAreSha256Hex() throws Exception {
        // SHA-256("abc"), FIPS 180-2 appendix B.1
        String abc = "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad";
        assertEquals(abc, Digests.sha256("abc"));
        Path f = dir.resolve("abc");
        Files.write(f, "abc".getBytes(StandardCharsets.UTF_8));
        assertEquals(abc, Digests.sha256(f));
    }
}

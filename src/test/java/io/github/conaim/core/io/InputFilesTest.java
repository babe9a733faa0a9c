package io.github.conaim.core.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.channels.SeekableByteChannel;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class InputFilesTest {

    @TempDir
    Path dir;

    @Test
    void aFileWithinItsKindsLimitIsReadWhole() throws IOException {
        Path f = Files.writeString(dir.resolve("a.json"), "{\"x\": \"é\"}");
        assertEquals("{\"x\": \"é\"}", InputFiles.read(f, InputFiles.Kind.TEXT));
        try (InputStream in = InputFiles.open(f, InputFiles.Kind.LOG)) {
            assertEquals(Files.size(f), in.readAllBytes().length);
        }
    }

    @Test
    void foldersDevicesMissingAndOversizedFilesAreRefusedBeforeReading() throws IOException {
        assertEquals("is a folder, expected a scene", assertThrows(InputFiles.RefusedException.class,
                () -> InputFiles.read(dir, InputFiles.Kind.SCENE)).getMessage());
        if (Files.exists(Path.of("/dev/zero"))) {
            assertEquals("is not a regular file (a device, FIFO or socket), expected a sweep design",
                    assertThrows(InputFiles.RefusedException.class,
                            () -> InputFiles.read(Path.of("/dev/zero"), InputFiles.Kind.DESIGN)).getMessage());
        }
        assertThrows(NoSuchFileException.class, () -> InputFiles.read(dir.resolve("none"), InputFiles.Kind.TEXT));
        Path big = dir.resolve("big.csv");
        try (SeekableByteChannel ch = Files.newByteChannel(big, StandardOpenOption.CREATE_NEW, StandardOpenOption.WRITE,
                StandardOpenOption.SPARSE)) {
            ch.position((5L << 20) - 1);
            ch.write(ByteBuffer.wrap(new byte[] {'\n'}));
        }
        assertEquals("5.0 MiB, more than the 4.0 MiB a checkpoint file may have", assertThrows(
                InputFiles.RefusedException.class, () -> InputFiles.read(big, InputFiles.Kind.CHECKPOINT)).getMessage());
        assertTrue(InputFiles.readBytes(big, InputFiles.Kind.RESULTS).length == 5 << 20);
    }

    @Test
    void theJvmsOwnLimitNeverExceedsAnArraysSize() {
        for (InputFiles.Kind k : InputFiles.Kind.values()) {
            long l = InputFiles.wholeLimit(k);
            assertTrue(l > 0 && l <= k.limit() && l < Integer.MAX_VALUE, k + ": " + l);
        }
    }
}

package io.github.conaim.core.io;

import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.CharBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CoderResult;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * Reads text input files (scenes, configurations, logs) as strict UTF-8, so that a binary or
 * mis-encoded file is named with where it stops being text ({@code not UTF-8 text at byte N})
 * rather than the JDK's {@code Input length = 1}.
 */
public final class TextFiles {

    private TextFiles() {
    }

    /** A file that is not UTF-8 text. */
    public static final class NotTextException extends CharacterCodingException {
        private static final long serialVersionUID = 1L;
        private final long offset;

        NotTextException(long offset) {
            this.offset = offset;
        }

        /** @return the 0-based offset of the first byte that is not UTF-8 */
        public long offset() {
            return offset;
        }

        @Override
        public String getMessage() {
            return "not UTF-8 text at byte " + offset;
        }
    }

    /**
     * Reads a whole file as UTF-8, bounded as {@link InputFiles.Kind#TEXT}.
     *
     * @throws NotTextException at the first byte that is not UTF-8 (a NUL byte counts as binary)
     * @throws InputFiles.RefusedException when it is not a regular file, or too large
     * @throws IOException      as {@link Files#newByteChannel} does
     */
    public static String readUtf8(Path file) throws IOException {
        return InputFiles.read(file, InputFiles.Kind.TEXT);
    }

    /**
     * Decodes bytes as UTF-8.
     *
     * @throws NotTextException at the first byte that is not UTF-8 text
     */
    public static String decode(byte[] bytes) throws NotTextException {
        for (int i = 0; i < bytes.length; i++) {
            if (bytes[i] == 0) {
                throw new NotTextException(i);
            }
        }
        CharsetDecoder d = StandardCharsets.UTF_8.newDecoder().onMalformedInput(CodingErrorAction.REPORT)
                .onUnmappableCharacter(CodingErrorAction.REPORT);
        ByteBuffer in = ByteBuffer.wrap(bytes);
        CharBuffer out = CharBuffer.allocate(bytes.length + 1);
        CoderResult r = d.decode(in, out, true);
        if (r.isError()) {
            throw new NotTextException(in.position());
        }
        r = d.flush(out);
        if (r.isError()) {
            throw new NotTextException(in.position());
        }
        return out.flip().toString();
    }

    /**
     * Finds the first byte of a stream that is not UTF-8 text, for a message after a streaming
     * reader failed.
     *
     * @return its 0-based offset, or -1 when the whole stream is UTF-8
     */
    public static long firstNonText(Path file) throws IOException {
        CharsetDecoder d = StandardCharsets.UTF_8.newDecoder().onMalformedInput(CodingErrorAction.REPORT)
                .onUnmappableCharacter(CodingErrorAction.REPORT);
        try (InputStream s = Files.newInputStream(file)) {
            ByteBuffer in = ByteBuffer.allocate(1 << 16);
            CharBuffer out = CharBuffer.allocate(1 << 16);
            long consumed = 0;
            boolean eof = false;
            while (!eof) {
                int n = s.read(in.array(), in.position(), in.remaining());
                eof = n < 0;
                if (n > 0) {
                    in.position(in.position() + n);
                }
                in.flip();
                int start = in.position();
                CoderResult r = d.decode(in, out, eof);
                for (int i = start; i < in.position(); i++) {
                    if (in.get(i) == 0) {
                        return consumed + i;
                    }
                }
                if (r.isError()) {
                    return consumed + in.position();
                }
                consumed += in.position();
                in.compact();
                out.clear();
            }
            return -1;
        }
    }
}

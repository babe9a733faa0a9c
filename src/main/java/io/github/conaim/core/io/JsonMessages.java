package io.github.conaim.core.io;

import java.util.regex.Pattern;

/**
 * Cleans Jackson's error messages for people: drops the {@code (start marker at [Source: REDACTED
 * ...])} and {@code at [Source: ...; line: 1, column: 2]} parts (the caller names the file and line
 * itself) and keeps the message on one line.
 */
public final class JsonMessages {

    private static final Pattern START_MARKER = Pattern.compile("\\s*\\(start marker at \\[Source:[^\\]]*\\]\\)");
    private static final Pattern SOURCE = Pattern.compile("\\s*at \\[Source:[^\\]]*\\]");
    private static final Pattern REFERENCE_CHAIN = Pattern.compile("\\s*\\(through reference chain:[^)]*\\)");

    private JsonMessages() {
    }

    /** @return {@code message} without Jackson's source noise, on one line; "" for null */
    public static String clean(String message) {
        if (message == null) {
            return "";
        }
        String m = START_MARKER.matcher(message).replaceAll("");
        m = SOURCE.matcher(m).replaceAll("");
        m = REFERENCE_CHAIN.matcher(m).replaceAll("");
        return m.replaceAll("\\s*[\\r\\n]+\\s*", " ").strip();
    }
}

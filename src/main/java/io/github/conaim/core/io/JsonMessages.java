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
    private static final Pattern NON_NUMERIC = Pattern.compile("Non-standard token '([^']*)': enable `[^`]*` to allow");
    private static final Pattern DEPTH = Pattern.compile(
            "Document nesting depth \\((\\d+)\\) exceeds the maximum allowed \\((\\d+), from `[^`]*`\\)");
    private static final Pattern TRAILING = Pattern.compile("Trailing token \\(of type [A-Z_]+\\) found after value"
            + " \\(bound as `[^`]*`\\): not allowed as per `[^`]*`");
    private static final Pattern UNRECOGNISED = Pattern.compile("Unrecognized token '[^']*': was expecting \\(JSON String.*?'true' or 'false'\\)");

    private JsonMessages() {
    }

    /**
     * Describes a failed mapping of JSON onto a type for people: the field's path and what was
     * expected there, never the Java type's name.
     *
     * @return {@code field 'a.b[2]': expected a number}, or the cleaned message when it names no field
     */
    public static String describe(com.fasterxml.jackson.core.JsonProcessingException e) {
        if (e instanceof com.fasterxml.jackson.databind.JsonMappingException m && !m.getPath().isEmpty()) {
            StringBuilder path = new StringBuilder();
            for (com.fasterxml.jackson.databind.JsonMappingException.Reference r : m.getPath()) {
                if (r.getFieldName() != null) {
                    path.append(path.length() > 0 ? "." : "").append(r.getFieldName());
                } else {
                    path.append('[').append(r.getIndex()).append(']');
                }
            }
            Class<?> t = e instanceof com.fasterxml.jackson.databind.exc.MismatchedInputException mi
                    ? mi.getTargetType() : null;
            String what = e instanceof com.fasterxml.jackson.databind.exc.UnrecognizedPropertyException
                    ? "is not a known field" : "expected " + expected(t);
            return "field '" + path + "': " + what;
        }
        return TYPE.matcher(clean(e.getOriginalMessage())).replaceAll("a value of another type");
    }

    /**
     * @return {@code not valid JSON at line L, column C: what}: the one style of every JSON reader's
     *         syntax errors ({@link StrictJson#message})
     */
    public static String syntax(com.fasterxml.jackson.core.JsonProcessingException e) {
        return StrictJson.message(e);
    }

    private static final Pattern TYPE = Pattern.compile("`[^`]*`");

    private static String expected(Class<?> t) {
        if (t == null) {
            return "a value of another type";
        }
        if (Number.class.isAssignableFrom(t) || t == double.class || t == int.class || t == long.class
                || t == float.class || t == short.class) {
            return "a number";
        }
        if (t == boolean.class || t == Boolean.class) {
            return "true or false";
        }
        if (CharSequence.class.isAssignableFrom(t) || t.isEnum()) {
            return "a string";
        }
        if (java.util.Collection.class.isAssignableFrom(t) || t.isArray()) {
            return "an array";
        }
        return "an object";
    }

    /** @return {@code message} without Jackson's source noise, on one line; "" for null */
    public static String clean(String message) {
        if (message == null) {
            return "";
        }
        String m = START_MARKER.matcher(message).replaceAll("");
        m = SOURCE.matcher(m).replaceAll("");
        m = REFERENCE_CHAIN.matcher(m).replaceAll("");
        m = NON_NUMERIC.matcher(m).replaceAll("'$1' is not a JSON number (JSON has no NaN or infinity)");
        m = DEPTH.matcher(m).replaceAll("nesting depth over $2 levels");
        m = TRAILING.matcher(m).replaceAll("more content after the JSON value");
        // the token is not echoed: the file may not be JSON at all (or not one's own)
        m = UNRECOGNISED.matcher(m).replaceAll("a word that is not JSON (expected a string, a number, an array, an"
                + " object, true, false or null)");
        return m.replaceAll("\\s*[\\r\\n]+\\s*", " ").strip();
    }
}

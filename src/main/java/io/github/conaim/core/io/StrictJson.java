package io.github.conaim.core.io;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.StreamReadConstraints;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.util.Iterator;
import java.util.Map;

/**
 * The one strict way to read a JSON file at the edge: one value and nothing after it, no key twice,
 * nesting no deeper than {@value #MAX_DEPTH} levels, and every error in one line in one style,
 * {@code SOURCE: not valid JSON at line L, column C: what}, with Jackson's own wording about
 * non-numeric numbers and nesting limits put in words for people. {@link #requireNoNull} refuses
 * a {@code null} anywhere in a tree: a field is given a value or left out, never given null.
 */
public final class StrictJson {

    /** The deepest nesting an input file may have. */
    public static final int MAX_DEPTH = 64;

    private static final ObjectMapper READER = configure(new ObjectMapper(factory()));

    private StrictJson() {
    }

    /**
     * Makes a mapper read as strictly as {@link #parse} does: no key twice, nothing after the value.
     * Writing is unchanged.
     *
     * @return {@code m}, configured
     */
    public static ObjectMapper configure(ObjectMapper m) {
        return m.enable(JsonParser.Feature.STRICT_DUPLICATE_DETECTION)
                .enable(DeserializationFeature.FAIL_ON_TRAILING_TOKENS);
    }

    /** @return a JSON factory whose parsers refuse nesting deeper than {@value #MAX_DEPTH} levels */
    public static JsonFactory factory() {
        return JsonFactory.builder()
                .streamReadConstraints(StreamReadConstraints.builder().maxNestingDepth(MAX_DEPTH).build()).build();
    }

    /** @return a reader of the strict kind, for callers that map onto types themselves */
    public static ObjectMapper reader() {
        return READER;
    }

    /**
     * @param text   the JSON text
     * @param source what to call it in messages (usually the file)
     * @return its tree; null for an empty text
     * @throws IllegalArgumentException {@code SOURCE: not valid JSON at line L, column C: what}
     */
    public static JsonNode parse(String text, String source) {
        try {
            return READER.readTree(text);
        } catch (JsonProcessingException e) {
            throw new IllegalArgumentException(source + ": " + message(e));
        }
    }

    /**
     * @return {@code not valid JSON at line L, column C: what}, on one line, naming no Java type
     */
    public static String message(JsonProcessingException e) {
        String where = e.getLocation() == null || e.getLocation().getLineNr() < 0 ? ""
                : " at line " + e.getLocation().getLineNr() + ", column " + e.getLocation().getColumnNr();
        return "not valid JSON" + where + ": " + JsonMessages.clean(e.getOriginalMessage());
    }

    /**
     * Refuses a {@code null} anywhere in {@code root}.
     *
     * @param source what to call the text in messages
     * @throws IllegalArgumentException {@code SOURCE: field 'a.b[2]' is null: give it a value or leave it out}
     */
    public static void requireNoNull(JsonNode root, String source) {
        String at = firstNull(root, "");
        if (at != null) {
            throw new IllegalArgumentException(source + ": " + (at.isEmpty() ? "the file holds null"
                    : "field '" + at + "' is null: give it a value or leave it out"));
        }
    }

    private static String firstNull(JsonNode n, String path) {
        if (n == null) {
            return null;
        }
        if (n.isNull()) {
            return path;
        }
        if (n.isObject()) {
            for (Iterator<Map.Entry<String, JsonNode>> it = n.fields(); it.hasNext();) {
                Map.Entry<String, JsonNode> e = it.next();
                String p = firstNull(e.getValue(), path.isEmpty() ? e.getKey() : path + "." + e.getKey());
                if (p != null) {
                    return p;
                }
            }
        } else if (n.isArray()) {
            for (int i = 0; i < n.size(); i++) {
                String p = firstNull(n.get(i), path + "[" + i + "]");
                if (p != null) {
                    return p;
                }
            }
        }
        return null;
    }
}

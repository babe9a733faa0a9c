package io.github.conaim.experiment;

import static io.github.conaim.experiment.ExperimentConfigChecks.bad;

import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonMappingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.cfg.CoercionAction;
import com.fasterxml.jackson.databind.cfg.CoercionInputShape;
import com.fasterxml.jackson.databind.exc.MismatchedInputException;
import com.fasterxml.jackson.databind.exc.UnrecognizedPropertyException;
import com.fasterxml.jackson.databind.type.LogicalType;
import io.github.conaim.core.io.JsonMessages;
import io.github.conaim.core.io.TextFiles;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.stream.Collectors;

/**
 * {@link ExperimentConfig}'s JSON edge: the strict mapper that reads and writes it, and the
 * reading of a file or a text into a builder, each error naming the source, the field and the
 * value.
 */
final class ExperimentConfigJson {

    private ExperimentConfigJson() {
    }

    static final ObjectMapper JSON = strict(new ObjectMapper()
            .enable(JsonParser.Feature.STRICT_DUPLICATE_DETECTION)
            .enable(DeserializationFeature.FAIL_ON_UNKNOWN_PROPERTIES)
            .enable(DeserializationFeature.FAIL_ON_NULL_FOR_PRIMITIVES)
            .enable(DeserializationFeature.FAIL_ON_NUMBERS_FOR_ENUMS)
            .disable(DeserializationFeature.ACCEPT_FLOAT_AS_INT)
            .enable(SerializationFeature.INDENT_OUTPUT));

    /**
     * Numbers must be JSON numbers and booleans JSON booleans: Jackson would otherwise read "0.9" as
     * 0.9, 2.5 episodes as 2 and 1 as true.
     */
    private static ObjectMapper strict(ObjectMapper m) {
        for (LogicalType t : new LogicalType[] {LogicalType.Integer, LogicalType.Float, LogicalType.Boolean}) {
            m.coercionConfigFor(t).setCoercion(CoercionInputShape.String, CoercionAction.Fail)
                    .setCoercion(CoercionInputShape.Boolean, CoercionAction.Fail)
                    .setCoercion(CoercionInputShape.EmptyString, CoercionAction.Fail);
        }
        m.coercionConfigFor(LogicalType.Boolean).setCoercion(CoercionInputShape.Integer, CoercionAction.Fail);
        return m;
    }

    /** @return the file's text, strictly UTF-8; @throws IllegalArgumentException naming the file */
    static String read(Path file) {
        if (Files.isDirectory(file)) {
            throw new IllegalArgumentException(file + ": is a directory, expected a JSON file of parameters");
        }
        try {
            return TextFiles.readUtf8(file);
        } catch (NoSuchFileException e) {
            throw new IllegalArgumentException(file + ": no such file");
        } catch (TextFiles.NotTextException e) {
            throw new IllegalArgumentException(file + ": " + e.getMessage());
        } catch (IOException e) {
            throw new IllegalArgumentException(file + ": cannot read: " + e.getMessage());
        }
    }

    /** @see ExperimentConfig#parse(String, String) */
    static ExperimentConfig parse(String text, String source) {
        JsonNode tree;
        try {
            tree = JSON.readTree(text);
        } catch (JsonProcessingException e) {
            String where = e.getLocation() == null ? "" : " at line " + e.getLocation().getLineNr()
                    + ", column " + e.getLocation().getColumnNr();
            throw new IllegalArgumentException(source + ": not valid JSON" + where + ": "
                    + JsonMessages.clean(e.getOriginalMessage()));
        }
        if (tree == null || tree.isMissingNode() || tree.isNull()) {
            throw new IllegalArgumentException(source + ": empty configuration");
        }
        if (!tree.isObject()) {
            throw new IllegalArgumentException(source + ": expected a JSON object of parameters, e.g. "
                    + "{\"episodes\": 100}, got " + tree.getNodeType().name().toLowerCase(Locale.ROOT));
        }
        ExperimentConfig.Builder b;
        try {
            b = JSON.treeToValue(tree, ExperimentConfig.Builder.class);
        } catch (UnrecognizedPropertyException e) {
            throw new IllegalArgumentException(source + ": unknown field '" + e.getPropertyName()
                    + "'; known fields: " + e.getKnownPropertyIds().stream().map(Object::toString)
                    .sorted().collect(Collectors.joining(", ")));
        } catch (MismatchedInputException e) { // also InvalidFormatException: 2.5 episodes, "0.9" for a number
            String field = path(e);
            JsonNode value = valueAt(tree, e);
            Class<?> type = e.getTargetType();
            if (enumType(type) != null) {
                throw bad(source, field, value, "must be " + alternatives(enumType(type).getEnumConstants()));
            }
            boolean element = !e.getPath().isEmpty() && e.getPath().get(e.getPath().size() - 1).getFieldName() == null;
            String what = type != null && type.isArray() && !element ? "an array of numbers"
                    : expected(type != null && type.isArray() ? type.getComponentType() : type);
            throw new IllegalArgumentException(source + ": field '" + field + "': expected " + what + ", got " + value);
        } catch (JsonProcessingException e) { // e.g. a number out of the int range
            String field = e.getProcessor() instanceof JsonParser p ? p.getParsingContext().getCurrentName() : null;
            throw new IllegalArgumentException(source + ": field '" + field + "': expected an integer, got "
                    + (field == null ? "a value out of range" : tree.path(field)) + " ("
                    + JsonMessages.clean(e.getOriginalMessage()) + ")");
        }
        return b.build(source);
    }

    private static String expected(Class<?> type) {
        if (type == int.class || type == Integer.class || type == long.class || type == Long.class) {
            return "an integer";
        }
        if (type == double.class || type == Double.class || type == float.class || type == Float.class) {
            return "a number";
        }
        if (type == boolean.class || type == Boolean.class) {
            return "true or false";
        }
        return type == String.class ? "a string" : type == null ? "another value" : type.getSimpleName();
    }

    /** @return the enum {@code type} is (or whose constant's body it is), null if none */
    private static Class<?> enumType(Class<?> type) {
        if (type == null) {
            return null;
        }
        if (type.isEnum()) {
            return type;
        }
        return type.getSuperclass() != null && type.getSuperclass().isEnum() ? type.getSuperclass() : null;
    }

    /** @return {@code "A, B or C"} */
    static String alternatives(Object[] values) {
        List<String> names = Arrays.stream(values).map(v -> ((Enum<?>) v).name()).toList();
        return names.size() == 1 ? names.get(0)
                : String.join(", ", names.subList(0, names.size() - 1)) + " or " + names.get(names.size() - 1);
    }

    /** @return e.g. {@code forwardWheels[1]} */
    private static String path(MismatchedInputException e) {
        StringBuilder sb = new StringBuilder();
        for (JsonMappingException.Reference r : e.getPath()) {
            if (r.getFieldName() != null) {
                sb.append(sb.length() == 0 ? "" : ".").append(r.getFieldName());
            } else {
                sb.append('[').append(r.getIndex()).append(']');
            }
        }
        return sb.toString();
    }

    /** @return the JSON value the error's path points at, as written (a missing node prints as "") */
    private static JsonNode valueAt(JsonNode tree, MismatchedInputException e) {
        JsonNode n = tree;
        for (JsonMappingException.Reference r : e.getPath()) {
            n = r.getFieldName() != null ? n.path(r.getFieldName()) : n.path(r.getIndex());
        }
        return n;
    }
}

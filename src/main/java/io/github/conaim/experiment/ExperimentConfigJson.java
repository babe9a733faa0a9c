package io.github.conaim.experiment;

import static io.github.conaim.experiment.ExperimentConfigChecks.bad;

import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.cfg.CoercionAction;
import com.fasterxml.jackson.databind.cfg.CoercionInputShape;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.BooleanNode;
import com.fasterxml.jackson.databind.node.DoubleNode;
import com.fasterxml.jackson.databind.node.IntNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import com.fasterxml.jackson.databind.node.TextNode;
import com.fasterxml.jackson.databind.type.LogicalType;
import io.github.conaim.core.io.JsonMessages;
import io.github.conaim.core.io.TextFiles;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.stream.Collectors;

/**
 * {@link ExperimentConfig}'s JSON edge: the strict mapper that reads and writes it, and the
 * reading of a file or a text into a builder field by field ({@link ConfigField}), each error
 * naming the source, the field and the value.
 */
final class ExperimentConfigJson {

    private ExperimentConfigJson() {
    }

    static final ObjectMapper JSON = strict(io.github.conaim.core.io.StrictJson.configure(new ObjectMapper(
            io.github.conaim.core.io.StrictJson.factory()))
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
        } catch (TextFiles.NotTextException | io.github.conaim.core.io.InputFiles.RefusedException e) {
            throw new IllegalArgumentException(file + ": " + e.getMessage());
        } catch (IOException e) {
            throw new IllegalArgumentException(file + ": cannot read: " + e.getMessage());
        }
    }

    /** @see ExperimentConfig#load(Path, ExperimentConfig) */
    static ExperimentConfig load(Path file, ExperimentConfig base) {
        JsonNode mine = tree(ExperimentConfig.load(file)); // checks the file on its own first
        JsonNode tree;
        try {
            tree = JSON.readTree(read(file));
        } catch (IOException e) {
            throw new IllegalArgumentException(file + ": cannot read: " + JsonMessages.clean(e.getMessage()));
        }
        Map<String, Object> fields = new LinkedHashMap<>();
        for (Iterator<String> it = tree.fieldNames(); it.hasNext();) {
            String f = it.next();
            fields.put(f, mine.get(f));
        }
        return base.with(fields, file.toString());
    }

    /** @see ExperimentConfig#parse(String, String) */
    static ExperimentConfig parse(String text, String source) {
        JsonNode tree;
        try {
            tree = JSON.readTree(text);
        } catch (JsonProcessingException e) {
            throw new IllegalArgumentException(source + ": " + io.github.conaim.core.io.StrictJson.message(e));
        }
        if (tree == null || tree.isMissingNode() || tree.isNull()) {
            throw new IllegalArgumentException(source + ": empty configuration");
        }
        if (!tree.isObject()) {
            throw new IllegalArgumentException(source + ": expected a JSON object of parameters, e.g. "
                    + "{\"episodes\": 100}, got " + tree.getNodeType().name().toLowerCase(Locale.ROOT));
        }
        io.github.conaim.core.io.StrictJson.requireNoNull(tree, source);
        ExperimentConfig.Builder b = ExperimentConfig.builder();
        for (Iterator<Map.Entry<String, JsonNode>> it = tree.fields(); it.hasNext();) {
            Map.Entry<String, JsonNode> e = it.next();
            ConfigField<?> f = ConfigField.named(e.getKey());
            if (f == null) {
                throw new IllegalArgumentException(source + ": unknown field '" + e.getKey() + "'; known fields: "
                        + ConfigField.ALL.stream().map(ConfigField::name).sorted().collect(Collectors.joining(", ")));
            }
            put(b, f, e.getValue(), source);
        }
        return b.build(source);
    }

    private static <T> void put(ExperimentConfig.Builder b, ConfigField<T> f, JsonNode n, String source) {
        b.set(f, f.type().cast(value(f, n, source)));
    }

    /**
     * @return the field's value as JSON holds it: an integer, a number, a boolean, an enum constant by
     *         its name, an array of numbers; null for a JSON null of an enum or an array, which the
     *         field's check then refuses
     * @throws IllegalArgumentException naming the source, the field and the value, for a value of the wrong type
     */
    private static Object value(ConfigField<?> f, JsonNode n, String source) {
        Class<?> type = f.type();
        String field = f.name();
        if (type == Integer.class) {
            if (n.isIntegralNumber() && n.canConvertToInt()) {
                return n.intValue();
            }
            throw expected(source, field, "an integer", n, n.isIntegralNumber() ? " (Numeric value (" + n
                    + ") out of range of int (" + Integer.MIN_VALUE + " - " + Integer.MAX_VALUE + "))" : "");
        }
        if (type == Double.class) {
            if (n.isNumber()) {
                return n.doubleValue();
            }
            throw expected(source, field, "a number", n, "");
        }
        if (type == Boolean.class) {
            if (n.isBoolean()) {
                return n.booleanValue();
            }
            throw expected(source, field, "true or false", n, "");
        }
        if (n.isNull()) {
            return null;
        }
        if (type == double[].class) {
            if (!n.isArray()) {
                throw expected(source, field, "an array of numbers", n, "");
            }
            double[] v = new double[n.size()];
            for (int i = 0; i < v.length; i++) {
                if (!n.get(i).isNumber()) {
                    throw expected(source, field + "[" + i + "]", "a number", n.get(i), "");
                }
                v[i] = n.get(i).doubleValue();
            }
            return v;
        }
        for (Object c : f.constants()) {
            if (n.isTextual() && ((Enum<?>) c).name().equals(n.textValue())) {
                return c;
            }
        }
        throw new IllegalArgumentException(source + ": " + bad(field, n, "must be " + alternatives(f.constants())));
    }

    private static IllegalArgumentException expected(String source, String field, String what, JsonNode n,
            String more) {
        return new IllegalArgumentException(source + ": field '" + field + "': expected " + what + ", got " + n + more);
    }

    /** @return a field's value as {@code config.json} writes it */
    static JsonNode node(Object v) {
        if (v instanceof double[] pair) {
            ArrayNode a = JSON.createArrayNode();
            for (double d : pair) {
                a.add(d);
            }
            return a;
        }
        if (v instanceof Integer i) {
            return IntNode.valueOf(i);
        }
        if (v instanceof Double d) {
            return DoubleNode.valueOf(d);
        }
        if (v instanceof Boolean b) {
            return BooleanNode.valueOf(b);
        }
        return TextNode.valueOf(((Enum<?>) v).name());
    }

    /** @return every field of {@code c}, in {@link ConfigField#ALL}'s order */
    static ObjectNode tree(ExperimentConfig c) {
        ObjectNode o = JSON.createObjectNode();
        for (ConfigField<?> f : ConfigField.ALL) {
            o.set(f.name(), node(f.get(c)));
        }
        return o;
    }

    /** @return {@code "A, B or C"} */
    static String alternatives(Object[] values) {
        List<String> names = Arrays.stream(values).map(v -> ((Enum<?>) v).name()).toList();
        return names.size() == 1 ? names.get(0)
                : String.join(", ", names.subList(0, names.size() - 1)) + " or " + names.get(names.size() - 1);
    }
}

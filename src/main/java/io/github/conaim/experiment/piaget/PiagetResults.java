package io.github.conaim.experiment.piaget;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.cfg.CoercionAction;
import com.fasterxml.jackson.databind.cfg.CoercionInputShape;
import com.fasterxml.jackson.databind.type.LogicalType;
import io.github.conaim.core.io.AtomicFiles;
import io.github.conaim.core.io.JsonMessages;
import io.github.conaim.core.io.TextFiles;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.stream.Stream;

/**
 * Stores Piagetian runs as JSON, one file per (experiment, condition, seed):
 * {@code DIR/<EXPERIMENT>/<condition>-seed-<n>.json}, written atomically.
 */
public final class PiagetResults {

    /**
     * An undefined measure (no test episode saw the source) is NaN: written as the bare token
     * {@code NaN} and read back as one, while a string such as {@code "NaN"} or {@code "0.5"} in
     * a number's place is refused.
     */
    private static final ObjectMapper JSON = strict(new ObjectMapper(com.fasterxml.jackson.core.JsonFactory.builder()
            .disable(com.fasterxml.jackson.core.json.JsonWriteFeature.WRITE_NAN_AS_STRINGS)
            .enable(com.fasterxml.jackson.core.json.JsonReadFeature.ALLOW_NON_NUMERIC_NUMBERS).build())
            .enable(SerializationFeature.INDENT_OUTPUT)
            .enable(DeserializationFeature.FAIL_ON_UNKNOWN_PROPERTIES)
            .enable(DeserializationFeature.FAIL_ON_NULL_FOR_PRIMITIVES)
            .enable(DeserializationFeature.FAIL_ON_NULL_CREATOR_PROPERTIES)
            .enable(DeserializationFeature.FAIL_ON_MISSING_CREATOR_PROPERTIES)
            .enable(com.fasterxml.jackson.core.JsonParser.Feature.STRICT_DUPLICATE_DETECTION)
            .disable(DeserializationFeature.ACCEPT_FLOAT_AS_INT));

    /** Numbers must be JSON numbers: "NaN" or "0.5" strings are not read as numbers. */
    private static ObjectMapper strict(ObjectMapper m) {
        for (LogicalType t : new LogicalType[] {LogicalType.Integer, LogicalType.Float}) {
            m.coercionConfigFor(t).setCoercion(CoercionInputShape.String, CoercionAction.Fail)
                    .setCoercion(CoercionInputShape.Boolean, CoercionAction.Fail)
                    .setCoercion(CoercionInputShape.EmptyString, CoercionAction.Fail);
        }
        return m;
    }

    private PiagetResults() {
    }

    /** @return where a run's result goes */
    public static Path file(Path dir, PiagetExperiment e, String condition, long seed) {
        return dir.resolve(e.name()).resolve(condition + "-seed-" + seed + ".json");
    }

    /** Writes a run's result atomically. */
    public static Path write(Path dir, PiagetRun.Output o) {
        Path f = file(dir, o.experiment(), o.condition(), o.seed());
        try {
            Files.createDirectories(f.getParent());
            AtomicFiles.writeString(f, JSON.writeValueAsString(o));
        } catch (IOException e) {
            throw new java.io.UncheckedIOException("cannot write " + f + ": " + e.getMessage(), e);
        }
        return f;
    }

    /** Only {@code experiment} and {@code condition} are strings: a number written as one ("NaN", "0.5") is refused. */
    private static void numbersAreNumbers(Path f, com.fasterxml.jackson.databind.JsonNode n, String path) {
        if (n == null) {
            return;
        }
        if (n.isTextual() && !path.equals("experiment") && !path.equals("condition")) {
            throw new IllegalArgumentException(f + ": field '" + path + "' must be a number, got " + n
                    + " (a string)");
        }
        if (n.isObject()) {
            for (java.util.Iterator<String> it = n.fieldNames(); it.hasNext();) {
                String k = it.next();
                numbersAreNumbers(f, n.get(k), path.isEmpty() ? k : path + "." + k);
            }
        } else if (n.isArray()) {
            for (int i = 0; i < n.size(); i++) {
                numbersAreNumbers(f, n.get(i), path + "[" + i + "]");
            }
        }
    }

    /** A stored run must name a known experiment and condition, a seed, and finite (or undefined) measures. */
    private static void check(Path f, PiagetRun.Output o) {
        if (o == null || o.experiment() == null) {
            throw new IllegalArgumentException(f + ": field 'experiment' missing or null");
        }
        List<String> ids = o.experiment().conditions().stream().map(PiagetExperiment.Condition::id).toList();
        if (o.condition() == null || !ids.contains(o.condition())) {
            throw new IllegalArgumentException(f + ": field 'condition' is " + (o.condition() == null ? "null"
                    : "\"" + o.condition() + "\"") + ", not a condition of " + o.experiment() + " (" + String.join(", ", ids)
                    + ")");
        }
        if (o.seed() < 0 || o.params() == null) {
            throw new IllegalArgumentException(f + ": field '" + (o.params() == null ? "params" : "seed")
                    + "' is missing or invalid");
        }
        if (o.cycles() < 0) {
            throw new IllegalArgumentException(f + ": field 'cycles' must not be negative, got " + o.cycles());
        }
        finite(f, "random", o.random());
        finite(f, "learned", o.learned());
        finite(f, "reflex", o.reflex());
        for (String name : List.of("randomTest", "learnedTest", "train")) {
            List<Double> v = name.equals("randomTest") ? o.randomTest() : name.equals("learnedTest") ? o.learnedTest()
                    : o.train();
            if (v == null) {
                throw new IllegalArgumentException(f + ": field '" + name + "' missing or null");
            }
            for (int i = 0; i < v.size(); i++) {
                if (v.get(i) == null) {
                    throw new IllegalArgumentException(f + ": field '" + name + "[" + i + "]' is null");
                }
                finite(f, name + "[" + i + "]", v.get(i));
            }
        }
        Path expected = file(f.getParent().getParent(), o.experiment(), o.condition(), o.seed());
        if (!expected.getFileName().equals(f.getFileName()) || !f.getParent().getFileName().toString()
                .equals(o.experiment().name())) {
            throw new IllegalArgumentException(f + ": describes " + o.experiment() + "/" + o.condition() + "-seed-"
                    + o.seed() + ".json, but the file is named otherwise");
        }
    }

    /** A measure is a finite number, or NaN for undefined (as written); never infinite. */
    private static void finite(Path f, String field, double v) {
        if (Double.isInfinite(v)) {
            throw new IllegalArgumentException(f + ": field '" + field + "' must be a finite number (or NaN for"
                    + " undefined), got " + v);
        }
    }

    /**
     * Reads every stored run under {@code dir}.
     *
     * @throws IllegalArgumentException naming the file that is not a stored run
     */
    public static List<PiagetRun.Output> readAll(Path dir) {
        if (!Files.isDirectory(dir)) {
            throw new IllegalArgumentException(dir + ": no such results folder (run scripts/conaim piaget run first)");
        }
        List<PiagetRun.Output> out = new ArrayList<>();
        try (Stream<Path> s = Files.walk(dir)) {
            for (Path f : (Iterable<Path>) s.filter(p -> p.toString().endsWith(".json")).sorted()::iterator) {
                PiagetRun.Output o;
                try {
                    com.fasterxml.jackson.databind.JsonNode tree = JSON.readTree(io.github.conaim.core.io.InputFiles.read(f,
                            io.github.conaim.core.io.InputFiles.Kind.PIAGET));
                    numbersAreNumbers(f, tree, "");
                    o = JSON.treeToValue(tree, PiagetRun.Output.class);
                } catch (TextFiles.NotTextException | io.github.conaim.core.io.InputFiles.RefusedException e) {
                    throw new IllegalArgumentException(f + ": " + e.getMessage());
                } catch (JsonProcessingException e) {
                    throw new IllegalArgumentException(f + ": not a Piagetian run result: "
                            + JsonMessages.describe(e));
                } catch (IllegalArgumentException e) { // a record's own check (the parameters')
                    if (e.getMessage() != null && e.getMessage().startsWith(f + ": ")) {
                        throw e;
                    }
                    throw new IllegalArgumentException(f + ": not a Piagetian run result: "
                            + JsonMessages.clean(e.getMessage()));
                }
                check(f, o);
                out.add(o);
            }
        } catch (IOException e) {
            throw new java.io.UncheckedIOException("cannot read " + dir + ": " + e.getMessage(), e);
        }
        out.sort(Comparator.comparing((PiagetRun.Output o) -> o.experiment()).thenComparing(o -> o.condition())
                .thenComparingLong(PiagetRun.Output::seed));
        return out;
    }
}

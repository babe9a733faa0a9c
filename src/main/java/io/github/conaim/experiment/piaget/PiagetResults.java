package io.github.conaim.experiment.piaget;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import io.github.conaim.core.io.AtomicFiles;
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

    private static final ObjectMapper JSON = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT)
            .enable(DeserializationFeature.FAIL_ON_UNKNOWN_PROPERTIES);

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
                try {
                    out.add(JSON.readValue(f.toFile(), PiagetRun.Output.class));
                } catch (JsonProcessingException e) {
                    throw new IllegalArgumentException(f + ": not a Piagetian run result: " + e.getOriginalMessage());
                }
            }
        } catch (IOException e) {
            throw new java.io.UncheckedIOException("cannot read " + dir + ": " + e.getMessage(), e);
        }
        out.sort(Comparator.comparing((PiagetRun.Output o) -> o.experiment()).thenComparing(o -> o.condition())
                .thenComparingLong(PiagetRun.Output::seed));
        return out;
    }
}

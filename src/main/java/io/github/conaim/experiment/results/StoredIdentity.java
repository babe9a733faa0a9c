package io.github.conaim.experiment.results;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import io.github.conaim.core.io.InputFiles;
import io.github.conaim.core.io.JsonMessages;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.run.SceneDigest;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;

/**
 * What made a stored run: the configuration and seed its {@code summary.json} names, and the
 * parameters of its {@code config.json}. A complete run counts as a job's only when all three are
 * the job's: "complete" means complete with these parameters.
 */
public final class StoredIdentity {

    private static final ObjectMapper JSON = new ObjectMapper();

    private StoredIdentity() {
    }

    /**
     * @return whether {@code dir} holds a complete run of {@code configuration}, {@code seed} and
     *         {@code params}; false when it holds none
     * @throws IllegalArgumentException in one line naming the folder and the first field that
     *                                  differs, when it holds a complete run made otherwise
     */
    public static boolean isCompleteWith(Path dir, Configuration configuration, long seed, ExperimentConfig params) {
        if (!ResultsStore.isComplete(dir)) {
            return false;
        }
        requireSame(dir, configuration, seed, params);
        return true;
    }

    /**
     * Checks the complete run in {@code dir} was made by {@code configuration}, {@code seed} and
     * {@code params}.
     *
     * @throws IllegalArgumentException in one line naming the folder and the first field that differs
     */
    public static void requireSame(Path dir, Configuration configuration, long seed, ExperimentConfig params) {
        requireSame(dir, configuration, seed, params, null);
    }

    /**
     * {@link #isCompleteWith(Path, Configuration, long, ExperimentConfig)}, and made on {@code scene}
     * when the folder records its scene ({@link RunIdentity}; one of an earlier version does not).
     *
     * @param scene the scene the job simulates, or null not to compare scenes
     * @throws IllegalArgumentException in one line naming the file and the first field that differs
     */
    public static boolean isCompleteWith(Path dir, Configuration configuration, long seed, ExperimentConfig params,
            io.github.conaim.sim.scene.Scene scene) {
        if (!ResultsStore.isComplete(dir)) {
            return false;
        }
        requireSame(dir, configuration, seed, params, scene);
        return true;
    }

    /**
     * {@link #requireSame(Path, Configuration, long, ExperimentConfig)}, and made on {@code scene}
     * when the folder records its scene ({@link RunIdentity}).
     *
     * @param scene the scene the job simulates, or null not to compare scenes
     * @throws IllegalArgumentException in one line naming the file and the first field that differs
     */
    public static void requireSame(Path dir, Configuration configuration, long seed, ExperimentConfig params,
            io.github.conaim.sim.scene.Scene scene) {
        Path summary = dir.resolve(ResultsStore.SUMMARY);
        JsonNode s;
        try {
            s = JSON.readTree(InputFiles.read(summary, InputFiles.Kind.RESULTS));
        } catch (IOException e) {
            throw new IllegalArgumentException(summary + ": cannot read: " + JsonMessages.clean(e.getMessage()));
        }
        if (s == null || !s.isObject()) {
            throw new IllegalArgumentException(summary + ": expected a JSON object");
        }
        JsonNode slug = s.get("slug");
        if (slug == null || !slug.asText().equals(configuration.slug())) {
            throw new IllegalArgumentException(dir + ": holds a complete run of another configuration (field 'slug' of "
                    + ResultsStore.SUMMARY + ": stored " + slug + ", now \"" + configuration.slug() + "\"); use another"
                    + " output folder, or remove this one to run again");
        }
        JsonNode storedSeed = s.get("seed");
        if (storedSeed == null || !storedSeed.isIntegralNumber() || storedSeed.asLong() != seed) {
            throw new IllegalArgumentException(dir + ": holds a complete run of another seed (field 'seed' of "
                    + ResultsStore.SUMMARY + ": stored " + storedSeed + ", now " + seed + "); use another output"
                    + " folder, or remove this one to run again");
        }
        StoredDefinition.requireSameDefinition(dir, configuration.experiment());
        ExperimentConfig there = ExperimentConfig.load(dir.resolve(ResultsStore.CONFIG));
        List<String> diff = there.differences(params);
        if (!diff.isEmpty()) {
            throw new IllegalArgumentException(dir + ": holds a complete run made with other parameters (stored vs now: "
                    + String.join("; ", diff) + "); use another output folder, or remove this one to run again");
        }
        if (scene != null) {
            RunIdentity.requireScene(dir, scene.name(), SceneDigest.of(scene));
        }
    }
}

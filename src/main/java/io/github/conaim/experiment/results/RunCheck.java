package io.github.conaim.experiment.results;

import com.fasterxml.jackson.databind.JsonNode;
import io.github.conaim.core.io.InputFiles;
import io.github.conaim.core.io.StrictJson;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.ExperimentJson;
import io.github.conaim.experiment.run.Checkpoint;
import io.github.conaim.experiment.run.SceneDigest;
import io.github.conaim.sim.scene.Scene;
import java.io.IOException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.util.Iterator;
import java.util.List;
import java.util.Objects;
import java.util.Optional;

/**
 * The one check of a stored run's identity, which {@code run} (complete or resumed),
 * {@code reproduce}, {@code sweep}, {@code sweep --report} and {@code report} all make: that a
 * folder holds a run of the configuration, seed, parameters and scene it is taken for.
 *
 * <p>A complete run ({@link #requireComplete}) is checked in this order, and the first problem is
 * refused in one line naming the file and the field:
 * <ol>
 * <li>{@value ResultsStore#SUMMARY}: its {@code slug} and {@code seed};</li>
 * <li>{@value ResultsStore#EXPERIMENT}: an experiment of one's own has it, a regular file whose
 *     definition, parsed, is the expected one (the layout of the text does not matter); a run of the
 *     thesis's experiments has none;</li>
 * <li>{@value ResultsStore#CONFIG}: the expected parameters, when the caller has them;</li>
 * <li>{@value RunIdentity#FILE}: a regular file naming the configuration, seed, scene (by name and
 *     digest) and, for an experiment of one's own, the definition's digest;</li>
 * <li>the run's final checkpoint, when the folder keeps one: its own identity and digests
 *     ({@link Checkpoint#read(Path, Checkpoint.Identity)}), its training parameters against
 *     {@value ResultsStore#CONFIG}'s, and its metrics against {@value ResultsStore#TRAIN}.</li>
 * </ol>
 * The only folders without {@value RunIdentity#FILE} that pass are those made before run folders
 * recorded their identity: they show no sign of a later build (no {@value ResultsStore#EXPERIMENT},
 * no checkpoint that records its run), and the check names them as such ({@link Outcome#legacy}).
 * A folder of a later build whose {@value RunIdentity#FILE} is missing is refused.
 */
public final class RunCheck {

    /** The folder of a run's checkpoints, inside its folder. */
    static final String CHECKPOINT_DIR = "checkpoint";
    private static final String ADVICE = "; use another output folder, or remove this one to run again";

    private RunCheck() {
    }

    /**
     * What a folder must hold a run of.
     *
     * @param configuration the configuration
     * @param seed          the seed
     * @param params        the parameters, or null not to compare them (a report, which takes them from the folder)
     * @param sceneObject   the scene its configuration simulates
     * @param sceneDigest   that scene's {@link SceneDigest}
     */
    public record Expected(Configuration configuration, long seed, ExperimentConfig params, Scene sceneObject,
            String sceneDigest) {

        /** Checks the configuration and the scene are there. */
        public Expected {
            Objects.requireNonNull(configuration, "configuration");
            Objects.requireNonNull(sceneObject, "scene");
            Objects.requireNonNull(sceneDigest, "sceneDigest");
        }

        /** @return what a run of {@code configuration} with {@code seed} and {@code params} on {@code scene} holds */
        public static Expected of(Configuration configuration, long seed, ExperimentConfig params, Scene scene) {
            return new Expected(configuration, seed, params, scene, SceneDigest.of(scene));
        }

        /** @return the scene's name */
        public String scene() {
            return sceneObject.name();
        }
    }

    /**
     * What the check found.
     *
     * @param dir    the folder
     * @param legacy empty when every file was checked; else why some could not be: the folder was made
     *               before run folders recorded their identity
     */
    public record Outcome(Path dir, Optional<String> legacy) {
    }

    /**
     * Checks that {@code dir} holds a complete run of {@code expected}.
     *
     * @return the outcome, naming a folder made before identities
     * @throws IllegalArgumentException in one line naming the file and the field
     */
    public static Outcome requireComplete(Path dir, Expected expected) {
        return requireComplete(dir, expected, null);
    }

    /**
     * {@link #requireComplete(Path, Expected)} for a run tested from a training kept elsewhere (a
     * sweep's): the training's checkpoint folder also tells whether the build that made the run
     * wrote identities.
     *
     * @param trainedFrom the checkpoint folder of the training the run was tested from, or null
     */
    public static Outcome requireComplete(Path dir, Expected expected, Path trainedFrom) {
        Configuration c = expected.configuration();
        Path summary = dir.resolve(ResultsStore.SUMMARY);
        JsonNode s = json(summary);
        JsonNode slug = s.get("slug");
        if (slug == null || !slug.isTextual() || !slug.asText().equals(c.slug())) {
            throw new IllegalArgumentException(dir + ": holds a complete run of another configuration (field 'slug' of "
                    + ResultsStore.SUMMARY + ": stored " + slug + ", now \"" + c.slug() + "\")" + ADVICE);
        }
        JsonNode seed = s.get("seed");
        if (seed == null || !seed.isIntegralNumber() || seed.asLong() != expected.seed()) {
            throw new IllegalArgumentException(dir + ": holds a complete run of another seed (field 'seed' of "
                    + ResultsStore.SUMMARY + ": stored " + seed + ", now " + expected.seed() + ")" + ADVICE);
        }
        requireDefinition(dir, c.experiment());
        SummaryJson.Summary read = SummaryJson.read(summary); // every field of the summary, by type and range
        ExperimentConfig stored = ExperimentConfig.load(dir.resolve(ResultsStore.CONFIG));
        if (stored.episodes() != read.episodes() || stored.testRuns() != read.testRuns()) {
            String f = stored.episodes() != read.episodes() ? "episodes" : "testRuns";
            throw new ResultsFormatException(dir.resolve(ResultsStore.CONFIG), "field '" + f + "' is "
                    + (f.equals("episodes") ? stored.episodes() : stored.testRuns()) + ", but " + ResultsStore.SUMMARY
                    + " field '" + f + "' says " + (f.equals("episodes") ? read.episodes() : read.testRuns())
                    + ": the files are of different runs");
        }
        if (expected.params() != null) {
            ExperimentConfig there = ExperimentConfig.load(dir.resolve(ResultsStore.CONFIG));
            List<String> diff = there.differences(expected.params());
            if (!diff.isEmpty()) {
                throw new IllegalArgumentException(dir + ": holds a complete run made with other parameters (stored vs"
                        + " now: " + String.join("; ", diff) + ")" + ADVICE);
            }
        }
        Optional<String> legacy = requireIdentity(dir, expected, trainedFrom);
        if (Files.exists(dir.resolve(RunIdentity.FILE), LinkOption.NOFOLLOW_LINKS)) {
            requireCheckpoint(dir, expected); // a folder of before identities may keep a checkpoint of before them
        }
        return new Outcome(dir, legacy);
    }

    /**
     * Checks what an interrupted run in {@code dir} records of itself before it is resumed: the
     * definition of an experiment of one's own ({@value ResultsStore#EXPERIMENT}); its checkpoint is
     * checked as it is read ({@link Checkpoint#read(Path, Checkpoint.Identity)}).
     *
     * @throws IllegalArgumentException in one line naming the file and the field
     */
    public static void requireInterrupted(Path dir, Experiment experiment) {
        if (Files.exists(dir.resolve(ResultsStore.EXPERIMENT), LinkOption.NOFOLLOW_LINKS)
                || !experiment.isThesis() && hasCheckpoint(dir.resolve(CHECKPOINT_DIR))) {
            requireDefinition(dir, experiment);
        }
    }

    private static boolean hasCheckpoint(Path checkpoints) {
        return Files.exists(checkpoints.resolve(Checkpoint.MARKER), LinkOption.NOFOLLOW_LINKS);
    }

    /**
     * Checks the definition stored in {@code dir} is {@code experiment}'s, compared as parsed JSON
     * ({@link ExperimentJson#toJson} of both): an experiment of one's own must have one, the thesis's
     * none.
     *
     * @throws IllegalArgumentException naming the file and the first field that differs
     */
    public static void requireDefinition(Path dir, Experiment experiment) {
        Path file = dir.resolve(ResultsStore.EXPERIMENT);
        boolean there = Files.exists(file, LinkOption.NOFOLLOW_LINKS);
        if (experiment.isThesis()) {
            if (there) {
                throw new IllegalArgumentException(file + ": a run of the thesis's " + experiment.name() + " stores no"
                        + " definition, so this file is another run's" + ADVICE);
            }
            return;
        }
        if (!there) {
            throw new IllegalArgumentException(file + ": missing: a run of " + experiment.name() + ", an experiment of"
                    + " one's own, stores its definition there" + ADVICE);
        }
        String kind = kind(file);
        if (kind != null) {
            throw new IllegalArgumentException(file + ": " + kind + ", expected the run's stored definition" + ADVICE);
        }
        Experiment stored;
        try {
            stored = ExperimentJson.readStored(file);
        } catch (IllegalArgumentException e) {
            throw new ResultsFormatException(file, strip(e.getMessage(), file));
        }
        JsonNode a = StrictJson.parse(ExperimentJson.toJson(stored), file.toString());
        JsonNode b = StrictJson.parse(ExperimentJson.toJson(experiment), "the definition");
        if (!a.equals(b)) {
            String field = firstDifference(a, b);
            throw new IllegalArgumentException(file + ": holds a run of another definition of " + experiment.name()
                    + " (field '" + field + "': stored " + a.get(field) + ", now " + b.get(field) + ")" + ADVICE);
        }
    }

    private static String firstDifference(JsonNode a, JsonNode b) {
        for (Iterator<String> it = b.fieldNames(); it.hasNext();) {
            String f = it.next();
            if (!Objects.equals(a.get(f), b.get(f))) {
                return f;
            }
        }
        for (Iterator<String> it = a.fieldNames(); it.hasNext();) {
            String f = it.next();
            if (!b.has(f)) {
                return f;
            }
        }
        return "";
    }

    /** @return what {@code file} is when it is not a regular file (following links), else null */
    static String kind(Path file) {
        if (Files.isDirectory(file)) {
            return "is a folder";
        }
        if (Files.isSymbolicLink(file) && !Files.exists(file)) {
            return "is a link to nothing";
        }
        if (!Files.isRegularFile(file)) {
            return "is not a regular file (a device, FIFO or socket)";
        }
        return null;
    }

    private static Optional<String> requireIdentity(Path dir, Expected expected, Path trainedFrom) {
        Path file = dir.resolve(RunIdentity.FILE);
        Experiment experiment = expected.configuration().experiment();
        if (!Files.exists(file, LinkOption.NOFOLLOW_LINKS)) {
            String sign = laterBuild(dir.resolve(CHECKPOINT_DIR), experiment);
            if (sign == null && trainedFrom != null) {
                sign = laterBuild(trainedFrom, experiment);
            }
            if (sign != null) {
                throw new IllegalArgumentException(file + ": missing, but the run was made by a build that writes it ("
                        + sign + ")" + ADVICE);
            }
            return Optional.of(dir + ": made before run folders recorded their identity (no " + RunIdentity.FILE
                    + "): its scene is not checked");
        }
        String kind = kind(file);
        if (kind != null) {
            throw new IllegalArgumentException(file + ": " + kind + ", expected the run's identity" + ADVICE);
        }
        RunIdentity id = RunIdentity.read(dir).orElseThrow();
        String field = null;
        String stored = null;
        String now = null;
        if (!id.slug().equals(expected.configuration().slug())) {
            field = "slug";
            stored = "\"" + id.slug() + "\"";
            now = "\"" + expected.configuration().slug() + "\"";
        } else if (id.seed() != expected.seed()) {
            field = "seed";
            stored = Long.toString(id.seed());
            now = Long.toString(expected.seed());
        } else if (!id.sceneDigest().equals(expected.sceneDigest())) {
            throw new IllegalArgumentException(RunIdentity.sceneMismatch(dir, expected.scene(), expected.sceneDigest())
                    .orElseThrow() + ADVICE);
        } else if (!id.scene().equals(expected.scene())) {
            field = "scene"; // renamed with its digest kept
            stored = "\"" + id.scene() + "\"";
            now = "\"" + expected.scene() + "\"";
        }
        if (field != null) {
            throw new IllegalArgumentException(file + ": the identity of another run (field '" + field + "': stored "
                    + stored + ", now " + now + ")" + ADVICE);
        }
        String definition = RunIdentity.definitionDigest(experiment);
        if (!Objects.equals(id.definition(), definition)) {
            if (id.definition() == null) {
                return Optional.of(dir + ": made before identities recorded the definition (no field 'definition' in "
                        + RunIdentity.FILE + "): its " + ResultsStore.EXPERIMENT + " is taken as it is");
            }
            throw new IllegalArgumentException(file + ": the run was made with another definition of "
                    + experiment.name() + " (field 'definition': stored " + id.definition() + ", now "
                    + (definition == null ? "none (the thesis's " + experiment.name() + ")" : definition + ", of its "
                    + ResultsStore.EXPERIMENT + " or of the definition given") + ")" + ADVICE);
        }
        return Optional.empty();
    }

    /** @return a sign that {@code dir} was made by a build that writes identities, or null */
    private static String laterBuild(Path cp, Experiment experiment) {
        if (!experiment.isThesis()) {
            return "an experiment of one's own, whose runs always have one";
        }
        if (!Files.isDirectory(cp)) {
            return null;
        }
        try (DirectoryStream<Path> digests = Files.newDirectoryStream(cp, "digest-*.json")) {
            for (Path d : digests) {
                JsonNode n;
                try {
                    n = StrictJson.reader().readTree(InputFiles.read(d, InputFiles.Kind.CHECKPOINT));
                } catch (IOException e) {
                    return cp + " holds " + d.getFileName();
                }
                if (n != null && n.has("seed")) {
                    return cp.resolve(d.getFileName()) + " records the run's seed, configuration and scene";
                }
            }
        } catch (IOException e) {
            return null;
        }
        return null;
    }

    /** The final checkpoint a complete run keeps is its own, of its parameters and metrics. */
    private static void requireCheckpoint(Path dir, Expected expected) {
        Path cp = dir.resolve(CHECKPOINT_DIR);
        if (!hasCheckpoint(cp)) {
            return;
        }
        ExperimentConfig config = ExperimentConfig.load(dir.resolve(ResultsStore.CONFIG));
        // a checkpoint records the scene its run simulated: the configuration's, in the parameters' cycle
        Checkpoint k = Checkpoint.read(cp, Checkpoint.Identity.of(expected.seed(), expected.configuration(),
                config.protocol().runScene(expected.sceneObject())));
        if (k.nextEpisode() != config.episodes()) {
            return; // a checkpoint of another length (kept by a build that trained past it): not this run's end
        }
        List<String> diff = ExperimentConfig.parse(k.configJson(), cp.resolve(Checkpoint.MARKER) + " (config)")
                .trainingDifferences(config);
        if (!diff.isEmpty()) {
            throw new IllegalArgumentException(dir.resolve(ResultsStore.CONFIG) + ": not the parameters the run was"
                    + " trained with (checkpoint vs " + ResultsStore.CONFIG + ": " + String.join("; ", diff) + ")");
        }
        Path train = dir.resolve(ResultsStore.TRAIN);
        try {
            if (!Files.isRegularFile(train)) {
                throw new IllegalArgumentException(train + ": " + (Files.exists(train) ? kind(train) : "missing")
                        + ", expected the run's training metrics");
            }
            if (Files.mismatch(train, cp.resolve(k.metricsFile())) != -1) {
                throw new IllegalArgumentException(train + ": not the training metrics of the run's final checkpoint ("
                        + cp.resolve(k.metricsFile()).getFileName() + " holds them)");
            }
        } catch (IOException e) {
            throw new IllegalArgumentException(train + ": cannot read: " + e.getMessage());
        }
    }

    private static JsonNode json(Path file) {
        String kind = kind(file);
        if (kind != null) {
            throw new ResultsFormatException(file, kind + ", expected the run's summary");
        }
        JsonNode n;
        try {
            n = StrictJson.reader().readTree(InputFiles.read(file, InputFiles.Kind.RESULTS));
        } catch (com.fasterxml.jackson.core.JsonProcessingException e) {
            throw new ResultsFormatException(file, StrictJson.message(e));
        } catch (IOException e) {
            throw new ResultsFormatException(file, "cannot read: " + e.getMessage());
        }
        if (n == null || !n.isObject()) {
            throw new ResultsFormatException(file, "expected a JSON object");
        }
        return n;
    }

    private static String strip(String message, Path file) {
        String prefix = file + ": ";
        return message.startsWith(prefix) ? message.substring(prefix.length()) : message;
    }
}

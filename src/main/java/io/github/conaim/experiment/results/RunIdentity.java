package io.github.conaim.experiment.results;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import io.github.conaim.core.io.AtomicFiles;
import io.github.conaim.core.io.InputFiles;
import io.github.conaim.core.io.JsonMessages;
import io.github.conaim.core.io.TextFiles;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.run.SceneDigest;
import io.github.conaim.sim.scene.Scene;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.regex.Pattern;

/**
 * What a completed run folder was made of beyond its parameters: its configuration, seed and the
 * scene it simulated, by name and by content ({@link SceneDigest}), in {@code identity.json} beside
 * {@code summary.json} and {@code config.json}, which stay as they were (a run folder of an earlier
 * version has no {@code identity.json}: its scene is unknown, which is not an error). Written
 * atomically before {@code summary.json}, so a complete run of this version always has one.
 *
 * @param slug        the configuration's slug, as {@code summary.json}'s field {@code slug}
 * @param seed        the seed, as {@code summary.json}'s field {@code seed}
 * @param scene       the scene's name
 * @param sceneDigest the SHA-256 of the scene's content, lower-case hex
 * @param definition  for an experiment of one's own, the SHA-256 of its definition as
 *                    {@link io.github.conaim.experiment.ExperimentJson#toJson} writes it (so of the
 *                    parsed definition, whatever its layout), lower-case hex; null for the thesis's
 *                    experiments and for runs made before identities recorded it
 */
public record RunIdentity(String slug, long seed, String scene, String sceneDigest, String definition) {

    /** The file's name in a run folder. */
    public static final String FILE = "identity.json";

    private static final Pattern DIGEST = Pattern.compile("[0-9a-f]{64}");
    private static final ObjectMapper JSON = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);
    private static final ObjectMapper READ = io.github.conaim.core.io.StrictJson.reader();

    /** @throws IllegalArgumentException when the digest is not 64 lower-case hex digits */
    public RunIdentity {
        Objects.requireNonNull(slug, "slug");
        Objects.requireNonNull(scene, "scene");
        Objects.requireNonNull(sceneDigest, "sceneDigest");
        if (!DIGEST.matcher(sceneDigest).matches()) {
            throw new IllegalArgumentException("a scene digest is 64 lower-case hex digits, got \"" + sceneDigest + "\"");
        }
        if (definition != null && !DIGEST.matcher(definition).matches()) {
            throw new IllegalArgumentException("a definition digest is 64 lower-case hex digits, got \"" + definition
                    + "\"");
        }
    }

    /** An identity that records no definition (a run of the thesis's experiments). */
    public RunIdentity(String slug, long seed, String scene, String sceneDigest) {
        this(slug, seed, scene, sceneDigest, null);
    }

    /** @return the digest {@link #definition} records for {@code experiment}; null for the thesis's */
    public static String definitionDigest(io.github.conaim.experiment.Experiment experiment) {
        return experiment.isThesis() ? null
                : io.github.conaim.core.io.Digests.sha256(io.github.conaim.experiment.ExperimentJson.toJson(experiment));
    }

    /** @return the identity of a run of {@code configuration} with {@code seed} on {@code scene} */
    public static RunIdentity of(Configuration configuration, long seed, Scene scene) {
        return new RunIdentity(configuration.slug(), seed, scene.name(), SceneDigest.of(scene),
                definitionDigest(configuration.experiment()));
    }

    /** @return the file's JSON text */
    public String toJson() {
        Map<String, Object> o = new LinkedHashMap<>();
        o.put("slug", slug);
        o.put("seed", seed);
        o.put("scene", scene);
        o.put("sceneDigest", sceneDigest);
        if (definition != null) {
            o.put("definition", definition);
        }
        try {
            return JSON.writeValueAsString(o) + "\n";
        } catch (JsonProcessingException e) {
            throw new IllegalStateException("cannot serialise " + this, e);
        }
    }

    /** Writes {@code identity.json} into {@code dir}, atomically. */
    public void write(Path dir) {
        AtomicFiles.writeString(dir.resolve(FILE), toJson());
    }

    /**
     * Reads the {@code identity.json} of a run folder.
     *
     * @return the identity, or empty when the folder has none (a run of an earlier version)
     * @throws ResultsFormatException naming the file and the field, when it is malformed
     */
    public static Optional<RunIdentity> read(Path dir) {
        Path file = dir.resolve(FILE);
        if (!Files.exists(file, java.nio.file.LinkOption.NOFOLLOW_LINKS)) {
            return Optional.empty();
        }
        JsonNode root;
        try {
            root = READ.readTree(InputFiles.read(file, InputFiles.Kind.RESULTS));
        } catch (JsonProcessingException e) {
            throw new ResultsFormatException(file, io.github.conaim.core.io.StrictJson.message(e), e);
        } catch (TextFiles.NotTextException | InputFiles.RefusedException e) {
            throw new ResultsFormatException(file, e.getMessage(), e);
        } catch (IOException e) {
            throw new ResultsFormatException(file, "cannot read: " + e.getMessage(), e);
        }
        if (root == null || !root.isObject()) {
            throw new ResultsFormatException(file, "expected a JSON object");
        }
        String slug = text(file, root, "slug");
        JsonNode seed = root.get("seed");
        if (seed == null || !seed.isIntegralNumber() || !seed.canConvertToLong() || seed.asLong() < 0) {
            throw new ResultsFormatException(file, "field 'seed' must be a non-negative integer, got "
                    + (seed == null ? "nothing" : seed.toString()));
        }
        String scene = text(file, root, "scene");
        String digest = text(file, root, "sceneDigest");
        if (!DIGEST.matcher(digest).matches()) {
            throw new ResultsFormatException(file, "field 'sceneDigest' must be 64 lower-case hex digits, got \""
                    + digest + "\"");
        }
        String definition = null;
        if (root.has("definition")) {
            definition = text(file, root, "definition");
            if (!DIGEST.matcher(definition).matches()) {
                throw new ResultsFormatException(file, "field 'definition' must be 64 lower-case hex digits, got \""
                        + definition + "\"");
            }
        }
        return Optional.of(new RunIdentity(slug, seed.asLong(), scene, digest, definition));
    }

    private static String text(Path file, JsonNode root, String field) {
        return SummaryJson.text(file, root, field);
    }

    /**
     * Checks that the run in {@code dir} was made on the scene {@code sceneDigest} names; a folder
     * without {@code identity.json} passes (its scene is unknown).
     *
     * @throws IllegalArgumentException in one line naming the file, the field and both digests
     */
    public static void requireScene(Path dir, String scene, String sceneDigest) {
        Optional<String> m = sceneMismatch(dir, scene, sceneDigest);
        if (m.isPresent()) {
            throw new IllegalArgumentException(m.get() + "; use another output folder, or remove this one to run again");
        }
    }

    /**
     * @return empty when the run in {@code dir} was made on the scene {@code sceneDigest} names, or
     *         records no scene; else a line naming the file, the field and both digests
     * @throws ResultsFormatException when its {@code identity.json} is malformed
     */
    public static Optional<String> sceneMismatch(Path dir, String scene, String sceneDigest) {
        Optional<RunIdentity> there = read(dir);
        if (there.isEmpty() || there.get().sceneDigest().equals(sceneDigest)) {
            return Optional.empty();
        }
        return Optional.of(dir.resolve(FILE) + ": the run was made on another scene (field 'sceneDigest': stored "
                + there.get().sceneDigest() + " (scene " + there.get().scene() + "), now " + sceneDigest + " (scene "
                + scene + "))");
    }
}

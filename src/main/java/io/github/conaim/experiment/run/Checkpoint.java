package io.github.conaim.experiment.run;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.github.conaim.core.io.AtomicFiles;
import io.github.conaim.core.io.Digests;
import io.github.conaim.core.io.InputFiles;
import io.github.conaim.core.io.JsonMessages;
import io.github.conaim.experiment.Configuration;
import java.io.IOException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

/**
 * A training checkpoint at an episode boundary: the Q table, the learner's generator state, the
 * mind's clock and the metrics so far. The table and the metrics are written under names that
 * carry the episode number, then {@code checkpoint.json} (atomically) names them, so a run killed
 * at any moment leaves the previous checkpoint intact.
 *
 * <p><b>Integrity and identity.</b> Beside {@code checkpoint.json} a digest file
 * {@code digest-<episode>.json} records whose checkpoint it is (the run's {@link Identity}: seed,
 * configuration and scene digest) and a digest of {@code checkpoint.json} itself (its counters,
 * configuration and file names) and of every file it names, each keyed to that identity (the
 * SHA-256 of the identity and of the file's own SHA-256), so a file edited and given its plain
 * SHA-256 again does not pass. It is written before the manifest; {@link #read} refuses a
 * checkpoint whose files or counters do not match it, or that has none or one without an identity
 * (an older build's: remove it and train again), and {@link #read(Path, Identity)} also one made
 * for another run. The digests live beside the manifest so that the manifest's bytes stay those of
 * the first results format.
 *
 * @param nextEpisode  the first episode still to run
 * @param learnerState the learner generator's state
 * @param clockMs      the mind's simulated time
 * @param totalCycles  cognitive cycles run so far
 * @param configJson   the configuration it was made with
 * @param qFile        the Q table file, relative to the checkpoint folder
 * @param metricsFile  the metrics file, relative to the checkpoint folder
 * @param identity     the run it belongs to
 */
public record Checkpoint(int nextEpisode, long learnerState, long clockMs, long totalCycles, String configJson,
        String qFile, String metricsFile, Identity identity) {

    /**
     * Whose checkpoint it is: a checkpoint resumes only the run of the same seed, configuration and
     * scene.
     *
     * @param seed          the run's seed
     * @param configuration the configuration's slug, e.g. {@code EXP02-salience}
     * @param scene         the SHA-256 of the scene the run simulates ({@link SceneDigest})
     */
    public record Identity(long seed, String configuration, String scene) {

        /** Checks the slug and the digest are there. */
        public Identity {
            java.util.Objects.requireNonNull(configuration, "configuration");
            java.util.Objects.requireNonNull(scene, "scene");
        }

        /** @return the identity of a run of {@code configuration} with {@code seed} on {@code scene} */
        public static Identity of(long seed, Configuration configuration, io.github.conaim.sim.scene.Scene scene) {
            return new Identity(seed, configuration.slug(), SceneDigest.of(scene));
        }

        /** The text the digests are keyed to. */
        String key() {
            return "seed=" + seed + "\nconfiguration=" + configuration + "\nscene=" + scene + "\n";
        }

        /** @return the digest of a file's SHA-256, keyed to this identity */
        String keyed(String sha256) {
            return Digests.sha256("conaim checkpoint\n" + key() + sha256);
        }
    }

    /** Format version of {@code checkpoint.json}. */
    public static final int VERSION = 1;
    /** Name of the file that marks a checkpoint. */
    public static final String MARKER = "checkpoint.json";

    private static final ObjectMapper JSON = new ObjectMapper();

    /**
     * Writes a checkpoint into {@code dir}, then removes the files of older ones.
     *
     * @param q       writes the table to the given path
     * @param metrics the CSV text of the metrics so far
     */
    public static Checkpoint write(Path dir, int nextEpisode, long learnerState, long clockMs, long totalCycles,
            String configJson, Identity identity, QWriter q, String metrics) throws IOException {
        java.util.Objects.requireNonNull(identity, "identity");
        String tag = String.format("%06d", nextEpisode);
        String qName = "qtable-" + tag + ".bin";
        String mName = "train-" + tag + ".csv";
        Files.createDirectories(dir);
        q.write(dir.resolve(qName));
        AtomicFiles.writeString(dir.resolve(mName), metrics);
        Checkpoint c = new Checkpoint(nextEpisode, learnerState, clockMs, totalCycles, configJson, qName, mName,
                identity);
        ObjectNode n = JSON.createObjectNode();
        n.put("version", VERSION);
        n.put("nextEpisode", nextEpisode);
        n.put("learnerState", learnerState);
        n.put("clockMs", clockMs);
        n.put("totalCycles", totalCycles);
        n.put("qFile", qName);
        n.put("metricsFile", mName);
        n.set("config", JSON.readTree(configJson));
        String manifest = JSON.writerWithDefaultPrettyPrinter().writeValueAsString(n);
        // the digests first: a run killed before the manifest is renamed keeps the previous checkpoint,
        // whose own digest file is still there
        ObjectNode d = JSON.createObjectNode();
        d.put("seed", identity.seed());
        d.put("configuration", identity.configuration());
        d.put("scene", identity.scene());
        d.put(MARKER, identity.keyed(Digests.sha256(manifest)));
        d.put(qName, identity.keyed(Digests.sha256(dir.resolve(qName))));
        d.put(mName, identity.keyed(Digests.sha256(dir.resolve(mName))));
        String dName = digestFile(nextEpisode);
        AtomicFiles.writeString(dir.resolve(dName), JSON.writerWithDefaultPrettyPrinter().writeValueAsString(d) + "\n");
        AtomicFiles.writeString(dir.resolve(MARKER), manifest);
        try (DirectoryStream<Path> old = Files.newDirectoryStream(dir, "{qtable-,train-,digest-}*")) {
            for (Path p : old) {
                String name = p.getFileName().toString();
                if (!name.equals(qName) && !name.equals(mName) && !name.equals(dName)) {
                    Files.deleteIfExists(p);
                }
            }
        }
        return c;
    }

    /** @return the name of the digest file of the checkpoint before episode {@code nextEpisode} */
    public static String digestFile(int nextEpisode) {
        return "digest-" + String.format("%06d", nextEpisode) + ".json";
    }

    /** Writes a Q table to a path. */
    @FunctionalInterface
    public interface QWriter {
        /** @param file where the table goes */
        void write(Path file) throws IOException;
    }

    /**
     * Reads the checkpoint in {@code dir}.
     *
     * @return the checkpoint, or null when there is none
     * @throws IllegalArgumentException naming the file when it is unreadable or inconsistent
     */
    public static Checkpoint read(Path dir) {
        return read(dir, null);
    }

    /**
     * Reads the checkpoint in {@code dir}, which must belong to the run {@code expected}.
     *
     * @param expected the run resuming it; null to accept any run's
     * @return the checkpoint, or null when there is none
     * @throws IllegalArgumentException naming the file when it is unreadable or inconsistent, and
     *                                  naming the field when it belongs to another run
     */
    public static Checkpoint read(Path dir, Identity expected) {
        Path marker = dir.resolve(MARKER);
        if (!Files.exists(marker)) {
            return null;
        }
        if (!Files.isRegularFile(marker)) {
            throw new IllegalArgumentException(marker + ": is not a regular file");
        }
        try {
            JsonNode n = io.github.conaim.core.io.StrictJson.reader().readTree(InputFiles.read(marker,
                    InputFiles.Kind.CHECKPOINT));
            if (n == null || !n.isObject()) {
                throw new IllegalArgumentException(marker + ": expected a JSON object");
            }
            int version = n.path("version").asInt(-1);
            if (version != VERSION) {
                throw new IllegalArgumentException(marker + ": checkpoint format version " + n.path("version")
                        + ", this build reads " + VERSION);
            }
            for (String f : List.of("nextEpisode", "learnerState", "clockMs", "totalCycles", "qFile", "metricsFile",
                    "config")) {
                if (!n.has(f)) {
                    throw new IllegalArgumentException(marker + ": missing field '" + f + "'");
                }
            }
            for (String f : List.of("nextEpisode", "learnerState", "clockMs", "totalCycles")) {
                boolean ok = n.get(f).isIntegralNumber() && n.get(f).canConvertToLong()
                        && (f.equals("learnerState") || n.get(f).asLong() >= 0)
                        && (!f.equals("nextEpisode") || n.get(f).canConvertToInt());
                if (!ok) {
                    throw new IllegalArgumentException(marker + ": field '" + f + "' must be a non-negative integer, got "
                            + n.get(f));
                }
            }
            for (String f : List.of("qFile", "metricsFile")) {
                String name = n.get(f).asText();
                // a bare file name inside the folder, never a path elsewhere
                if (!n.get(f).isTextual() || name.isEmpty() || name.contains("/") || name.contains("\\")
                        || name.startsWith(".")) {
                    throw new IllegalArgumentException(marker + ": field '" + f + "' must name a file in "
                            + dir + ", got " + n.get(f));
                }
            }
            if (!n.get("config").isObject()) {
                throw new IllegalArgumentException(marker + ": field 'config' must be a JSON object, got "
                        + n.get("config").getNodeType().name().toLowerCase(java.util.Locale.ROOT));
            }
            int next = n.get("nextEpisode").asInt();
            for (String f : List.of(n.get("qFile").asText(), n.get("metricsFile").asText())) {
                if (!Files.isRegularFile(dir.resolve(f))) {
                    throw new IllegalArgumentException(marker + ": names " + f + ", which is missing");
                }
            }
            JsonNode digests = digests(dir, next);
            Identity identity = identity(dir, next, digests);
            if (expected != null) {
                requireOwn(dir, identity, expected);
            }
            Checkpoint c = new Checkpoint(next, n.get("learnerState").asLong(),
                    n.get("clockMs").asLong(), n.get("totalCycles").asLong(), n.get("config").toString(),
                    n.get("qFile").asText(), n.get("metricsFile").asText(), identity);
            // a table of another size than its header declares is refused before it is hashed
            io.github.conaim.learning.QTableFile.requireDeclaredSize(dir.resolve(c.qFile()));
            verify(dir, c, digests);
            return c;
        } catch (IOException e) {
            throw new IllegalArgumentException(marker + ": unreadable checkpoint: " + JsonMessages.clean(e.getMessage()));
        }
    }

    /** @return the digest file of the checkpoint before episode {@code nextEpisode}, read */
    private static JsonNode digests(Path dir, int nextEpisode) {
        Path digests = dir.resolve(digestFile(nextEpisode));
        if (!Files.isRegularFile(digests)) {
            throw new IllegalArgumentException(dir.resolve(MARKER) + ": no digest file " + digests.getFileName()
                    + " for it (a checkpoint of an older build, or its episode count was changed); remove " + dir
                    + " to train that run again");
        }
        JsonNode d;
        try {
            d = io.github.conaim.core.io.StrictJson.reader().readTree(InputFiles.read(digests, InputFiles.Kind.CHECKPOINT));
        } catch (IOException e) {
            throw new IllegalArgumentException(digests + ": unreadable digest file: " + JsonMessages.clean(e.getMessage()));
        }
        if (d == null || !d.isObject()) {
            throw new IllegalArgumentException(digests + ": expected a JSON object");
        }
        return d;
    }

    /** The run the digest file says the checkpoint belongs to. */
    private static Identity identity(Path dir, int nextEpisode, JsonNode d) {
        Path file = dir.resolve(digestFile(nextEpisode));
        JsonNode seed = d.get("seed");
        JsonNode configuration = d.get("configuration");
        JsonNode scene = d.get("scene");
        if (seed == null && configuration == null && scene == null) {
            throw new IllegalArgumentException(file + ": records no seed, configuration or scene (a checkpoint of an"
                    + " older build); remove " + dir + " to train that run again");
        }
        if (seed == null || !seed.isIntegralNumber() || !seed.canConvertToLong()) {
            throw new IllegalArgumentException(file + ": field 'seed' must be an integer, got " + seed);
        }
        for (JsonNode t : new JsonNode[] {configuration, scene}) {
            if (t == null || !t.isTextual()) {
                throw new IllegalArgumentException(file + ": field '" + (t == configuration ? "configuration" : "scene")
                        + "' must be a string, got " + t);
            }
        }
        return new Identity(seed.asLong(), configuration.asText(), scene.asText());
    }

    /** A checkpoint resumes only its own run. */
    private static void requireOwn(Path dir, Identity there, Identity here) {
        String field = null;
        String theirs = null;
        String mine = null;
        if (!there.configuration().equals(here.configuration())) {
            field = "configuration";
            theirs = there.configuration();
            mine = here.configuration();
        } else if (there.seed() != here.seed()) {
            field = "seed";
            theirs = Long.toString(there.seed());
            mine = Long.toString(here.seed());
        } else if (!there.scene().equals(here.scene())) {
            field = "scene";
            theirs = "digest " + there.scene().substring(0, Math.min(12, there.scene().length()));
            mine = "digest " + here.scene().substring(0, Math.min(12, here.scene().length()));
        }
        if (field != null) {
            throw new IllegalArgumentException(dir + ": the checkpoint belongs to another run (field '" + field
                    + "': checkpoint " + theirs + ", this run " + mine + "); a checkpoint resumes only the run that"
                    + " wrote it: remove " + dir + " to train this run from the start");
        }
    }

    /**
     * Checks the checkpoint against its digest file: the keyed digest of {@code checkpoint.json}
     * itself (so its counters, configuration and file names) and of every file it names.
     *
     * @throws IllegalArgumentException naming the file whose content changed
     */
    private static void verify(Path dir, Checkpoint c, JsonNode d) throws IOException {
        Path digests = dir.resolve(digestFile(c.nextEpisode));
        for (String f : List.of(MARKER, c.qFile, c.metricsFile)) {
            JsonNode want = d.get(f);
            if (want == null || !want.isTextual()) {
                throw new IllegalArgumentException(digests + ": no SHA-256 for " + f);
            }
            if (!c.identity.keyed(Digests.sha256(dir.resolve(f))).equals(want.asText())) {
                throw new IllegalArgumentException(dir.resolve(f) + ": its content changed since the checkpoint was"
                        + " written (SHA-256 differs from " + digests.getFileName() + "); remove " + dir
                        + " to train that run again");
            }
        }
    }
}

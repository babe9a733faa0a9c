package io.github.conaim.experiment;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.github.conaim.core.io.AtomicFiles;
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
 * @param nextEpisode  the first episode still to run
 * @param learnerState the learner generator's state
 * @param clockMs      the mind's simulated time
 * @param totalCycles  cognitive cycles run so far
 * @param configJson   the configuration it was made with
 * @param qFile        the Q table file, relative to the checkpoint folder
 * @param metricsFile  the metrics file, relative to the checkpoint folder
 */
public record Checkpoint(int nextEpisode, long learnerState, long clockMs, long totalCycles, String configJson,
        String qFile, String metricsFile) {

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
            String configJson, QWriter q, String metrics) throws IOException {
        String tag = String.format("%06d", nextEpisode);
        String qName = "qtable-" + tag + ".bin";
        String mName = "train-" + tag + ".csv";
        Files.createDirectories(dir);
        q.write(dir.resolve(qName));
        AtomicFiles.writeString(dir.resolve(mName), metrics);
        Checkpoint c = new Checkpoint(nextEpisode, learnerState, clockMs, totalCycles, configJson, qName, mName);
        ObjectNode n = JSON.createObjectNode();
        n.put("version", VERSION);
        n.put("nextEpisode", nextEpisode);
        n.put("learnerState", learnerState);
        n.put("clockMs", clockMs);
        n.put("totalCycles", totalCycles);
        n.put("qFile", qName);
        n.put("metricsFile", mName);
        n.set("config", JSON.readTree(configJson));
        AtomicFiles.writeString(dir.resolve(MARKER), JSON.writerWithDefaultPrettyPrinter().writeValueAsString(n));
        try (DirectoryStream<Path> old = Files.newDirectoryStream(dir, "{qtable-,train-}*")) {
            for (Path p : old) {
                String name = p.getFileName().toString();
                if (!name.equals(qName) && !name.equals(mName)) {
                    Files.deleteIfExists(p);
                }
            }
        }
        return c;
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
        Path marker = dir.resolve(MARKER);
        if (!Files.exists(marker)) {
            return null;
        }
        try {
            JsonNode n = JSON.readTree(marker.toFile());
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
            Checkpoint c = new Checkpoint(n.get("nextEpisode").asInt(), n.get("learnerState").asLong(),
                    n.get("clockMs").asLong(), n.get("totalCycles").asLong(), n.get("config").toString(),
                    n.get("qFile").asText(), n.get("metricsFile").asText());
            for (String f : List.of(c.qFile, c.metricsFile)) {
                if (!Files.exists(dir.resolve(f))) {
                    throw new IllegalArgumentException(marker + ": names " + f + ", which is missing");
                }
            }
            return c;
        } catch (IOException e) {
            throw new IllegalArgumentException(marker + ": unreadable checkpoint: " + e.getMessage());
        }
    }
}

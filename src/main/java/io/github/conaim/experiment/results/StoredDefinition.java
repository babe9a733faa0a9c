package io.github.conaim.experiment.results;

import io.github.conaim.core.io.AtomicFiles;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.ExperimentJson;
import io.github.conaim.experiment.Experiments;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;

/**
 * The definition an experiment of one's own leaves in its runs' folders
 * ({@value ResultsStore#EXPERIMENT}, {@link ExperimentJson}): written when a run starts, checked
 * against the definition of a later run in the same folder, and read back to name the stored
 * runs' experiment.
 */
public final class StoredDefinition {

    private StoredDefinition() {
    }

    /**
     * Records, before an experiment of one's own runs in {@code dir}, its definition there
     * ({@value ResultsStore#EXPERIMENT}), so that an interrupted run is found and read back as the complete one
     * is; the thesis's experiments need none.
     *
     * @throws IllegalArgumentException naming the file when it holds another definition by that name
     * @throws UncheckedIOException     naming the file that could not be written
     */
    public static void writeDefinition(Path dir, Experiment experiment) {
        if (experiment.isThesis()) {
            return;
        }
        requireSameDefinition(dir, experiment);
        try {
            Files.createDirectories(dir);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot create " + dir + ": " + e.getMessage(), e);
        }
        AtomicFiles.writeString(dir.resolve(ResultsStore.EXPERIMENT), ExperimentJson.toJson(experiment));
    }

    /**
     * Checks that the definition stored in {@code dir}, if any, is {@code experiment}'s as
     * {@link ExperimentJson#toJson} writes it (its name, scene, senses, actions, modes and baseline;
     * behaviours are code, which the file does not hold).
     *
     * @throws IllegalArgumentException in one line naming the file and the first line that differs
     */
    public static void requireSameDefinition(Path dir, Experiment experiment) {
        Path file = dir.resolve(ResultsStore.EXPERIMENT);
        if (experiment.isThesis() || !Files.isRegularFile(file)) {
            return;
        }
        String stored;
        try {
            stored = Files.readString(file, java.nio.charset.StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new IllegalArgumentException(file + ": cannot read: " + e.getMessage());
        }
        String now = ExperimentJson.toJson(experiment);
        if (!stored.equals(now)) {
            List<String> a = stored.lines().toList();
            List<String> b = now.lines().toList();
            int k = 0;
            while (k < a.size() && k < b.size() && a.get(k).equals(b.get(k))) {
                k++;
            }
            throw new IllegalArgumentException(file + ": holds a run of another definition of " + experiment.name()
                    + " (stored vs now, line " + (k + 1) + ": " + (k < a.size() ? a.get(k).strip() : "(end)") + " vs "
                    + (k < b.size() ? b.get(k).strip() : "(end)") + "); use another output folder, or remove this one"
                    + " to run again");
        }
    }

    /**
     * @param name   an experiment's name
     * @param runDir a run folder, or null
     * @return the thesis's experiment of that name, or the one the folder's {@value ResultsStore#EXPERIMENT}
     *         defines by that name
     * @throws ResultsFormatException naming the stored definition that cannot be read
     */
    public static Optional<Experiment> experimentOf(String name, Path runDir) {
        Optional<Experiment> thesis = Experiments.thesis().find(name);
        if (thesis.isPresent() || runDir == null || !Files.isRegularFile(runDir.resolve(ResultsStore.EXPERIMENT))) {
            return thesis;
        }
        Path file = runDir.resolve(ResultsStore.EXPERIMENT);
        Experiment stored;
        try {
            stored = ExperimentJson.readStored(file);
        } catch (IllegalArgumentException x) {
            throw new ResultsFormatException(file, x.getMessage().startsWith(file.toString())
                    ? x.getMessage().substring(file.toString().length() + 2) : x.getMessage());
        }
        return stored.name().equals(name) ? Optional.of(stored) : Optional.empty();
    }
}

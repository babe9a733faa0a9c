package io.github.conaim.experiment.results;

import io.github.conaim.core.io.AtomicFiles;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.ExperimentJson;
import io.github.conaim.experiment.Experiments;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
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
     * Checks that the definition stored in {@code dir}, if any, is {@code experiment}'s, compared as
     * parsed JSON ({@link RunCheck#requireDefinition}: its name, scene, senses, actions, modes and
     * baseline; behaviours are code, which the file does not hold); a definition in the folder of
     * a run of the thesis's experiments is another run's.
     *
     * @throws IllegalArgumentException in one line naming the file and the first field that differs
     */
    public static void requireSameDefinition(Path dir, Experiment experiment) {
        if (Files.exists(dir.resolve(ResultsStore.EXPERIMENT), java.nio.file.LinkOption.NOFOLLOW_LINKS)) {
            RunCheck.requireDefinition(dir, experiment);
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

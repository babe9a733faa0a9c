package io.github.conaim.experiment.results;

import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.ExperimentConfig;
import java.nio.file.Path;

/**
 * What made a stored run: the configuration and seed its {@code summary.json} names, the
 * parameters of its {@code config.json}, its definition and its identity, all checked by
 * {@link RunCheck}. A complete run counts as a job's only when all are the job's: "complete" means
 * complete with these parameters.
 */
public final class StoredIdentity {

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
        requireSame(dir, configuration, seed, params, (io.github.conaim.sim.scene.Scene) null);
    }

    /**
     * {@link #isCompleteWith(Path, Configuration, long, ExperimentConfig)}, and made on {@code scene}
     * when the folder records its scene ({@link RunIdentity}; one of an earlier version does not).
     *
     * @param scene the scene the job simulates, or null for the one its configuration names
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
     * @param scene the scene the job simulates, or null for the one its configuration names
     * @throws IllegalArgumentException in one line naming the file and the first field that differs
     */
    public static RunCheck.Outcome requireSame(Path dir, Configuration configuration, long seed,
            ExperimentConfig params, io.github.conaim.sim.scene.Scene scene) {
        return requireSame(dir, configuration, seed, params, scene, null);
    }

    /**
     * {@link #requireSame(Path, Configuration, long, ExperimentConfig, io.github.conaim.sim.scene.Scene)}
     * for a run tested from a training whose checkpoints are in {@code trainedFrom}
     * ({@link RunCheck#requireComplete(Path, RunCheck.Expected, Path)}).
     */
    public static RunCheck.Outcome requireSame(Path dir, Configuration configuration, long seed,
            ExperimentConfig params, io.github.conaim.sim.scene.Scene scene, Path trainedFrom) {
        io.github.conaim.sim.scene.Scene sc = scene != null ? scene : configuration.experiment().loadScene();
        return RunCheck.requireComplete(dir, RunCheck.Expected.of(configuration, seed, params, sc), trainedFrom);
    }

    /**
     * {@link #isCompleteWith(Path, Configuration, long, ExperimentConfig, io.github.conaim.sim.scene.Scene)}
     * for a run tested from a training whose checkpoints are in {@code trainedFrom}.
     */
    public static boolean isCompleteWith(Path dir, Configuration configuration, long seed, ExperimentConfig params,
            io.github.conaim.sim.scene.Scene scene, Path trainedFrom) {
        if (!ResultsStore.isComplete(dir)) {
            return false;
        }
        requireSame(dir, configuration, seed, params, scene, trainedFrom);
        return true;
    }
}

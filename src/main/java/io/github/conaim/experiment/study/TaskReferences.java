package io.github.conaim.experiment.study;

import io.github.conaim.behavior.ReflexExplorer;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.run.EpisodeMetrics;
import io.github.conaim.experiment.run.ExperimentRun;
import io.github.conaim.experiment.run.ReflexRun;
import io.github.conaim.sim.scene.Scene;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;

/**
 * The two references of a {@link TaskScore}, made on demand and kept: a configuration's untrained
 * twin (the run's parameters with 0 training episodes: the same test on an untouched table) and
 * the {@link ReflexExplorer#FROZEN} reflex explorer's test runs on the same body, start poses and
 * test length. Both are deterministic functions of the configuration, the parameters, the scene
 * and the seed, so a reference made twice is the same; they are cheap (a test phase, no training).
 * Safe for concurrent use.
 */
public final class TaskReferences {

    private final ReflexExplorer explorer;
    /** What a reference depends on: the scene (compared as a value), the seed and the parameters' JSON. */
    private record Key(String slug, Scene scene, long seed, String params) {
    }

    private final Map<Key, List<EpisodeMetrics>> twins = new ConcurrentHashMap<>();
    private final Map<Key, List<EpisodeMetrics>> reflexes = new ConcurrentHashMap<>();

    /** References with the frozen explorer. */
    public TaskReferences() {
        this(ReflexExplorer.FROZEN);
    }

    /** @param explorer the reflex explorer of the upper reference */
    public TaskReferences(ReflexExplorer explorer) {
        this.explorer = java.util.Objects.requireNonNull(explorer, "explorer");
    }

    /** @return the untrained twin's test runs of a configuration */
    public List<EpisodeMetrics> twin(Configuration c, ExperimentConfig params, Scene scene, long seed) {
        ExperimentConfig u = params.toBuilder().episodes(0).build();
        return twins.computeIfAbsent(new Key(c.slug(), scene, seed, u.toJson()),
                k -> new ExperimentRun(c, u, scene, seed, null).run().test());
    }

    /** @return the reflex explorer's test runs on the run's body, start poses and test length */
    public List<EpisodeMetrics> reflex(ExperimentConfig params, Scene scene, long seed) {
        Key key = new Key("reflex", scene, seed, params.protocol() + "|" + params.wheels().forward());
        return reflexes.computeIfAbsent(key, k -> ReflexRun.test(explorer, params, scene, seed));
    }

    /**
     * @param c     the configuration
     * @param p     the run's parameters
     * @param scene the scene as loaded
     * @param seed  the seed
     * @param test  the agent's test runs
     * @return the seed's task score
     */
    public TaskScore score(Configuration c, ExperimentConfig p, Scene scene, long seed, List<EpisodeMetrics> test) {
        return TaskScore.of(seed, test, c.experiment().actions(), twin(c, p, scene, seed), reflex(p, scene, seed));
    }
}

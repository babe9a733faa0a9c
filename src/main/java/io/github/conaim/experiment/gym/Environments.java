package io.github.conaim.experiment.gym;

import io.github.conaim.agent.AutoReset;
import io.github.conaim.agent.EnvSpec;
import io.github.conaim.agent.Environment;
import io.github.conaim.agent.LearningAgent;
import io.github.conaim.agent.VectorEnvironment;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.Experiments;
import io.github.conaim.experiment.Profile;
import io.github.conaim.learning.NamedEncoder;
import io.github.conaim.learning.StateMode;
import io.github.conaim.sim.SimOutsideCommunication;
import io.github.conaim.sim.scene.Scene;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;

/**
 * The registry of environments by id, Gymnasium's {@code make}. An id is a configuration's slug,
 * {@code <experiment>-<mode>}: the thesis's fourteen ({@code EXP01-sonar} … {@code EXP06-salience-sonar}),
 * the encoders beyond the thesis an experiment can run ({@code EXP02-focus}, {@code EXP05-sonar-sectors},
 * …; {@link Configuration#allWithBeyondThesis()}), and every configuration of the experiments of a
 * catalogue of one's own ({@link #of(Experiments)}). Ids are compared without regard to case.
 *
 * <p>{@code make(id, profile)} builds what a run of that configuration trains on: the agent
 * {@link ExperimentConfig#agentSpec} makes of the profile's parameters ({@link Profile#config()},
 * the rewards included), without its Q-learner; a body of its own in the experiment's scene as a
 * run simulates it ({@link io.github.conaim.experiment.Protocol#runScene}); the run's action limit
 * ({@link io.github.conaim.experiment.Protocol#maxActions()}, 700 under every profile) as
 * {@link EnvSpec#maxEpisodeSteps()}. Without a profile, {@link Profile#DEFAULT}. The
 * {@link EnvSpec}'s metadata: {@code experiment}, {@code mode}, {@code scene}, {@code thesis}
 * (whether the configuration is one of the thesis's fourteen), {@code attentive},
 * {@code cycle_period_ms}, {@code render_modes} ({@code [rgb_array]}) and {@code render_fps}.
 *
 * <pre>{@code
 * Environment env = Environments.make("EXP02-focus");
 * VectorEnvironment envs = Environments.makeVector("EXP02-salience", 8);
 * Environment mine = Environments.of(Experiments.thesis().with(myExperiment)).make("MINE-sonar");
 * }</pre>
 * An unknown id is refused with the known ids listed.
 */
public final class Environments {

    private static final Environments THESIS = new Environments(Experiments.thesis());

    private final Experiments catalogue;
    private final Map<String, Configuration> byId;

    private Environments(Experiments catalogue) {
        this.catalogue = Objects.requireNonNull(catalogue, "catalogue");
        Map<String, Configuration> m = new LinkedHashMap<>();
        for (Experiment e : catalogue.all()) {
            for (NamedEncoder mode : e.modes()) {
                m.putIfAbsent(key(e.name() + "-" + mode.slug()), new Configuration(e, mode));
            }
            for (StateMode mode : StateMode.values()) {
                if (Configuration.beyondThesisFor(e, mode)) {
                    m.putIfAbsent(key(e.name() + "-" + mode.slug()), new Configuration(e, mode));
                }
            }
        }
        this.byId = m;
    }

    private static String key(String id) {
        return id.trim().toUpperCase(Locale.ROOT);
    }

    /** @return the registry of the thesis's experiments */
    public static Environments thesis() {
        return THESIS;
    }

    /**
     * @param catalogue experiments, e.g. {@code Experiments.thesis().with(mine)}
     * @return the registry of every configuration of its experiments
     */
    public static Environments of(Experiments catalogue) {
        return new Environments(catalogue);
    }

    /**
     * {@code thesis().environment(id, Profile.DEFAULT)}.
     *
     * @param id a configuration's id, e.g. {@code EXP02-focus}
     * @return a new environment, to reset before stepping
     * @throws IllegalArgumentException listing the known ids if {@code id} is not one
     */
    public static Environment make(String id) {
        return THESIS.environment(id, Profile.DEFAULT);
    }

    /**
     * {@code thesis().environment(id, profile)}.
     *
     * @param id      a configuration's id
     * @param profile the parameter profile
     * @return a new environment
     * @throws IllegalArgumentException listing the known ids if {@code id} is not one
     */
    public static Environment make(String id, Profile profile) {
        return THESIS.environment(id, profile);
    }

    /**
     * {@code thesis().vector(id, Profile.DEFAULT, n, VectorEnvironment.defaultThreads(n))}.
     *
     * @param id a configuration's id
     * @param n  how many environments, at least 1
     * @return the vector environment, as {@link #vector}
     * @throws IllegalArgumentException listing the known ids if {@code id} is not one
     */
    public static VectorEnvironment makeVector(String id, int n) {
        return THESIS.vector(id, Profile.DEFAULT, n, VectorEnvironment.defaultThreads(n));
    }

    /** @return every known id, in the catalogue's order (the thesis's as {@link Configuration#allWithBeyondThesis()}) */
    public List<String> ids() {
        List<String> out = new ArrayList<>();
        for (Configuration c : byId.values()) {
            out.add(c.slug());
        }
        return out;
    }

    /** @return the catalogue the ids come from */
    public Experiments catalogue() {
        return catalogue;
    }

    /**
     * @param id a configuration's id, any case
     * @return its configuration
     * @throws IllegalArgumentException listing the known ids if {@code id} is not one
     */
    public Configuration configuration(String id) {
        Objects.requireNonNull(id, "id");
        Configuration c = byId.get(key(id));
        if (c == null) {
            throw new IllegalArgumentException("unknown environment id '" + id + "'; known: " + String.join(", ", ids()));
        }
        return c;
    }

    /**
     * @param id      a configuration's id
     * @param profile the parameter profile
     * @return what {@link #environment(String, Profile)} makes, described
     * @throws IllegalArgumentException listing the known ids if {@code id} is not one
     */
    public EnvSpec spec(String id, Profile profile) {
        Configuration c = configuration(id);
        ExperimentConfig params = Objects.requireNonNull(profile, "profile").config(c);
        Scene scene = params.protocol().runScene(c.experiment().loadScene());
        return spec(c, profile, params, scene);
    }

    private static EnvSpec spec(Configuration c, Profile profile, ExperimentConfig params, Scene scene) {
        Map<String, Object> meta = new LinkedHashMap<>();
        meta.put("experiment", c.experiment().name());
        meta.put("mode", c.mode().slug());
        meta.put("scene", scene.name());
        meta.put("thesis", c.thesis());
        meta.put("attentive", c.experiment().attentive());
        int period = params.protocol().cyclePeriodMs();
        meta.put("cycle_period_ms", period);
        meta.put("render_modes", List.of("rgb_array"));
        meta.put("render_fps", 1000.0 / period);
        return new EnvSpec(c.slug(), profile.name(), params.protocol().maxActions(), meta);
    }

    /**
     * Makes the environment a run of the configuration trains on (see the class comment).
     *
     * @param id      a configuration's id
     * @param profile the parameter profile
     * @return a new environment with a body and world of its own
     * @throws IllegalArgumentException listing the known ids if {@code id} is not one
     */
    public Environment environment(String id, Profile profile) {
        Configuration c = configuration(id);
        ExperimentConfig params = Objects.requireNonNull(profile, "profile").config(c);
        Scene scene = params.protocol().runScene(c.experiment().loadScene());
        return build(c, params, scene, spec(c, profile, params, scene));
    }

    private static Environment build(Configuration c, ExperimentConfig params, Scene scene, EnvSpec spec) {
        return LearningAgent.builder(params.agentSpec(c), SimOutsideCommunication.of(scene)).buildEnvironment(spec);
    }

    /**
     * Makes {@code n} environments of one id, each with a body and world of its own, the scene
     * loaded once.
     *
     * @param id       a configuration's id
     * @param profile  the parameter profile
     * @param n        how many, at least 1
     * @param threads  the pool's size, at least 1
     * @return the vector environment, to reset before stepping
     * @throws IllegalArgumentException listing the known ids if {@code id} is not one
     */
    public VectorEnvironment vector(String id, Profile profile, int n, int threads) {
        return vector(id, profile, n, threads, AutoReset.DEFAULT);
    }

    /**
     * As {@link #vector(String, Profile, int, int)}, with an auto-reset mode.
     *
     * @param id        a configuration's id
     * @param profile   the parameter profile
     * @param n         how many, at least 1
     * @param threads   the pool's size, at least 1
     * @param autoReset what a step does to an environment whose episode ended
     * @return the vector environment, to reset before stepping
     * @throws IllegalArgumentException listing the known ids if {@code id} is not one
     */
    public VectorEnvironment vector(String id, Profile profile, int n, int threads,
            AutoReset autoReset) {
        Configuration c = configuration(id);
        ExperimentConfig params = Objects.requireNonNull(profile, "profile").config(c);
        Scene scene = params.protocol().runScene(c.experiment().loadScene());
        EnvSpec spec = spec(c, profile, params, scene);
        return VectorEnvironment.of(n, threads, autoReset, i -> build(c, params, scene, spec));
    }
}

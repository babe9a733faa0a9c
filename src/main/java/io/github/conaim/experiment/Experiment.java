package io.github.conaim.experiment;

import io.github.conaim.agent.BehaviourFactory;
import io.github.conaim.agent.Sense;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.NamedEncoder;
import io.github.conaim.learning.StateMode;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneLoader;
import java.util.ArrayList;
import java.util.Collections;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import java.util.regex.Pattern;

/**
 * A learning experiment as a value: its scene, and the agent it trains, without the numbers
 * (whether it attends, its senses, the state modes it is run with, its actions and the behaviours
 * of actions beyond the thesis's six). The numbers, the learner's, the rewards' and the
 * protocol's, are an {@link ExperimentConfig}, so that one experiment runs under every profile;
 * {@link ExperimentConfig#agentSpec(Configuration)} joins the two into an
 * {@link io.github.conaim.agent.AgentSpec}.
 *
 * <p>The thesis's six (§7.5, SPEC §7) are the constants {@link #EXP01} to {@link #EXP06}
 * ({@link #thesis()}): EXP01–EXP03 in the static scene, EXP04–EXP06 in the dynamic one with a
 * Braitenberg robot. An experiment of one's own is built with {@link #builder(String)}, in Java,
 * or read from a JSON definition ({@link ExperimentJson}); {@link Experiments} is a catalogue
 * that the runs, sweeps and the command line look names up in:
 *
 * <pre>{@code
 * Experiment bump = Experiment.builder("BUMP01")
 *         .scene("static")
 *         .modes(StateMode.SONAR_NEAREST)
 *         .actions(ActionSet.of(Action.MOVE_FORWARD, Action.TURN_LEFT, Action.TURN_RIGHT))
 *         .senses(new Sense.Sonar(), new Sense.Touch())
 *         .baseline(Experiment.EXP01)
 *         .build();
 * Experiments catalogue = Experiments.thesis().with(bump);
 * }</pre>
 *
 * <p>Two experiments are equal when their names are: a catalogue holds one of each name.
 */
public final class Experiment {

    private static final Pattern NAME = Pattern.compile("[A-Za-z][A-Za-z0-9_]{0,39}");

    /** Non-attentive agent exploring the static scene over its sonars. */
    public static final Experiment EXP01 = thesis("EXP01", "static", false, ActionSet.NON_ATTENTIVE, null);
    /** Attentive agent that may rotate towards the winner, static scene. */
    public static final Experiment EXP02 = thesis("EXP02", "static", true, ActionSet.GO_TO_SALIENCE, EXP01);
    /** Attentive agent that may rotate away from the winner, static scene. */
    public static final Experiment EXP03 = thesis("EXP03", "static", true, ActionSet.KEEP_AWAY, EXP01);
    /** As EXP01 in the dynamic scene. */
    public static final Experiment EXP04 = thesis("EXP04", "dynamic", false, ActionSet.NON_ATTENTIVE, null);
    /** As EXP02 in the dynamic scene. */
    public static final Experiment EXP05 = thesis("EXP05", "dynamic", true, ActionSet.GO_TO_SALIENCE, EXP04);
    /** As EXP03 in the dynamic scene. */
    public static final Experiment EXP06 = thesis("EXP06", "dynamic", true, ActionSet.KEEP_AWAY, EXP04);

    private static final List<Experiment> THESIS = List.of(EXP01, EXP02, EXP03, EXP04, EXP05, EXP06);

    /** The kinds of agent of SPEC §7, and one for an attentive agent of one's own. */
    public enum Agent {
        /** No attention: the sonars are its whole world. */
        NON_ATTENTIVE,
        /** Attentive, rewarded for exploring, may turn towards the salient. */
        GO_TO_SALIENCE,
        /** Attentive, rewarded for exploring, may turn away from the salient. */
        KEEP_AWAY,
        /** Attentive, with neither of the thesis's rotations (beyond the thesis). */
        ATTENTIVE
    }

    private final String name;
    private final String scene;
    private final boolean attentive;
    private final List<NamedEncoder> modes;
    private final ActionSet actions;
    private final List<Sense> senses;
    private final Map<String, BehaviourFactory> behaviours;
    private final Experiment baseline;
    private final boolean thesis;

    private Experiment(Builder b, boolean thesis) {
        this.name = b.name;
        this.scene = Objects.requireNonNull(b.scene, "scene");
        this.attentive = b.attentive;
        this.actions = Objects.requireNonNull(b.actions, "actions");
        this.modes = List.copyOf(b.modes);
        this.senses = b.senses == null ? Sense.defaults(attentive) : List.copyOf(b.senses);
        this.behaviours = Collections.unmodifiableMap(new LinkedHashMap<>(b.behaviours));
        this.baseline = b.baseline;
        this.thesis = thesis;
        check();
    }

    private static Experiment thesis(String name, String scene, boolean attentive, ActionSet actions,
            Experiment baseline) {
        Builder b = builder(name).scene(scene).attentive(attentive).actions(actions);
        b.modes = attentive ? List.of(StateMode.SALIENCE, StateMode.SONAR, StateMode.SALIENCE_SONAR)
                : List.of(StateMode.SONAR);
        b.baseline = baseline;
        return new Experiment(b, true);
    }

    private void check() {
        if (scene.isBlank()) {
            throw new IllegalArgumentException("experiment " + name + ": the scene is blank");
        }
        if (modes.isEmpty()) {
            throw new IllegalArgumentException("experiment " + name + ": no state mode");
        }
        if (new HashSet<>(modes).size() != modes.size()) {
            throw new IllegalArgumentException("experiment " + name + ": a state mode is listed twice in " + modes);
        }
        Set<String> modeNames = new HashSet<>();
        for (NamedEncoder m : modes) {
            if (!modeNames.add(m.name())) {
                throw new IllegalArgumentException("experiment " + name + ": two state modes are named " + m.name());
            }
            if (!attentive && m.needsAttention()) {
                throw new IllegalArgumentException("experiment " + name + ": mode " + m
                        + " needs the attention pathway, and the agent is not attentive");
            }
        }
        Set<String> senseNames = new HashSet<>();
        for (Sense s : senses) {
            if (!senseNames.add(s.name())) {
                throw new IllegalArgumentException("experiment " + name + ": the sense " + s.name() + " is listed twice");
            }
        }
        if (!senseNames.contains("sonar") || attentive && !senseNames.contains("laser")) {
            throw new IllegalArgumentException("experiment " + name + ": the senses " + senseNames + " lack "
                    + (senseNames.contains("sonar") ? "laser, which the attention pathway reads"
                    : "sonar, which the learner's state reads"));
        }
        Set<String> names = new HashSet<>();
        for (Action a : actions.asList()) {
            names.add(a.name());
            if (!attentive && a.needsWinner()) {
                throw new IllegalArgumentException("experiment " + name + ": action " + a.name()
                        + " needs the attentional winner, and the agent is not attentive");
            }
        }
        for (String a : behaviours.keySet()) {
            if (!names.contains(a)) {
                throw new IllegalArgumentException("experiment " + name + ": a behaviour is given for " + a
                        + ", which is not one of its actions " + actions);
            }
        }
        if (baseline != null && baseline.attentive) {
            throw new IllegalArgumentException("experiment " + name + ": the baseline " + baseline.name
                    + " is attentive; a baseline is a non-attentive experiment");
        }
    }

    /**
     * @param name letters, digits and underscores, starting with a letter, at most 40 characters
     *             (it names the results' folders, {@code NAME-mode})
     * @return a builder of an experiment of one's own: the static scene, non-attentive, the sonar
     *         mode, EXP01's actions, the thesis's senses, no baseline
     * @throws IllegalArgumentException if the name is not of that form
     */
    public static Builder builder(String name) {
        return new Builder(name);
    }

    /** @return a builder holding this experiment's values, to derive another one by another name */
    public Builder toBuilder(String newName) {
        Builder b = new Builder(newName).scene(scene).attentive(attentive).actions(actions);
        if (!senses.equals(Sense.defaults(attentive))) {
            b.senses(senses); // the thesis's senses follow attentive(...) in the copy too
        }
        b.modes = modes;
        b.behaviours.putAll(behaviours);
        b.baseline = baseline;
        return b;
    }

    /** @return the thesis's six experiments, EXP01 to EXP06 */
    public static List<Experiment> thesis() {
        return THESIS;
    }

    /** @return the name, e.g. {@code EXP02} */
    public String name() {
        return name;
    }

    /** @return whether this is one of the thesis's six */
    public boolean isThesis() {
        return thesis;
    }

    /** @return the scene: a standard scene's name under {@code scenes/}, or a scene file's path */
    public String scene() {
        return scene;
    }

    /**
     * @return the scene, loaded: the thesis's from {@code scenes/}, one's own's by
     *         {@link SceneLoader#resolve} (a file, else a standard scene by name)
     * @throws io.github.conaim.sim.scene.SceneException if there is no such scene or it is invalid
     */
    public Scene loadScene() {
        return thesis ? new SceneLoader().loadStandard(scene) : new SceneLoader().resolve(scene);
    }

    /** @return the agent kind */
    public Agent agent() {
        if (!attentive) {
            return Agent.NON_ATTENTIVE;
        }
        if (actions.contains(Action.ROTATE_TOWARDS_WINNER)) {
            return Agent.GO_TO_SALIENCE;
        }
        return actions.contains(Action.ROTATE_AWAY_FROM_WINNER) ? Agent.KEEP_AWAY : Agent.ATTENTIVE;
    }

    /** @return whether the agent runs the attention pathway */
    public boolean attentive() {
        return attentive;
    }

    /**
     * @return the state modes this experiment is run with, the first its default: built-in
     *         {@link StateMode}s or encoders of one's own ({@link NamedEncoder#of})
     */
    public List<NamedEncoder> modes() {
        return modes;
    }

    /** @return the actions the learner chooses from */
    public ActionSet actions() {
        return actions;
    }

    /** @return the agent's senses, in installation order */
    public List<Sense> senses() {
        return senses;
    }

    /** @return the behaviours of the actions that are not the thesis's six, by action name */
    public Map<String, BehaviourFactory> behaviours() {
        return behaviours;
    }

    /**
     * @return the non-attentive experiment this one is compared with: for the thesis's, the
     *         non-attentive experiment of the same scene (the thesis's baseline column); a
     *         non-attentive experiment is its own; an attentive one of one's own may have none
     */
    public Experiment baseline() {
        return baseline == null && !attentive ? this : baseline;
    }

    /**
     * Parses one of the thesis's: {@code "EXP02"}, {@code "exp2"} or {@code "2"}.
     *
     * @throws IllegalArgumentException naming the known ids
     */
    public static Experiment parse(String text) {
        String t = text.trim().toUpperCase(Locale.ROOT).replace("EXP", "");
        try {
            int n = Integer.parseInt(t);
            if (n >= 1 && n <= THESIS.size()) {
                return THESIS.get(n - 1);
            }
        } catch (NumberFormatException ignored) {
            // fall through to the error
        }
        throw new IllegalArgumentException("unknown experiment '" + text + "'; known: EXP01..EXP06");
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Experiment e && e.name.equals(name);
    }

    @Override
    public int hashCode() {
        return name.hashCode();
    }

    @Override
    public String toString() {
        return name;
    }

    /** Builds an {@link Experiment} of one's own; every value is checked by {@link #build()}. */
    public static final class Builder {
        private final String name;
        private String scene = "static";
        private boolean attentive;
        private List<NamedEncoder> modes = List.of(StateMode.SONAR);
        private ActionSet actions = ActionSet.NON_ATTENTIVE;
        private List<Sense> senses;
        private final Map<String, BehaviourFactory> behaviours = new LinkedHashMap<>();
        private Experiment baseline;

        private Builder(String name) {
            Objects.requireNonNull(name, "name");
            if (!NAME.matcher(name).matches()) {
                throw new IllegalArgumentException("an experiment's name is letters, digits and underscores,"
                        + " starting with a letter, at most 40 characters; got '" + name + "'");
            }
            this.name = name;
        }

        /** @param s a standard scene's name, or a scene file's path; @return this builder */
        public Builder scene(String s) {
            this.scene = Objects.requireNonNull(s, "scene");
            return this;
        }

        /**
         * @param a whether the agent runs the attention pathway; the senses, unless given, follow
         *          ({@link Sense#defaults(boolean)})
         * @return this builder
         */
        public Builder attentive(boolean a) {
            this.attentive = a;
            return this;
        }

        /**
         * @param m the state modes, the first the default: built-in {@link StateMode}s or encoders of
         *          one's own ({@link NamedEncoder#of}), names unique
         * @return this builder
         */
        public Builder modes(NamedEncoder... m) {
            this.modes = List.of(m);
            return this;
        }

        /** @param a the actions, in Q-table order; @return this builder */
        public Builder actions(ActionSet a) {
            this.actions = Objects.requireNonNull(a, "actions");
            return this;
        }

        /** @param s the senses, in installation order; @return this builder */
        public Builder senses(List<Sense> s) {
            this.senses = new ArrayList<>(s);
            return this;
        }

        /** @param s the senses, in installation order; @return this builder */
        public Builder senses(Sense... s) {
            return senses(List.of(s));
        }

        /**
         * @param action  one of the actions
         * @param factory makes its behaviour codelet (needed for an action that is not the thesis's)
         * @return this builder
         */
        public Builder behaviour(Action action, BehaviourFactory factory) {
            behaviours.put(Objects.requireNonNull(action, "action").name(), Objects.requireNonNull(factory, "factory"));
            return this;
        }

        /** @param b the non-attentive experiment it is compared with, or null; @return this builder */
        public Builder baseline(Experiment b) {
            this.baseline = b;
            return this;
        }

        /**
         * @return the experiment
         * @throws IllegalArgumentException naming the experiment and what is wrong
         */
        public Experiment build() {
            return new Experiment(this, false);
        }
    }
}

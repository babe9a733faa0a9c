package io.github.conaim.experiment;

import io.github.conaim.learning.LearnerSemantics;
import io.github.conaim.learning.NamedEncoder;
import io.github.conaim.learning.StateMode;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;

/**
 * Named sets of the parameters the thesis leaves open (docs/resolutions.md says which value each
 * profile takes and why).
 * <ul>
 *   <li>{@link #TASK}: study 4's picks (docs/studies/4-task/), the default: {@link #ATTENTIVE}'s
 *       values with a progress reward, the textbook learner for an attentive agent and CST's for a
 *       non-attentive one ({@link #config(Configuration)}); its default modes are the study's picks, focus for an attentive experiment and sonar-nearest for a
 *       non-attentive one ({@link #defaultMode});</li>
 *   <li>{@link #SPEC}: the SPEC's resolutions, kept reproducible: the standard learner, turns at
 *       (0, 2) rad/s, |ω| ≤ 2 rad/s, collision reward 0;</li>
 *   <li>{@link #THESIS}: the confirmatory study's pick among the settings without a factor beyond
 *       the thesis (docs/study-2-protocol.md, docs/sensitivity-2.md): CST 1.6's {@code QLearning},
 *       which the thesis used, with turns in place and the wheels' own rotation limit;</li>
 *   <li>{@link #ATTENTIVE}: the same study's pick with the factors beyond the thesis allowed, for
 *       the attentional encoders: γ 0.99 and a novelty term, rewards that pay only for driving
 *       forward, collision −50;</li>
 *   <li>{@link #ATTENTIVE_TOP_DOWN}: {@link #ATTENTIVE} with a top-down map towards the most free
 *       space (beyond the thesis, an exploratory follow-up);</li>
 *   <li>{@link #THESIS_CODE}: {@link #THESIS} with the group's public code's settings (docs/resolutions.md,
 *       "What the thesis's code did");</li>
 *   <li>{@link #CST_THESIS} and {@link #CALIBRATED}: the profiles of the first learning study,
 *       deprecated in favour of {@link #THESIS}; they keep their values so that their runs
 *       reproduce ({@link #deprecation()}).</li>
 * </ul>
 * Every profile tests the learned policy: greedy ({@code testEpsilon} 0) on a frozen table, except
 * the deprecated {@link #CALIBRATED}, which tests with ε 0.05 on a learning table, and
 * {@link #THESIS_CODE}, which tests as the group's code did, with CST's {@code e} 0.1 (ε 0.9).
 */
public enum Profile {

    /** The SPEC's values. */
    SPEC(Map.of(), null),
    /**
     * Setting t4 of the confirmatory study, its rule's first among the thesis's settings: the CST
     * learner (e = 1 − ε), turns in place at ±4 rad/s, |ω| ≤ 7.07 rad/s, the thesis's rewards and
     * γ, no collision reward.
     */
    THESIS(thesisPick(), null),
    /**
     * Setting t7 of the confirmatory study, its rule's first for the attentional encoders (beyond
     * the thesis): the CST learner, turns in place at ±4 rad/s, |ω| ≤ 7.07 rad/s, γ 0.99, rewards
     * forward 1, turn 0, do nothing −0.1, collision −50, and 2 for each new 0.25 m cell.
     */
    ATTENTIVE(attentivePick(), null),
    /**
     * {@link #ATTENTIVE} with the top-down map towards the most free space at weight 1 (beyond the
     * thesis; an exploratory follow-up of the confirmatory study, selected on seeds 1–5 in
     * docs/study-topdown.md and run on the held-out seeds 101–110 in docs/study-topdown-heldout.md).
     */
    ATTENTIVE_TOP_DOWN(plus(attentivePick(), Map.of("topDownWeight", 1.0)), null),
    /** CST's learner, otherwise the thesis's stated values (and the SPEC's where it states none). */
    CST_THESIS(Map.of("learner", LearnerSemantics.CST.name()),
            "profile 'cst-thesis' is deprecated: use 'thesis' (the confirmatory study's pick); 'cst-thesis' keeps"
                    + " its values so that its runs reproduce"),
    /**
     * Setting t55-p3 of the first learning study, the first by its pre-registered rule
     * (docs/sensitivity.md): the CST learner with e = ε, turns in place at ±4 rad/s, |ω| ≤ 7.07
     * rad/s, collision reward −10, 200 ms cycles, and tests with ε = 0.05 on a table that keeps
     * learning.
     */
    CALIBRATED(Map.of("learner", LearnerSemantics.CST.name(),
            "cstEMeaning", "GREEDY_IS_EPSILON",
            "turnLeftWheels", new double[] {-4, 4},
            "turnRightWheels", new double[] {4, -4},
            "rotateMaxAngularSpeed", 7.07,
            "rewardCollision", -10.0,
            "cyclePeriodMs", 200,
            "testEpsilon", 0.05,
            "testLearning", true),
            "profile 'calibrated' is deprecated: use 'thesis' (the confirmatory study's pick); 'calibrated' keeps"
                    + " the first study's pick so that its runs reproduce, and tests with ε 0.05 on a learning table"),
    /**
     * {@link #THESIS} with every difference of the group's public code set as that code has it
     * (docs/resolutions.md, "What the thesis's code did"): F1 as the rarity N/count in integer
     * division, a sonar with nothing in range read as 0 and ignored by F1, the laser rounded to
     * 0.01 m, the winner over the whole 50-map buffer, τS 1 ms, τM 20 ms, σ 500; CST's
     * {@code QLearning} with its own defaults ({@code e} 0.1 for the greedy action, never set, in
     * training and in the tests; γ 0.1; b 0.95), every pair recorded at 0 from the start.
     */
    THESIS_CODE(plus(thesisPick(), thesisCode()), null),
    /**
     * Study 4's pick for the attentive agent, selected on seeds 1–10 by the task score and confirmed
     * on 20 held-out seeds (docs/studies/4-task/): {@link #ATTENTIVE}'s values with the textbook
     * learner (ε 0.95 → 0 over training) and a reward of 20 per metre moved forward (beyond the
     * thesis); a non-attentive agent keeps CST's learner, the study's non-attentive pick
     * ({@link #config(Configuration)}).
     */
    TASK(plus(attentivePick(), Map.of("learner", LearnerSemantics.STANDARD.name(), "rewardProgress", 20.0)), null);

    /** The profile every command that trains or drives uses when none is given. */
    public static final Profile DEFAULT = TASK;

    /**
     * The profiles a plain {@code reproduce} runs, side by side: the default, the thesis's, the SPEC's
     * and the group's code's.
     */
    public static final List<Profile> MAIN_JOB = List.of(TASK, THESIS, SPEC, THESIS_CODE);

    /** Setting t4 of the confirmatory study: the CST learner, turns in place, the wheels' rotation limit. */
    private static Map<String, Object> thesisPick() {
        return Map.of("learner", LearnerSemantics.CST.name(),
                "turnLeftWheels", new double[] {-4, 4},
                "turnRightWheels", new double[] {4, -4},
                "rotateMaxAngularSpeed", 7.07);
    }

    /**
     * The group's code's settings, each a field of its own, so that a study can set them one at a time
     * ({@link #thesisCode()}'s keys, in this order).
     */
    public static Map<String, Object> thesisCode() {
        Map<String, Object> m = new java.util.LinkedHashMap<>();
        m.put("directionScore", "CODE_RARITY");
        m.put("sonarNoDetection", "ZERO");
        m.put("laserRounding", "CENTIMETRE");
        m.put("winnerScope", "BUFFER");
        m.put("iorTauSMs", 1.0);
        m.put("iorTauMMs", 20.0);
        m.put("iorSigma", 500.0);
        m.put("gamma", 0.1);
        m.put("epsilonStart", 0.9);
        m.put("epsilonEnd", 0.9);
        m.put("testEpsilon", 0.9);
        m.put("cstPrefill", true);
        return java.util.Collections.unmodifiableMap(m);
    }

    /** Setting t7: t4's values, γ 0.99, forward-only rewards, collision −50 and the novelty term. */
    private static Map<String, Object> attentivePick() {
        return plus(thesisPick(), Map.of("gamma", 0.99,
                "rewardTurn", 0.0,
                "rewardDoNothing", -0.1,
                "rewardCollision", -50.0,
                "rewardNovelty", 2.0));
    }

    private static Map<String, Object> plus(Map<String, Object> a, Map<String, Object> b) {
        Map<String, Object> out = new java.util.LinkedHashMap<>(a);
        out.putAll(b);
        return java.util.Collections.unmodifiableMap(out);
    }

    private final Map<String, Object> overrides;
    private final String deprecation;

    Profile(Map<String, Object> overrides, String deprecation) {
        this.overrides = overrides;
        this.deprecation = deprecation;
    }

    /**
     * @return the encoders beyond the thesis that a reproduction of this profile runs beside the
     *         thesis's three, for every attentive experiment: {@link StateMode#FOCUS} for the
     *         attentive profiles, none for the others
     */
    public List<StateMode> encodersBeyondThesis() {
        return this == ATTENTIVE || this == ATTENTIVE_TOP_DOWN ? List.of(StateMode.FOCUS)
                : this == TASK ? List.of(StateMode.FOCUS, StateMode.SONAR_NEAREST) : List.of();
    }

    /**
     * @param e an experiment
     * @return the mode a command runs when none is given: under {@link #TASK}, study 4's picks
     *         (focus for an attentive experiment, sonar-nearest for a non-attentive one) when the
     *         experiment can run them; otherwise the experiment's first mode
     */
    public NamedEncoder defaultMode(Experiment e) {
        if (this == TASK) {
            StateMode pick = e.attentive() ? StateMode.FOCUS : StateMode.SONAR_NEAREST;
            if (e.modes().contains(pick) || (e.isThesis() && Configuration.beyondThesisFor(e, pick))) {
                return pick;
            }
        }
        return e.modes().get(0);
    }

    /**
     * @param base the configurations chosen (the thesis's 14, or those of some experiments)
     * @return {@code base}, then for each experiment among them the configurations of
     *         {@link #encodersBeyondThesis()} it can run ({@link Configuration#beyondThesisFor})
     */
    public List<Configuration> configurations(List<Configuration> base) {
        List<Configuration> out = new java.util.ArrayList<>(base);
        for (StateMode m : encodersBeyondThesis()) {
            for (Experiment e : base.stream().map(Configuration::experiment).distinct().toList()) {
                if (Configuration.beyondThesisFor(e, m) && (this != TASK || defaultMode(e) == m)) {
                    out.add(new Configuration(e, m));
                }
            }
        }
        return List.copyOf(out);
    }

    /** @return the line to show when the profile is chosen, if it is deprecated */
    public Optional<String> deprecation() {
        return Optional.ofNullable(deprecation);
    }

    /** @return the fields this profile changes from the SPEC's defaults */
    public Map<String, Object> overrides() {
        return overrides;
    }

    /** @return the parameters of this profile (for {@link #TASK}, those of its attentive agents) */
    public ExperimentConfig config() {
        return ExperimentConfig.defaults().with(overrides, "profile " + label());
    }

    /** What {@link #TASK} changes for a non-attentive agent: study 4's non-attentive pick keeps CST's learner. */
    private static final Map<String, Object> TASK_NON_ATTENTIVE = Map.of("learner", LearnerSemantics.CST.name());

    /**
     * @param c a configuration
     * @return the parameters this profile runs {@code c} with: {@link #config()}, except that under
     *         {@link #TASK} a non-attentive agent keeps CST's learner, study 4's non-attentive pick
     *         (docs/studies/4-task/); the other profiles hold one set of parameters for every
     *         configuration
     */
    public ExperimentConfig config(Configuration c) {
        if (this == TASK && !c.experiment().attentive()) {
            return config().with(TASK_NON_ATTENTIVE, "profile " + label() + " (a non-attentive agent)");
        }
        return config();
    }

    /** @return the command-line name: {@code spec}, {@code thesis}, {@code attentive}, {@code attentive-top-down}, … */
    public String label() {
        return name().toLowerCase(Locale.ROOT).replace('_', '-');
    }

    /**
     * The fields of a run's scale rather than of its agent: how long it trains and tests, how often it
     * writes a checkpoint, the window of its curves. {@code --quick}, {@code --episodes} and
     * {@code --test-runs} change them, so {@link #differences} ignores them.
     */
    public static final List<String> SCALE_FIELDS = List.of("episodes", "testRuns", "checkpointEvery", "windowSize");

    /**
     * @param name a folder's name
     * @return the profile whose {@link #label()} it is exactly ({@code spec}, {@code thesis},
     *         {@code attentive}, {@code cst-thesis}, {@code calibrated}), if any
     */
    public static Optional<Profile> ofLabel(String name) {
        for (Profile p : values()) {
            if (p.label().equals(name)) {
                return Optional.of(p);
            }
        }
        return Optional.empty();
    }

    /**
     * How a run's stored parameters differ from this profile's, as the configuration uses them: both
     * sides are normalised by {@link ExperimentConfig#effectiveFor} (fields the configuration's agent
     * never reads are put back to their defaults) and the {@link #SCALE_FIELDS} are taken from the
     * stored side.
     *
     * @param stored        a run's {@code config.json}
     * @param configuration the run's configuration
     * @return {@code "field: stored vs profile"} per differing field; empty when the run is this profile's
     */
    public List<String> differences(ExperimentConfig stored, Configuration configuration) {
        ExperimentConfig mine = config(configuration).toBuilder()
                .episodes(stored.episodes())
                .testRuns(stored.testRuns())
                .checkpointEvery(stored.protocol().checkpointEvery())
                .windowSize(stored.protocol().windowSize())
                .build("profile " + label());
        return stored.effectiveFor(configuration).differences(mine.effectiveFor(configuration));
    }

    /**
     * @param text a label or constant name, any case
     * @throws IllegalArgumentException naming the known profiles
     */
    public static Profile parse(String text) {
        String t = text.trim().toUpperCase(Locale.ROOT).replace('-', '_');
        for (Profile p : values()) {
            if (p.name().equals(t)) {
                return p;
            }
        }
        throw new IllegalArgumentException("unknown profile '" + text + "'; known: spec, thesis, attentive, attentive-top-down, thesis-code (and the"
                + " deprecated cst-thesis, calibrated)");
    }
}

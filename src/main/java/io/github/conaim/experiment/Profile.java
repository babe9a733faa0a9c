package io.github.conaim.experiment;

import io.github.conaim.learning.LearnerSemantics;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;

/**
 * Named sets of the parameters the thesis leaves open (docs/resolutions.md says which value each
 * profile takes and why).
 * <ul>
 *   <li>{@link #SPEC}: the SPEC's resolutions, kept reproducible: the standard learner, turns at
 *       (0, 2) rad/s, |ω| ≤ 2 rad/s, collision reward 0;</li>
 *   <li>{@link #CST_THESIS}: CST 1.6's {@code QLearning}, which the thesis used, with its options at
 *       CST's code and the thesis text's meaning of ε; every other value as {@code SPEC};</li>
 *   <li>{@link #CALIBRATED}: the setting the learning study's pre-registered rule picked
 *       (docs/study-protocol.md, docs/sensitivity.md).</li>
 * </ul>
 */
public enum Profile {

    /** The SPEC's values. */
    SPEC(Map.of()),
    /** CST's learner, otherwise the thesis's stated values (and the SPEC's where it states none). */
    CST_THESIS(Map.of("learner", LearnerSemantics.CST.name())),
    /**
     * Setting t55-p3 of the learning study, the first by its pre-registered rule (docs/sensitivity.md):
     * the CST learner with e = ε, turns in place at ±4 rad/s, |ω| ≤ 7.07 rad/s, collision reward −10,
     * 200 ms cycles, and tests with ε = 0.05 on a table that keeps learning.
     */
    CALIBRATED(Map.of("learner", LearnerSemantics.CST.name(),
            "cstEMeaning", "GREEDY_IS_EPSILON",
            "turnLeftWheels", new double[] {-4, 4},
            "turnRightWheels", new double[] {4, -4},
            "rotateMaxAngularSpeed", 7.07,
            "rewardCollision", -10.0,
            "cyclePeriodMs", 200,
            "testEpsilon", 0.05,
            "testLearning", true));

    private final Map<String, Object> overrides;

    Profile(Map<String, Object> overrides) {
        this.overrides = overrides;
    }

    /** @return the fields this profile changes from the SPEC's defaults */
    public Map<String, Object> overrides() {
        return overrides;
    }

    /** @return the parameters of this profile */
    public ExperimentConfig config() {
        return ExperimentConfig.defaults().with(overrides, "profile " + label());
    }

    /** @return the command-line name: {@code spec}, {@code cst-thesis}, {@code calibrated} */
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
     * @return the profile whose {@link #label()} it is exactly ({@code spec}, {@code cst-thesis},
     *         {@code calibrated}), if any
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
        ExperimentConfig mine = config().toBuilder()
                .episodes(stored.episodes())
                .testRuns(stored.testRuns())
                .checkpointEvery(stored.checkpointEvery())
                .windowSize(stored.windowSize())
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
        throw new IllegalArgumentException("unknown profile '" + text + "'; known: spec, cst-thesis, calibrated");
    }
}

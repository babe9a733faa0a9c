package io.github.conaim.experiment.piaget;

import com.fasterxml.jackson.annotation.JsonCreator;
import com.fasterxml.jackson.annotation.JsonValue;
import io.github.conaim.agent.AgentSpec;
import io.github.conaim.attention.pioneer.TouchHearingAttention;
import io.github.conaim.behavior.TargetLatch;
import io.github.conaim.core.Mind;
import java.util.List;
import java.util.Locale;
import java.util.Objects;

/**
 * A runnable Piagetian experiment as a value: its name, what it measures, its conditions (each one
 * scene in {@code scenes/}), which of touch and hearing join the salience map, when the rotation
 * fixes its target, and its episodes. Each condition is run with the random agent (substage 1) and
 * the learned agent (substage 2) and measured the same way. The thesis's are the constants
 * {@link #TOUCH}, {@link #SOUND} and {@link #TRACK} ({@link #thesis()}); the constructor makes
 * others. Stored results name an experiment by its {@link #name()}, which {@link #parse} reads back.
 *
 * @param name           the name, e.g. {@code TRACK}: letters, digits and underscores
 * @param metric         what the metric is, in words
 * @param measure        how a cycle is measured
 * @param conditions     the conditions, in report order, at least one
 * @param senses         which of touch and hearing join the salience map, with their weights
 * @param latch          when the rotation's target is fixed
 * @param episodeCycles  cycles per episode, positive
 * @param trainEpisodes  training episodes of a full run, positive
 * @param quickEpisodes  training episodes at reduced scale ({@code --quick}), positive
 */
public record PiagetExperiment(String name, String metric, Measure measure, List<Condition> conditions,
        TouchHearingAttention.Options senses, TargetLatch latch, int episodeCycles, int trainEpisodes,
        int quickEpisodes) implements Comparable<PiagetExperiment> {

    /** Weight of the experiment's own sense in the combined map (F1 and F2 weigh 1). */
    public static final double STIMULUS_WEIGHT = 2.0;
    /** "Looking at" tolerance: heading error at most this, degrees (±15°; Table 5.1 gives no angle). */
    public static final double TOLERANCE_DEG = 15.0;
    /** TOUCH and SOUND: the response window after each stimulus, cycles. */
    public static final int RESPONSE_CYCLES = 20;
    /** Test episodes of a full run. */
    public static final int TEST_EPISODES = 20;
    /** Test episodes at reduced scale. */
    public static final int QUICK_TEST_EPISODES = 5;

    /** How a cycle is measured. */
    public enum Measure {
        /**
         * The heading error towards the latest stimulus, degrees, in the {@value #RESPONSE_CYCLES}
         * cycles after it (lower is better).
         */
        HEADING_ERROR_AFTER_STIMULUS,
        /** Whether the first moving object is within ±{@value #TOLERANCE_DEG}° of the heading. */
        OBJECT_IN_VIEW
    }

    /** Table 5.2 substages 1-2: an external source touches the robot. */
    public static final PiagetExperiment TOUCH = new PiagetExperiment("TOUCH", "heading error after a touch",
            Measure.HEADING_ERROR_AFTER_STIMULUS,
            List.of(new Condition("touch", "touch", "Table 5.2, touch on 8 body parts")),
            new TouchHearingAttention.Options(true, false, STIMULUS_WEIGHT, 1.0,
                    io.github.conaim.sensory.pioneer.TouchHearingFeatureParameters.DEFAULTS),
            TargetLatch.ON_SELECTION_OR_NEW_WINNER, 90, 1000, 60);
    /** Table 5.2 substages 1-2: an external source beeps near the robot. */
    public static final PiagetExperiment SOUND = new PiagetExperiment("SOUND", "heading error after a beep",
            Measure.HEADING_ERROR_AFTER_STIMULUS,
            List.of(new Condition("sound", "sound", "Table 5.2, 4 beepers 1-2 m away")),
            new TouchHearingAttention.Options(false, true, 1.0, STIMULUS_WEIGHT,
                    io.github.conaim.sensory.pioneer.TouchHearingFeatureParameters.DEFAULTS),
            TargetLatch.ON_SELECTION_OR_NEW_WINNER, 120, 1000, 60);
    /** Table 5.1 substages 1-3: keep a moving object in view. */
    public static final PiagetExperiment TRACK = new PiagetExperiment("TRACK",
            "fraction of time the object is within ±15° of the heading", Measure.OBJECT_IN_VIEW, List.of(
            new Condition("s1-slow", "track-s1-slow", "substage 1, 25 cm, slow (0.2 rad/s)"),
            new Condition("s1-fast", "track-s1-fast", "substage 1, 25 cm, fast (3.0 rad/s)"),
            new Condition("s2-medium", "track-s2-medium", "substage 2, 80 cm, medium (0.6 rad/s)"),
            new Condition("s3-medium", "track-s3-medium", "substage 3, 1.5 m, medium (0.6 rad/s)")),
            TouchHearingAttention.Options.OFF, TargetLatch.EVERY_CYCLE, 150, 500, 30);

    private static final List<PiagetExperiment> THESIS = List.of(TOUCH, SOUND, TRACK);

    /**
     * One condition: a scene.
     *
     * @param id          short id, e.g. {@code s1-fast}
     * @param scene       the scene's name in {@code scenes/}
     * @param description what it is
     */
    public record Condition(String id, String scene, String description) {
    }

    /** @throws IllegalArgumentException naming the value out of range */
    public PiagetExperiment {
        Objects.requireNonNull(name, "name");
        if (!name.matches("[A-Za-z][A-Za-z0-9_]*")) {
            throw new IllegalArgumentException("a Piagetian experiment's name is letters, digits and underscores, got '"
                    + name + "'");
        }
        Objects.requireNonNull(metric, "metric");
        Objects.requireNonNull(measure, "measure");
        conditions = List.copyOf(conditions);
        if (conditions.isEmpty()) {
            throw new IllegalArgumentException("Piagetian experiment " + name + ": no condition");
        }
        Objects.requireNonNull(senses, "senses");
        Objects.requireNonNull(latch, "latch");
        if (episodeCycles < 1 || trainEpisodes < 1 || quickEpisodes < 1) {
            throw new IllegalArgumentException("Piagetian experiment " + name + ": cycles per episode and the training"
                    + " episodes must be positive, got " + episodeCycles + ", " + trainEpisodes + ", " + quickEpisodes);
        }
    }

    /** @return the thesis's three: TOUCH, SOUND, TRACK */
    public static List<PiagetExperiment> thesis() {
        return THESIS;
    }

    /** @return the name, as stored results name the experiment */
    @JsonValue
    @Override
    public String name() {
        return name;
    }

    /** @return whether the metric is a heading error (lower is better) rather than a fraction in view */
    public boolean headingError() {
        return measure == Measure.HEADING_ERROR_AFTER_STIMULUS;
    }

    /**
     * @param quick reduced scale (tests, {@code --quick})
     * @return the default parameters
     */
    public PiagetParameters defaults(boolean quick) {
        return new PiagetParameters(AgentSpec.Learner.THESIS, quick ? quickEpisodes : trainEpisodes,
                quick ? QUICK_TEST_EPISODES : TEST_EPISODES, episodeCycles, Mind.DEFAULT_CYCLE_PERIOD_MS);
    }

    /**
     * @param name a name, any case
     * @return the thesis's experiment of that name
     * @throws IllegalArgumentException naming the known ones
     */
    @JsonCreator
    public static PiagetExperiment parse(String name) {
        for (PiagetExperiment e : THESIS) {
            if (e.name.equals(name.trim().toUpperCase(Locale.ROOT))) {
                return e;
            }
        }
        throw new IllegalArgumentException("unknown Piagetian experiment '" + name + "' (TOUCH, SOUND or TRACK)");
    }

    /** The thesis's in their order (TOUCH, SOUND, TRACK), then others by name. */
    @Override
    public int compareTo(PiagetExperiment o) {
        int a = THESIS.indexOf(this);
        int b = THESIS.indexOf(o);
        a = a < 0 ? Integer.MAX_VALUE : a;
        b = b < 0 ? Integer.MAX_VALUE : b;
        return a != b ? Integer.compare(a, b) : name.compareTo(o.name);
    }

    @Override
    public String toString() {
        return name;
    }
}

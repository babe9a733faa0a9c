package io.github.conaim.experiment.piaget;

import io.github.conaim.agent.AgentSpec;
import io.github.conaim.attention.pioneer.TouchHearingAttention;
import io.github.conaim.behavior.TargetLatch;
import io.github.conaim.core.Mind;
import java.util.List;
import java.util.Locale;

/**
 * The runnable Piagetian experiments and their conditions. Each condition is one scene
 * in {@code scenes/}; each is run with the random agent (substage 1) and the learned agent
 * (substage 2) and measured the same way.
 */
public enum PiagetExperiment {

    /** Table 5.2 substages 1-2: an external source touches the robot. */
    TOUCH("heading error after a touch", List.of(new Condition("touch", "touch", "Table 5.2, touch on 8 body parts")),
            new TouchHearingAttention.Options(true, false, PiagetExperiment.STIMULUS_WEIGHT, 1.0,
                    io.github.conaim.sensory.pioneer.TouchHearingFeatureParameters.DEFAULTS),
            TargetLatch.ON_SELECTION_OR_NEW_WINNER, 90),
    /** Table 5.2 substages 1-2: an external source beeps near the robot. */
    SOUND("heading error after a beep", List.of(new Condition("sound", "sound", "Table 5.2, 4 beepers 1-2 m away")),
            new TouchHearingAttention.Options(false, true, 1.0, PiagetExperiment.STIMULUS_WEIGHT,
                    io.github.conaim.sensory.pioneer.TouchHearingFeatureParameters.DEFAULTS),
            TargetLatch.ON_SELECTION_OR_NEW_WINNER, 120),
    /** Table 5.1 substages 1-3: keep a moving object in view. */
    TRACK("fraction of time the object is within ±15° of the heading", List.of(
            new Condition("s1-slow", "track-s1-slow", "substage 1, 25 cm, slow (0.2 rad/s)"),
            new Condition("s1-fast", "track-s1-fast", "substage 1, 25 cm, fast (3.0 rad/s)"),
            new Condition("s2-medium", "track-s2-medium", "substage 2, 80 cm, medium (0.6 rad/s)"),
            new Condition("s3-medium", "track-s3-medium", "substage 3, 1.5 m, medium (0.6 rad/s)")),
            TouchHearingAttention.Options.OFF, TargetLatch.EVERY_CYCLE, 150);

    /** Weight of the experiment's own sense in the combined map (F1 and F2 weigh 1). */
    public static final double STIMULUS_WEIGHT = 2.0;
    /** "Looking at" tolerance: heading error at most this, degrees (±15°; Table 5.1 gives no angle). */
    public static final double TOLERANCE_DEG = 15.0;
    /** TOUCH and SOUND: the response window after each stimulus, cycles. */
    public static final int RESPONSE_CYCLES = 20;

    /**
     * One condition: a scene.
     *
     * @param id          short id, e.g. {@code s1-fast}
     * @param scene       the scene's name in {@code scenes/}
     * @param description what it is
     */
    public record Condition(String id, String scene, String description) {
    }

    private final String metric;
    private final List<Condition> conditions;
    private final TouchHearingAttention.Options senses;
    private final TargetLatch latch;
    private final int episodeCycles;

    PiagetExperiment(String metric, List<Condition> conditions, TouchHearingAttention.Options senses, TargetLatch latch,
            int episodeCycles) {
        this.metric = metric;
        this.conditions = conditions;
        this.senses = senses;
        this.latch = latch;
        this.episodeCycles = episodeCycles;
    }

    /** @return the metric's description */
    public String metric() {
        return metric;
    }

    /** @return the conditions, in report order */
    public List<Condition> conditions() {
        return conditions;
    }

    /** @return which of touch and hearing join the salience map */
    public TouchHearingAttention.Options senses() {
        return senses;
    }

    /** @return when the rotation's target is fixed */
    public TargetLatch latch() {
        return latch;
    }

    /** @return whether the metric is a heading error (lower is better) rather than a fraction in view */
    public boolean headingError() {
        return this != TRACK;
    }

    /**
     * @param quick reduced scale (tests, {@code --quick})
     * @return the default parameters
     */
    public PiagetParameters defaults(boolean quick) {
        int train = this == TRACK ? 500 : 1000;
        int test = 20;
        if (quick) {
            train = this == TRACK ? 30 : 60;
            test = 5;
        }
        return new PiagetParameters(AgentSpec.Learner.THESIS, train, test, episodeCycles, Mind.DEFAULT_CYCLE_PERIOD_MS);
    }

    /**
     * @param name a name, any case
     * @return the experiment
     * @throws IllegalArgumentException naming the known ones
     */
    public static PiagetExperiment parse(String name) {
        try {
            return valueOf(name.trim().toUpperCase(Locale.ROOT));
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("unknown Piagetian experiment '" + name + "' (TOUCH, SOUND or TRACK)");
        }
    }
}

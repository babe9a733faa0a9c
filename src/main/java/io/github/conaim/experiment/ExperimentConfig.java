package io.github.conaim.experiment;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.github.conaim.agent.AgentSpec;
import io.github.conaim.attention.IorParameters;
import io.github.conaim.attention.WinnerScope;
import io.github.conaim.attention.pioneer.AttentionParameters;
import io.github.conaim.attention.pioneer.TopDownParameters;
import io.github.conaim.behavior.TargetLatch;
import io.github.conaim.behavior.WheelCommand;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.CstOptions;
import io.github.conaim.learning.LearnerSemantics;
import io.github.conaim.learning.StateDiscretiser;
import io.github.conaim.learning.StateMode;
import io.github.conaim.sensory.pioneer.DirectionScore;
import io.github.conaim.sensory.pioneer.ReadingConvention;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Objects;

/**
 * Every parameter of a learning run, with the defaults of SPEC §6–§7, as an immutable value: the
 * run's {@link Protocol} and the typed parameter records of an {@link AgentSpec} (its
 * {@link AgentSpec.Learner learner} with its {@link AgentSpec.Exploration exploration}, its
 * {@link AgentSpec.Rewards rewards}, {@link AgentSpec.Wheels wheels} and
 * {@link AgentSpec.Rotation rotation}, and its {@link AttentionParameters attention}'s direction
 * score, top-down weight and the group's code's settings). {@link #agentSpec} joins them with an experiment.
 *
 * <p>JSON is its edge, the flat {@code config.json} whose fields {@link ConfigField#ALL} lists:
 * {@link #parse}, {@link #load} and {@link #with(Map, String)} read it (missing fields keep their
 * defaults, unknown fields and values of the wrong type are errors) and {@link #toJson()} writes
 * it, the enums by their names. In Java, {@link #toBuilder()} and {@link Builder} make modified
 * copies, field by field as the JSON names them:
 *
 * <pre>{@code
 * ExperimentConfig p = ExperimentConfig.defaults().toBuilder().episodes(300).rewardCollision(-1).build();
 * }</pre>
 *
 * <p>Every instance is valid: {@link Builder#build(String)} checks every field's range and throws
 * an error that names the source, the field and the value.
 */
public final class ExperimentConfig {

    private static final ObjectMapper JSON = ExperimentConfigJson.JSON;

    /**
     * The largest valid rotate speed ({@link AgentSpec.Rotation#maxAngularSpeed()}), rad/s: the
     * body's angular speed with the wheels at ∓12 rad/s is 12 · 0.0975 / 0.1655 ≈ 7.0695, rounded up
     * here (the drive clamps the wheels at 12 rad/s anyway).
     */
    public static final double MAX_ANGULAR_SPEED = 7.07;

    /** The largest top-down weight ({@link ConfigField#TOP_DOWN_WEIGHT}): the bottom-up maps' weights are 1 each. */
    public static final double MAX_TOP_DOWN_WEIGHT = 100.0;

    /** The fields that only the test runs read: a training checkpoint holds nothing of them. */
    public static final List<String> TEST_FIELDS = ConfigField.ALL.stream().filter(ConfigField::testOnly)
            .map(ConfigField::name).toList();

    /** Names the parameters in errors when no file or option gave them. */
    private static final String PARAMETERS = "parameters";

    private static final ExperimentConfig DEFAULTS = new ExperimentConfig(Protocol.THESIS, AgentSpec.Learner.THESIS,
            AgentSpec.Rewards.THESIS, AgentSpec.Wheels.THESIS, AgentSpec.Rotation.THESIS,
            attention(DirectionScore.AGREEMENT, 0.0));

    private final Protocol protocol;
    private final AgentSpec.Learner learner;
    private final AgentSpec.Rewards rewards;
    private final AgentSpec.Wheels wheels;
    private final AgentSpec.Rotation rotation;
    private final AttentionParameters attention;

    /** The parameters of these records, valid: {@link ConfigField#assemble} and {@link #effectiveFor} make them. */
    ExperimentConfig(Protocol protocol, AgentSpec.Learner learner, AgentSpec.Rewards rewards,
            AgentSpec.Wheels wheels, AgentSpec.Rotation rotation, AttentionParameters attention) {
        this.protocol = protocol;
        this.learner = learner;
        this.rewards = rewards;
        this.wheels = wheels;
        this.rotation = rotation;
        this.attention = attention;
    }

    /**
     * The parameters of these typed parts, checked as a {@code config.json} is ({@link ConfigField}'s
     * ranges: e.g. τ at most 20, rewards within ±10⁶, wheel speeds within the wheels' limit).
     *
     * @param protocol  the run's protocol
     * @param learner   the learner, with its exploration
     * @param rewards   eq. 7.3's rewards and the novelty term
     * @param wheels    the fixed-wheel actions' speeds
     * @param rotation  the rotate behaviours' controller and latch
     * @param attention the attention pathway's parameters: SPEC §5's, but for the direction score and
     *                  the top-down map towards free space
     * @return the parameters
     * @throws IllegalArgumentException naming the field and the value out of range, or the attention
     *                                  parameters a run does not set
     */
    public static ExperimentConfig of(Protocol protocol, AgentSpec.Learner learner, AgentSpec.Rewards rewards,
            AgentSpec.Wheels wheels, AgentSpec.Rotation rotation, AttentionParameters attention) {
        AttentionParameters kept = attention(attention.features().directionScore(), topDownWeight(attention),
                attention.ior(), attention.winnerScope(), attention.features().readings());
        if (!kept.equals(attention)) {
            throw new IllegalArgumentException("a run's parameters hold only the attention pathway's direction score and"
                    + " top-down map (fields 'directionScore', 'topDownWeight') and the group's code's settings (fields"
                    + " 'iorTauSMs', 'iorTauMMs', 'iorSigma', 'winnerScope', 'sonarNoDetection', 'laserRounding',"
                    + " 'laserOrder'); the rest is SPEC §5's, got " + attention);
        }
        ExperimentConfig parts = new ExperimentConfig(java.util.Objects.requireNonNull(protocol, "protocol"),
                java.util.Objects.requireNonNull(learner, "learner"), java.util.Objects.requireNonNull(rewards, "rewards"),
                java.util.Objects.requireNonNull(wheels, "wheels"), java.util.Objects.requireNonNull(rotation, "rotation"),
                kept);
        return parts.toBuilder().build(PARAMETERS);
    }

    /** @return the configuration with every default */
    public static ExperimentConfig defaults() {
        return DEFAULTS;
    }

    /** @return a builder that starts from every default */
    public static Builder builder() {
        return new Builder(DEFAULTS);
    }

    /** @return a builder that starts from these parameters */
    public Builder toBuilder() {
        return new Builder(this);
    }

    /** @return the run's protocol: episodes, test runs, checkpoints, windows, start clearance, cycle period */
    public Protocol protocol() {
        return protocol;
    }

    /**
     * @return the Q-learner's parameters and its exploration ε: training ε from
     *         {@code epsilonStart} to {@code epsilonEnd} over the run's {@link Protocol#episodes()},
     *         {@code testEpsilon} in the tests; the CST options are read only by the CST learner
     */
    public AgentSpec.Learner learner() {
        return learner;
    }

    /** @return the reward of each executed action (eq. 7.3) and the novelty term */
    public AgentSpec.Rewards rewards() {
        return rewards;
    }

    /** @return the wheel speeds of the fixed-wheel actions */
    public AgentSpec.Wheels wheels() {
        return wheels;
    }

    /** @return the rotate behaviours' controller limit and latch */
    public AgentSpec.Rotation rotation() {
        return rotation;
    }

    /**
     * @return the attention pathway's parameters: the defaults with these parameters' direction
     *         score and top-down map (towards the most free space, or none)
     */
    public AttentionParameters attention() {
        return attention;
    }

    /** @return training episodes, {@link Protocol#episodes()} */
    public int episodes() {
        return protocol.episodes();
    }

    /** @return test runs after training, {@link Protocol#testRuns()} */
    public int testRuns() {
        return protocol.testRuns();
    }

    /** @return the top-down weight of {@code a}: its top-down map's, 0 when it has none */
    static double topDownWeight(AttentionParameters a) {
        return a.topDown().enabled() ? a.topDown().weight() : 0.0;
    }

    /** @return the default attention with this direction score and a top-down map of this weight (0: none) */
    static AttentionParameters attention(DirectionScore score, double topDownWeight) {
        return AttentionParameters.DEFAULTS.withDirectionScore(score).withTopDown(topDownWeight > 0
                ? TopDownParameters.towardsFreeSpace(topDownWeight) : TopDownParameters.OFF);
    }

    /**
     * @return the default attention with this direction score, top-down map (0: none), course of a
     *         winner (its times SPEC §5's, only τS, τM and σ taken), winner scope and reading convention
     */
    static AttentionParameters attention(DirectionScore score, double topDownWeight, IorParameters ior,
            WinnerScope scope, ReadingConvention readings) {
        IorParameters d = IorParameters.DEFAULTS;
        return attention(score, topDownWeight).withReadings(readings).withWinnerScope(scope)
                .withIor(new IorParameters(d.preMs(), d.excitationMs(), d.inhibitionMs(), ior.tauSMs(), ior.tauMMs(),
                        ior.sigma()));
    }

    /**
     * Reads a configuration file.
     *
     * @throws IllegalArgumentException naming the file, the field and the value
     */
    public static ExperimentConfig load(Path file) {
        return parse(ExperimentConfigJson.read(file), file.toString());
    }

    /**
     * Reads a configuration file over a base: the file's fields replace the base's.
     *
     * @throws IllegalArgumentException naming the file, the field and the value
     */
    public static ExperimentConfig load(Path file, ExperimentConfig base) {
        return ExperimentConfigJson.load(file, base);
    }

    /**
     * Parses a configuration from JSON text.
     *
     * @param source names the text in errors (a file name)
     * @throws IllegalArgumentException naming the source, the field and the value
     */
    public static ExperimentConfig parse(String text, String source) {
        return ExperimentConfigJson.parse(text, source);
    }

    /**
     * The parameters in which this configuration and {@code other} differ.
     *
     * @return one entry per field, {@code "episodes: 3 vs 5"} (this value, then the other's), in field
     *         order; empty when they are equal
     */
    public List<String> differences(ExperimentConfig other) {
        return differences(other, false);
    }

    /**
     * The differences that matter to training: {@link #differences} without the {@link #TEST_FIELDS},
     * which a training checkpoint does not depend on.
     */
    public List<String> trainingDifferences(ExperimentConfig other) {
        return differences(other, true);
    }

    private List<String> differences(ExperimentConfig other, boolean training) {
        List<String> out = new ArrayList<>();
        for (ConfigField<?> f : ConfigField.ALL) {
            JsonNode a = ExperimentConfigJson.node(f.get(this));
            JsonNode b = ExperimentConfigJson.node(f.get(other));
            if (!a.equals(b) && !(training && f.testOnly())) {
                out.add(f.name() + ": " + a + " vs " + b);
            }
        }
        return out;
    }

    /**
     * A copy with some fields replaced, as a JSON object of fields would replace them in a file.
     *
     * @param overrides field values, as JSON would hold them (enums may also be given by name);
     *                  unknown fields and wrong types are errors, as in {@link #parse}
     * @param source    names the overrides in errors
     * @return the validated copy
     * @throws IllegalArgumentException naming the source, the field and the value
     */
    public ExperimentConfig with(Map<String, Object> overrides, String source) {
        ObjectNode tree = ExperimentConfigJson.tree(this);
        for (Map.Entry<String, Object> e : overrides.entrySet()) {
            tree.set(e.getKey(), JSON.valueToTree(e.getValue()));
        }
        return parse(tree.toString(), source);
    }

    /**
     * These parameters as {@code configuration} uses them: the parts its agent never reads are put
     * back to their defaults (a non-attentive agent's rotate controller and attention but its sonar
     * rule, an attentive agent's turn wheels, the salience scaling of the sonar mode, the CST options
     * of the standard learner), so that two parameter sets that make the same agent compare equal.
     *
     * @return the normalised parameters
     */
    public ExperimentConfig effectiveFor(Configuration configuration) {
        ExperimentConfig d = DEFAULTS;
        ActionSet actions = configuration.experiment().actions();
        boolean rotates = actions.contains(Action.ROTATE_TOWARDS_WINNER)
                || actions.contains(Action.ROTATE_AWAY_FROM_WINNER);
        AgentSpec.Wheels w = new AgentSpec.Wheels(wheels.forward(),
                actions.contains(Action.TURN_LEFT) ? wheels.turnLeft() : d.wheels.turnLeft(),
                actions.contains(Action.TURN_RIGHT) ? wheels.turnRight() : d.wheels.turnRight());
        AgentSpec.Learner l = learner;
        if (configuration.mode() != StateMode.SALIENCE && configuration.mode() != StateMode.SALIENCE_SONAR) {
            l = new AgentSpec.Learner(l.semantics(), l.cst(), l.alpha(), l.gamma(), l.tau(), l.lambda(),
                    d.learner.salienceScaling(), l.exploration(), l.standard());
        }
        if (l.semantics() == LearnerSemantics.STANDARD) {
            l = l.withSemantics(l.semantics(), d.learner.cst());
        }
        return new ExperimentConfig(protocol, l, rewards, w, rotates ? rotation : d.rotation,
                configuration.experiment().attentive() ? attention : d.attention.withReadings(
                        ReadingConvention.SPEC.withSonar(attention.features().readings().sonar())));
    }

    /**
     * The agent these parameters describe for a configuration: the experiment's senses, actions and
     * behaviours, the configuration's state mode, these parameter records. Its mind steps the period
     * of the body it is built on: for a run, the world of {@link Protocol#runScene},
     * {@link Protocol#cyclePeriodMs()}. Its learner's exploration is {@link #learner()}'s
     * {@link AgentSpec.Exploration}; the number of training episodes is the run's,
     * {@link Protocol#episodes()}.
     *
     * @return the typed, validated spec
     */
    public AgentSpec agentSpec(Configuration configuration) {
        Experiment exp = configuration.experiment();
        return new AgentSpec(exp.attentive(), configuration.mode(), exp.actions(), learner, rewards, wheels, rotation,
                attention, exp.senses(), exp.behaviours());
    }

    /**
     * @return this configuration as indented JSON: every field of the first format, and the later
     *         ones ({@link ConfigField#later()}) where they differ from their defaults
     */
    public String toJson() {
        ObjectNode tree = ExperimentConfigJson.tree(this);
        for (ConfigField<?> f : ConfigField.ALL) {
            if (f.later() && tree.get(f.name()).equals(ExperimentConfigJson.node(f.defaultValue()))) {
                tree.remove(f.name());
            }
        }
        try {
            return JSON.writeValueAsString(tree);
        } catch (JsonProcessingException e) {
            throw new IllegalStateException("cannot serialise the configuration", e);
        }
    }

    /** @return whether {@code o} holds the same parameters (doubles compared as {@link Double#equals}) */
    @Override
    public boolean equals(Object o) {
        return o instanceof ExperimentConfig c && protocol.equals(c.protocol) && learner.equals(c.learner)
                && rewards.equals(c.rewards) && wheels.equals(c.wheels) && rotation.equals(c.rotation)
                && attention.equals(c.attention);
    }

    @Override
    public int hashCode() {
        return Objects.hash(protocol, learner, rewards, wheels, rotation, attention);
    }

    /** @return every field as one line of JSON */
    @Override
    public String toString() {
        return ExperimentConfigJson.tree(this).toString();
    }

    /**
     * The parameters being put together, field by field as {@code config.json} names them
     * ({@link ConfigField}): starts from the defaults or from a configuration
     * ({@link ExperimentConfig#toBuilder()}); each setter replaces one field; {@link #build(String)}
     * checks them all and assembles the typed records.
     */
    public static final class Builder {

        private final Object[] values = new Object[ConfigField.ALL.size()];

        private Builder(ExperimentConfig c) {
            for (ConfigField<?> f : ConfigField.ALL) {
                values[f.index()] = f.get(c);
            }
        }

        /** Sets a field, checked when built (the JSON readers use it): {@code set(ConfigField.Q_INIT, 100.0)}. */
        public <T> Builder set(ConfigField<T> f, T v) {
            values[f.index()] = v;
            return this;
        }

        /** @see ConfigField#EPISODES */
        public Builder episodes(int v) {
            return set(ConfigField.EPISODES, v);
        }

        /** @see ConfigField#MAX_ACTIONS */
        public Builder maxActions(int v) {
            return set(ConfigField.MAX_ACTIONS, v);
        }

        /** @see ConfigField#TEST_RUNS */
        public Builder testRuns(int v) {
            return set(ConfigField.TEST_RUNS, v);
        }

        /** @see ConfigField#TEST_MAX_ACTIONS */
        public Builder testMaxActions(int v) {
            return set(ConfigField.TEST_MAX_ACTIONS, v);
        }

        /** @see ConfigField#ALPHA */
        public Builder alpha(double v) {
            return set(ConfigField.ALPHA, v);
        }

        /** @see ConfigField#GAMMA */
        public Builder gamma(double v) {
            return set(ConfigField.GAMMA, v);
        }

        /** @see ConfigField#EPSILON_START */
        public Builder epsilonStart(double v) {
            return set(ConfigField.EPSILON_START, v);
        }

        /** @see ConfigField#EPSILON_END */
        public Builder epsilonEnd(double v) {
            return set(ConfigField.EPSILON_END, v);
        }

        /** @see ConfigField#TAU */
        public Builder tau(int v) {
            return set(ConfigField.TAU, v);
        }

        /** @see ConfigField#LAMBDA */
        public Builder lambda(double v) {
            return set(ConfigField.LAMBDA, v);
        }

        /** @see ConfigField#REWARD_FORWARD */
        public Builder rewardForward(double v) {
            return set(ConfigField.REWARD_FORWARD, v);
        }

        /** @see ConfigField#REWARD_TURN */
        public Builder rewardTurn(double v) {
            return set(ConfigField.REWARD_TURN, v);
        }

        /** @see ConfigField#REWARD_DO_NOTHING */
        public Builder rewardDoNothing(double v) {
            return set(ConfigField.REWARD_DO_NOTHING, v);
        }

        /** @see ConfigField#REWARD_COLLISION */
        public Builder rewardCollision(double v) {
            return set(ConfigField.REWARD_COLLISION, v);
        }

        /** @see ConfigField#CYCLE_PERIOD_MS */
        public Builder cyclePeriodMs(int v) {
            return set(ConfigField.CYCLE_PERIOD_MS, v);
        }

        /** @see ConfigField#CHECKPOINT_EVERY */
        public Builder checkpointEvery(int v) {
            return set(ConfigField.CHECKPOINT_EVERY, v);
        }

        /** @see ConfigField#WINDOW_SIZE */
        public Builder windowSize(int v) {
            return set(ConfigField.WINDOW_SIZE, v);
        }

        /** @see ConfigField#DIRECTION_SCORE */
        public Builder directionScore(DirectionScore v) {
            return set(ConfigField.DIRECTION_SCORE, v);
        }

        /** @see ConfigField#MIN_START_CLEARANCE */
        public Builder minStartClearance(double v) {
            return set(ConfigField.MIN_START_CLEARANCE, v);
        }

        /** @see ConfigField#FORWARD_WHEELS */
        public Builder forwardWheels(double left, double right) {
            return set(ConfigField.FORWARD_WHEELS, new double[] {left, right});
        }

        /** @see ConfigField#FORWARD_WHEELS */
        public Builder forwardWheels(WheelCommand w) {
            return forwardWheels(w.left(), w.right());
        }

        /** @see ConfigField#TURN_LEFT_WHEELS */
        public Builder turnLeftWheels(double left, double right) {
            return set(ConfigField.TURN_LEFT_WHEELS, new double[] {left, right});
        }

        /** @see ConfigField#TURN_LEFT_WHEELS */
        public Builder turnLeftWheels(WheelCommand w) {
            return turnLeftWheels(w.left(), w.right());
        }

        /** @see ConfigField#TURN_RIGHT_WHEELS */
        public Builder turnRightWheels(double left, double right) {
            return set(ConfigField.TURN_RIGHT_WHEELS, new double[] {left, right});
        }

        /** @see ConfigField#TURN_RIGHT_WHEELS */
        public Builder turnRightWheels(WheelCommand w) {
            return turnRightWheels(w.left(), w.right());
        }

        /** @see ConfigField#ROTATE_LATCH */
        public Builder rotateLatch(TargetLatch v) {
            return set(ConfigField.ROTATE_LATCH, v);
        }

        /** @see ConfigField#ROTATE_MAX_ANGULAR_SPEED */
        public Builder rotateMaxAngularSpeed(double v) {
            return set(ConfigField.ROTATE_MAX_ANGULAR_SPEED, v);
        }

        /** @see ConfigField#LEARNER */
        public Builder learner(LearnerSemantics v) {
            return set(ConfigField.LEARNER, v);
        }

        /** @see ConfigField#CST_E_MEANING */
        public Builder cstEMeaning(CstOptions.EMeaning v) {
            return set(ConfigField.CST_E_MEANING, v);
        }

        /** @see ConfigField#CST_REWARD_ALIGNMENT */
        public Builder cstRewardAlignment(CstOptions.RewardAlignment v) {
            return set(ConfigField.CST_REWARD_ALIGNMENT, v);
        }

        /** @see ConfigField#CST_PREFILL */
        public Builder cstPrefill(boolean v) {
            return set(ConfigField.CST_PREFILL, v);
        }

        /** @see ConfigField#CST_TIE_ORDER */
        public Builder cstTieOrder(CstOptions.TieOrder v) {
            return set(ConfigField.CST_TIE_ORDER, v);
        }

        /** @see ConfigField#CST_STICKINESS */
        public Builder cstStickiness(double v) {
            return set(ConfigField.CST_STICKINESS, v);
        }

        /** @see ConfigField#SALIENCE_SCALING */
        public Builder salienceScaling(StateDiscretiser.SalienceScaling v) {
            return set(ConfigField.SALIENCE_SCALING, v);
        }

        /** @see ConfigField#TEST_EPSILON */
        public Builder testEpsilon(double v) {
            return set(ConfigField.TEST_EPSILON, v);
        }

        /** @see ConfigField#TEST_LEARNING */
        public Builder testLearning(boolean v) {
            return set(ConfigField.TEST_LEARNING, v);
        }

        /** @see ConfigField#REWARD_NOVELTY */
        public Builder rewardNovelty(double v) {
            return set(ConfigField.REWARD_NOVELTY, v);
        }

        /** @see ConfigField#TOP_DOWN_WEIGHT */
        public Builder topDownWeight(double v) {
            return set(ConfigField.TOP_DOWN_WEIGHT, v);
        }

        /**
         * @return the parameters
         * @throws IllegalArgumentException naming "parameters", the field and the value, if a value is out of range
         */
        public ExperimentConfig build() {
            return build(PARAMETERS);
        }

        /**
         * Checks every field (the protocol's first, then the rest in {@link ConfigField#ALL}'s order)
         * and assembles the typed records from them.
         *
         * @param source names the parameters in errors (a file name, "command line")
         * @return the parameters
         * @throws IllegalArgumentException naming the source, the field and the value, if a value is out of range
         */
        public ExperimentConfig build(String source) {
            return ConfigField.assemble(values.clone(), source);
        }
    }
}

/*
 * size-limit exemption: a flat, immutable value of the ~36 parameters of config.json, each with its
 * field, documented accessor and builder setter in the order the JSON writes them; its JSON
 * reading and its checks live in ExperimentConfigJson and ExperimentConfigChecks.
 */
package io.github.conaim.experiment;

import static io.github.conaim.experiment.ExperimentConfigChecks.bad;
import static io.github.conaim.experiment.ExperimentConfigChecks.nonNegative;
import static io.github.conaim.experiment.ExperimentConfigChecks.notNull;
import static io.github.conaim.experiment.ExperimentConfigChecks.positive;
import static io.github.conaim.experiment.ExperimentConfigChecks.range;
import static io.github.conaim.experiment.ExperimentConfigChecks.reward;
import static io.github.conaim.experiment.ExperimentConfigChecks.unit;
import static io.github.conaim.experiment.ExperimentConfigChecks.wheels;

import com.fasterxml.jackson.annotation.JsonAutoDetect;
import com.fasterxml.jackson.annotation.JsonPropertyOrder;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.github.conaim.agent.AgentSpec;
import io.github.conaim.attention.pioneer.AttentionParameters;
import io.github.conaim.attention.pioneer.TopDownParameters;
import io.github.conaim.behavior.TargetLatch;
import io.github.conaim.behavior.WheelCommand;
import io.github.conaim.core.Mind;
import io.github.conaim.core.io.JsonMessages;
import io.github.conaim.core.io.MemoryBudget;
import io.github.conaim.core.io.Range;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.CstOptions;
import io.github.conaim.learning.LearnerSemantics;
import io.github.conaim.learning.StateDiscretiser;
import io.github.conaim.learning.StateMode;
import io.github.conaim.sensory.pioneer.DirectionScore;
import io.github.conaim.sim.PioneerWorld;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.WorldSettings;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Every parameter of a learning run, with the defaults of SPEC §6–§7, as an immutable value.
 *
 * <p>JSON is its edge: {@link #parse}, {@link #load} and {@link #with(Map, String)} read it (missing
 * fields keep their defaults, unknown fields and values of the wrong type are errors) and
 * {@link #toJson()} writes it, the enums by their names. In Java, {@link #toBuilder()} and
 * {@link Builder} make modified copies:
 *
 * <pre>{@code
 * ExperimentConfig p = ExperimentConfig.defaults().toBuilder().episodes(300).rewardCollision(-1).build();
 * }</pre>
 *
 * <p>Every instance is valid: {@link Builder#build(String)} checks every parameter's range and
 * throws an error that names the source, the field and the value. {@link #agentSpec} turns the
 * parameters into the typed {@link AgentSpec} of one configuration's agent.
 */
@JsonAutoDetect(fieldVisibility = JsonAutoDetect.Visibility.ANY, getterVisibility = JsonAutoDetect.Visibility.NONE,
        isGetterVisibility = JsonAutoDetect.Visibility.NONE, setterVisibility = JsonAutoDetect.Visibility.NONE,
        creatorVisibility = JsonAutoDetect.Visibility.NONE)
@JsonPropertyOrder(alphabetic = false)
public final class ExperimentConfig {

    private static final ObjectMapper JSON = ExperimentConfigJson.JSON;

    private static final Logger LOG = LoggerFactory.getLogger(ExperimentConfig.class);

    /**
     * Fields added after the first results format. {@link #toJson()} writes each only when it
     * differs from its default, so configurations that do not use them serialise as before and
     * stored runs stay byte-identical; a missing field reads as its default.
     */
    private static final List<String> LATER_FIELDS = List.of("rotateMaxAngularSpeed", "learner", "cstEMeaning",
            "cstRewardAlignment", "cstPrefill", "cstTieOrder", "cstStickiness", "salienceScaling", "testEpsilon",
            "testLearning", "rewardNovelty", "topDownWeight");

    /** The fields that only the test runs read: a training checkpoint holds nothing of them. */
    public static final List<String> TEST_FIELDS = List.of("testRuns", "testMaxActions", "testEpsilon", "testLearning");

    /**
     * The largest valid {@link #rotateMaxAngularSpeed()}, rad/s: the body's angular speed with the
     * wheels at ∓12 rad/s is 12 · 0.0975 / 0.1655 ≈ 7.0695, rounded up here (the drive clamps the
     * wheels at 12 rad/s anyway).
     */
    public static final double MAX_ANGULAR_SPEED = 7.07;

    /** The largest {@link #topDownWeight()}: the bottom-up maps' weights are 1 each. */
    public static final double MAX_TOP_DOWN_WEIGHT = 100.0;

    /** Names the parameters in errors when no file or option gave them. */
    private static final String PARAMETERS = "parameters";

    // The JSON fields, in the order toJson() writes them.
    private final int episodes;
    private final int maxActions;
    private final int testRuns;
    private final int testMaxActions;
    private final double alpha;
    private final double gamma;
    private final double epsilonStart;
    private final double epsilonEnd;
    private final int tau;
    private final double lambda;
    private final double rewardForward;
    private final double rewardTurn;
    private final double rewardDoNothing;
    private final double rewardCollision;
    private final int cyclePeriodMs;
    private final int checkpointEvery;
    private final int windowSize;
    private final DirectionScore directionScore;
    private final double minStartClearance;
    private final double[] forwardWheels;
    private final double[] turnLeftWheels;
    private final double[] turnRightWheels;
    private final TargetLatch rotateLatch;
    private final double rotateMaxAngularSpeed;
    private final LearnerSemantics learner;
    private final CstOptions.EMeaning cstEMeaning;
    private final CstOptions.RewardAlignment cstRewardAlignment;
    private final boolean cstPrefill;
    private final CstOptions.TieOrder cstTieOrder;
    private final double cstStickiness;
    private final StateDiscretiser.SalienceScaling salienceScaling;
    private final double testEpsilon;
    private final boolean testLearning;
    private final double rewardNovelty;
    private final double topDownWeight;

    private static final ExperimentConfig DEFAULTS = new Builder().build("the defaults");

    private ExperimentConfig(Builder b, String source) {
        this.episodes = b.episodes;
        this.maxActions = b.maxActions;
        this.testRuns = b.testRuns;
        this.testMaxActions = b.testMaxActions;
        this.alpha = b.alpha;
        this.gamma = b.gamma;
        this.epsilonStart = b.epsilonStart;
        this.epsilonEnd = b.epsilonEnd;
        this.tau = b.tau;
        this.lambda = b.lambda;
        this.rewardForward = b.rewardForward;
        this.rewardTurn = b.rewardTurn;
        this.rewardDoNothing = b.rewardDoNothing;
        this.rewardCollision = b.rewardCollision;
        this.cyclePeriodMs = b.cyclePeriodMs;
        this.checkpointEvery = b.checkpointEvery;
        this.windowSize = b.windowSize;
        this.directionScore = b.directionScore;
        this.minStartClearance = b.minStartClearance;
        this.forwardWheels = b.forwardWheels == null ? null : b.forwardWheels.clone();
        this.turnLeftWheels = b.turnLeftWheels == null ? null : b.turnLeftWheels.clone();
        this.turnRightWheels = b.turnRightWheels == null ? null : b.turnRightWheels.clone();
        this.rotateLatch = b.rotateLatch;
        this.rotateMaxAngularSpeed = b.rotateMaxAngularSpeed;
        this.learner = b.learner;
        this.cstEMeaning = b.cstEMeaning;
        this.cstRewardAlignment = b.cstRewardAlignment;
        this.cstPrefill = b.cstPrefill;
        this.cstTieOrder = b.cstTieOrder;
        this.cstStickiness = b.cstStickiness;
        this.salienceScaling = b.salienceScaling;
        this.testEpsilon = b.testEpsilon;
        this.testLearning = b.testLearning;
        this.rewardNovelty = b.rewardNovelty;
        this.topDownWeight = b.topDownWeight;
        validate(source);
    }

    /** @return the configuration with every default */
    public static ExperimentConfig defaults() {
        return DEFAULTS;
    }

    /** @return a builder that starts from every default */
    public static Builder builder() {
        return new Builder();
    }

    /** @return a builder that starts from these parameters */
    public Builder toBuilder() {
        return new Builder(this);
    }

    /** Training episodes (§7.5: 1000); 0 tests an untrained agent. */
    public int episodes() {
        return episodes;
    }

    /** Most actions per training episode (§7.5: 700). */
    public int maxActions() {
        return maxActions;
    }

    /** Test runs after training (SPEC §6: 3). */
    public int testRuns() {
        return testRuns;
    }

    /** Most actions per test run (SPEC §6: 3000). */
    public int testMaxActions() {
        return testMaxActions;
    }

    /** Learning rate α. */
    public double alpha() {
        return alpha;
    }

    /** Discount γ. */
    public double gamma() {
        return gamma;
    }

    /**
     * ε at the first training episode; it decays linearly to {@link #epsilonEnd()} at the last
     * (the spec's {@link AgentSpec.Exploration}, SPEC §6: {@link AgentSpec.Exploration#THESIS}).
     */
    public double epsilonStart() {
        return epsilonStart;
    }

    /** ε at the last training episode. */
    public double epsilonEnd() {
        return epsilonEnd;
    }

    /** Discretisation levels τ of eq. 7.1. */
    public int tau() {
        return tau;
    }

    /** Level width λ of eq. 7.1. */
    public double lambda() {
        return lambda;
    }

    /** Reward of moving forward (eq. 7.3). */
    public double rewardForward() {
        return rewardForward;
    }

    /** Reward of any turn or rotation. */
    public double rewardTurn() {
        return rewardTurn;
    }

    /** Reward of doing nothing. */
    public double rewardDoNothing() {
        return rewardDoNothing;
    }

    /** Reward of the step that collides (replaces the action's reward). */
    public double rewardCollision() {
        return rewardCollision;
    }

    /**
     * Simulated milliseconds per cognitive cycle (one action per cycle; SPEC §1: 100). A run sets
     * it on its scene's world ({@link #runScene}); the body that world simulates steps that period,
     * and the agent's mind takes it from the body.
     */
    public int cyclePeriodMs() {
        return cyclePeriodMs;
    }

    /**
     * The scene as a run with these parameters simulates it: one cycle of the world is
     * {@link #cyclePeriodMs()} (the scene's sub-step count and noise are kept). Without this the
     * mind's clock, which times the attentional course, and the physics would disagree.
     *
     * @return {@code scene}, or a copy with this cycle period
     * @throws IllegalArgumentException naming this field if the scene's sub-steps would be too long
     */
    public Scene runScene(Scene scene) {
        WorldSettings w = scene.world();
        if (w.cyclePeriodMs() == cyclePeriodMs) {
            return scene;
        }
        LOG.info("{}: a cycle of the world is {} ms, as in the parameters (the scene says {} ms)", scene.name(),
                cyclePeriodMs, w.cyclePeriodMs());
        String steps = WorldSettings.subStepProblem(cyclePeriodMs, w.subSteps());
        if (steps != null) {
            throw new IllegalArgumentException("parameters: field 'cyclePeriodMs' with scene " + scene.name() + ": "
                    + steps);
        }
        return scene.withCyclePeriodMs(cyclePeriodMs);
    }

    /** Episodes between checkpoints. */
    public int checkpointEvery() {
        return checkpointEvery;
    }

    /** Episodes per window in the mean ± std reports and plots. */
    public int windowSize() {
        return windowSize;
    }

    /** Direction feature scoring: AGREEMENT (eq. 6.2 as printed) or RARITY. */
    public DirectionScore directionScore() {
        return directionScore;
    }

    /**
     * Smallest distance from a random start pose to the nearest laser hit, m. The world applies {@link
     * PioneerWorld#START_CLEARANCE} and takes no other value yet, so only that one is valid.
     */
    public double minStartClearance() {
        return minStartClearance;
    }

    /** Wheel speeds {left, right} of Move forward, rad/s (SPEC §6 resolution: 4, 4). */
    public WheelCommand forwardWheels() {
        return new WheelCommand(forwardWheels[0], forwardWheels[1]);
    }

    /** Wheel speeds {left, right} of Turn left, rad/s (SPEC §6 resolution: 0, 2). */
    public WheelCommand turnLeftWheels() {
        return new WheelCommand(turnLeftWheels[0], turnLeftWheels[1]);
    }

    /** Wheel speeds {left, right} of Turn right, rad/s (SPEC §6 resolution: 2, 0). */
    public WheelCommand turnRightWheels() {
        return new WheelCommand(turnRightWheels[0], turnRightWheels[1]);
    }

    /**
     * When the rotate behaviours fix their target heading: ON_SELECTION (default),
     * ON_SELECTION_OR_NEW_WINNER or EVERY_CYCLE (see docs/learning.md).
     */
    public TargetLatch rotateLatch() {
        return rotateLatch;
    }

    /**
     * Largest |ω| of the rotate behaviours' P controller, rad/s (SPEC §6 resolution: 2; the wheels' own
     * limit of 12 rad/s allows 7.07).
     */
    public double rotateMaxAngularSpeed() {
        return rotateMaxAngularSpeed;
    }

    /**
     * The Q-learner: STANDARD (SPEC §6) or CST (CST 1.6's {@code QLearning}, which the thesis used, §7.4).
     */
    public LearnerSemantics learner() {
        return learner;
    }

    /**
     * CST learner: what {@code e} means for the thesis's ε (our resolution: e = 1 − ε, the text's meaning).
     */
    public CstOptions.EMeaning cstEMeaning() {
        return cstEMeaning;
    }

    /**
     * CST learner: which action's reward the late update credits (our resolution: ALIGNED, the previous
     * one).
     */
    public CstOptions.RewardAlignment cstRewardAlignment() {
        return cstRewardAlignment;
    }

    /**
     * CST learner: every state's actions recorded at 0 from the start (the 2018 application) or none (CST's
     * code).
     */
    public boolean cstPrefill() {
        return cstPrefill;
    }

    /** CST learner: the order the greedy choice walks a state's actions in (CST's code: NAME_HASH). */
    public CstOptions.TieOrder cstTieOrder() {
        return cstTieOrder;
    }

    /** CST learner: probability that a random choice repeats the previous action (CST's code: 0.95). */
    public double cstStickiness() {
        return cstStickiness;
    }

    /**
     * How salience values become levels: MIN_MAX (eq. 7.1) or ABSOLUTE (beyond the thesis: the raw values,
     * which keep distance; never part of the cst-thesis profile).
     */
    public StateDiscretiser.SalienceScaling salienceScaling() {
        return salienceScaling;
    }

    /**
     * ε, the probability of a random action, during the test runs, under every learner (SPEC §6
     * resolution: 0, greedy; the spec's {@link AgentSpec.Exploration#testEpsilon()}).
     */
    public double testEpsilon() {
        return testEpsilon;
    }

    /** Whether the table keeps learning during the test runs (SPEC §6 resolution: false, frozen). */
    public boolean testLearning() {
        return testLearning;
    }

    /**
     * Beyond the thesis: the reward added for each step that enters a 0.25 m cell not yet visited in
     * the episode (default 0: none; never part of the spec or thesis profiles).
     */
    public double rewardNovelty() {
        return rewardNovelty;
    }

    /**
     * Beyond the thesis: the weight of a top-down feature map towards the direction of most free
     * space in the combined map (default 0: no top-down map, the thesis's pathway).
     */
    public double topDownWeight() {
        return topDownWeight;
    }

    /** @return the CST learner's options ({@code cst…} fields), read only when {@link #learner()} is CST */
    public CstOptions cstOptions() {
        return new CstOptions(cstEMeaning, cstRewardAlignment, cstPrefill, cstTieOrder, cstStickiness);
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
        ExperimentConfig onDefaults = load(file); // checks the file on its own first
        JsonNode mine = JSON.valueToTree(onDefaults);
        JsonNode tree;
        try {
            tree = JSON.readTree(ExperimentConfigJson.read(file));
        } catch (IOException e) {
            throw new IllegalArgumentException(file + ": cannot read: " + JsonMessages.clean(e.getMessage()));
        }
        Map<String, Object> fields = new LinkedHashMap<>();
        for (Iterator<String> it = tree.fieldNames(); it.hasNext();) {
            String f = it.next();
            fields.put(f, mine.get(f));
        }
        return base.with(fields, file.toString());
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
     * Checks every parameter's range; @throws IllegalArgumentException naming the source, the field and the
     * value
     */
    private void validate(String source) {
        nonNegative(source, "episodes", episodes);
        range(source, "episodes", episodes, Range.EPISODES);
        positive(source, "maxActions", maxActions);
        range(source, "maxActions", maxActions, Range.COUNT);
        nonNegative(source, "testRuns", testRuns);
        range(source, "testRuns", testRuns, Range.TEST_RUNS);
        positive(source, "testMaxActions", testMaxActions);
        range(source, "testMaxActions", testMaxActions, Range.COUNT);
        unit(source, "alpha", alpha, false);
        unit(source, "gamma", gamma, true);
        unit(source, "epsilonStart", epsilonStart, true);
        unit(source, "epsilonEnd", epsilonEnd, true);
        if (tau < 2) {
            throw bad(source, "tau", tau, "must be at least 2");
        }
        range(source, "tau", tau, Range.TAU);
        if (!(lambda > 0) || !Double.isFinite(lambda)) {
            throw bad(source, "lambda", lambda, "must be a positive number");
        }
        range(source, "lambda", lambda, Range.LAMBDA);
        reward(source, "rewardForward", rewardForward);
        reward(source, "rewardTurn", rewardTurn);
        reward(source, "rewardDoNothing", rewardDoNothing);
        reward(source, "rewardCollision", rewardCollision);
        reward(source, "rewardNovelty", rewardNovelty);
        if (!(topDownWeight >= 0) || !(topDownWeight <= MAX_TOP_DOWN_WEIGHT)) {
            throw bad(source, "topDownWeight", topDownWeight, "must be in [0, " + MAX_TOP_DOWN_WEIGHT
                    + "] (0: no top-down map)");
        }
        positive(source, "cyclePeriodMs", cyclePeriodMs);
        range(source, "cyclePeriodMs", cyclePeriodMs, Range.CYCLE_PERIOD_MS);
        positive(source, "checkpointEvery", checkpointEvery);
        range(source, "checkpointEvery", checkpointEvery, Range.COUNT);
        positive(source, "windowSize", windowSize);
        range(source, "windowSize", windowSize, Range.COUNT);
        notNull(source, "directionScore", directionScore, DirectionScore.values());
        wheels(source, "forwardWheels", forwardWheels);
        wheels(source, "turnLeftWheels", turnLeftWheels);
        wheels(source, "turnRightWheels", turnRightWheels);
        notNull(source, "rotateLatch", rotateLatch, TargetLatch.values());
        if (!(rotateMaxAngularSpeed > 0) || !(rotateMaxAngularSpeed <= MAX_ANGULAR_SPEED)) {
            throw bad(source, "rotateMaxAngularSpeed", rotateMaxAngularSpeed, "must be in (0, " + MAX_ANGULAR_SPEED
                    + "] rad/s (the wheels' 12 rad/s limit)");
        }
        unit(source, "testEpsilon", testEpsilon, true);
        notNull(source, "learner", learner, LearnerSemantics.values());
        notNull(source, "cstEMeaning", cstEMeaning, CstOptions.EMeaning.values());
        notNull(source, "cstRewardAlignment", cstRewardAlignment, CstOptions.RewardAlignment.values());
        notNull(source, "cstTieOrder", cstTieOrder, CstOptions.TieOrder.values());
        notNull(source, "salienceScaling", salienceScaling, StateDiscretiser.SalienceScaling.values());
        unit(source, "cstStickiness", cstStickiness, true);
        if (Double.compare(minStartClearance, PioneerWorld.START_CLEARANCE) != 0) {
            // the field is kept so that stored configurations say what was used
            throw bad(source, "minStartClearance", minStartClearance, "must be " + PioneerWorld.START_CLEARANCE
                    + " (the world's fixed start clearance; other values are not supported yet)");
        }
    }

    /**
     * The bytes of the Q table these parameters give {@code configuration}'s learner: states ×
     * actions doubles, plus one long per state for the CST learner's bookkeeping.
     *
     * @return the count, {@link Long#MAX_VALUE} when it overflows
     */
    public long tableBytes(Configuration configuration) {
        long states = configuration.mode().stateCount(tau, StateDiscretiser.DEFAULT_DIMENSION);
        long cells = MemoryBudget.times(states, configuration.experiment().actions().size(), Double.BYTES);
        long extra = learner == LearnerSemantics.CST ? MemoryBudget.times(states, Long.BYTES) : 0;
        return cells == Long.MAX_VALUE || extra == Long.MAX_VALUE ? Long.MAX_VALUE : cells + extra;
    }

    /**
     * Refuses parameters whose Q tables would not fit in this JVM: the largest table among
     * {@code configurations} times the runs held in memory at once.
     *
     * @param parallel runs at the same time (worker threads)
     * @throws IllegalArgumentException naming {@code tau} and the size it would need
     */
    public void requireMemory(List<Configuration> configurations, int parallel) {
        long most = 0;
        Configuration worst = null;
        for (Configuration c : configurations) {
            long b = tableBytes(c);
            if (worst == null || b > most) {
                most = b;
                worst = c;
            }
        }
        if (worst == null) {
            return;
        }
        long states = worst.mode().stateCount(tau, StateDiscretiser.DEFAULT_DIMENSION);
        MemoryBudget.require("field 'tau' = " + tau + ": " + worst.slug() + "'s Q table of "
                + (states == Long.MAX_VALUE ? "more than 9e18" : Long.toString(states)) + " states × "
                + worst.experiment().actions().size() + " actions" + (parallel > 1 ? " × " + parallel
                + " runs in parallel (--jobs)" : ""), MemoryBudget.times(most, Math.max(1, parallel)));
    }

    /**
     * The parameters in which this configuration and {@code other} differ.
     *
     * @return one entry per field, {@code "episodes: 3 vs 5"} (this value, then the other's), in field
     *         order; empty when they are equal
     */
    public List<String> differences(ExperimentConfig other) {
        JsonNode a = JSON.valueToTree(this);
        JsonNode b = JSON.valueToTree(other);
        List<String> out = new ArrayList<>();
        for (Iterator<String> names = a.fieldNames(); names.hasNext();) {
            String f = names.next();
            if (!a.get(f).equals(b.get(f))) {
                out.add(f + ": " + a.get(f) + " vs " + b.get(f));
            }
        }
        return out;
    }

    /**
     * The differences that matter to training: {@link #differences} without the {@link #TEST_FIELDS},
     * which a training checkpoint does not depend on.
     */
    public List<String> trainingDifferences(ExperimentConfig other) {
        List<String> out = new ArrayList<>();
        for (String d : differences(other)) {
            if (!TEST_FIELDS.contains(d.substring(0, d.indexOf(':')))) {
                out.add(d);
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
        ObjectNode tree = JSON.valueToTree(this);
        for (Map.Entry<String, Object> e : overrides.entrySet()) {
            tree.set(e.getKey(), JSON.valueToTree(e.getValue()));
        }
        return parse(tree.toString(), source);
    }

    /**
     * These parameters as {@code configuration} uses them: the fields its agent never reads are put
     * back to their defaults (a non-attentive agent's rotate controller, an attentive agent's turn
     * wheels, the salience scaling of the sonar mode, the CST options of the standard learner), so
     * that two parameter sets that make the same agent compare equal.
     *
     * @return the normalised parameters
     */
    public ExperimentConfig effectiveFor(Configuration configuration) {
        ExperimentConfig d = DEFAULTS;
        Builder c = toBuilder();
        ActionSet actions = configuration.experiment().actions();
        if (!actions.contains(Action.ROTATE_TOWARDS_WINNER) && !actions.contains(Action.ROTATE_AWAY_FROM_WINNER)) {
            c.rotateLatch(d.rotateLatch).rotateMaxAngularSpeed(d.rotateMaxAngularSpeed);
        }
        if (!actions.contains(Action.TURN_LEFT)) {
            c.turnLeftWheels(d.turnLeftWheels());
        }
        if (!actions.contains(Action.TURN_RIGHT)) {
            c.turnRightWheels(d.turnRightWheels());
        }
        if (!configuration.experiment().attentive()) {
            c.directionScore(d.directionScore).topDownWeight(d.topDownWeight);
        }
        if (configuration.mode() != StateMode.SALIENCE && configuration.mode() != StateMode.SALIENCE_SONAR) {
            c.salienceScaling(d.salienceScaling);
        }
        if (learner == LearnerSemantics.STANDARD) {
            c.cstEMeaning(d.cstEMeaning).cstRewardAlignment(d.cstRewardAlignment).cstPrefill(d.cstPrefill)
                    .cstTieOrder(d.cstTieOrder).cstStickiness(d.cstStickiness);
        }
        return c.build();
    }

    /**
     * The agent these parameters describe for a configuration: the experiment's senses, actions and
     * behaviours, the configuration's state mode, these numbers. Its mind steps the period of the
     * body it is built on: for a run, the world of {@link #runScene}, {@link #cyclePeriodMs()}. Its
     * learner's exploration is {@link #epsilonStart()}, {@link #epsilonEnd()} and
     * {@link #testEpsilon()} ({@link AgentSpec.Exploration}); the number of training episodes is
     * the run's, {@link #episodes()}.
     *
     * @return the typed, validated spec
     * @throws IllegalArgumentException if a value is out of range
     */
    public AgentSpec agentSpec(Configuration configuration) {
        Experiment exp = configuration.experiment();
        return new AgentSpec(exp.attentive(), configuration.mode(), exp.actions(),
                new AgentSpec.Learner(learner, cstOptions(), alpha, gamma, tau, lambda, salienceScaling,
                        new AgentSpec.Exploration(epsilonStart, epsilonEnd, testEpsilon)),
                new AgentSpec.Rewards(rewardForward, rewardTurn, rewardDoNothing, rewardCollision, rewardNovelty),
                new AgentSpec.Wheels(forwardWheels(), turnLeftWheels(), turnRightWheels()),
                new AgentSpec.Rotation(rotateMaxAngularSpeed, rotateLatch),
                AttentionParameters.DEFAULTS.withDirectionScore(directionScore).withTopDown(topDownWeight > 0
                        ? TopDownParameters.towardsFreeSpace(topDownWeight) : TopDownParameters.OFF),
                exp.senses(), exp.behaviours());
    }

    /**
     * @return this configuration as indented JSON: every field of the first format, and the later
     *         ones where they differ from their defaults
     */
    public String toJson() {
        try {
            ObjectNode tree = JSON.valueToTree(this);
            JsonNode defaults = JSON.valueToTree(DEFAULTS);
            for (String f : LATER_FIELDS) {
                if (tree.get(f).equals(defaults.get(f))) {
                    tree.remove(f);
                }
            }
            return JSON.writeValueAsString(tree);
        } catch (JsonProcessingException e) {
            throw new IllegalStateException("cannot serialise the configuration", e);
        }
    }

    private Object[] values() {
        return new Object[] {episodes, maxActions, testRuns, testMaxActions, alpha, gamma, epsilonStart,
                epsilonEnd, tau, lambda, rewardForward, rewardTurn, rewardDoNothing, rewardCollision, cyclePeriodMs, checkpointEvery,
                windowSize, directionScore, minStartClearance, forwardWheels, turnLeftWheels, turnRightWheels,
                rotateLatch, rotateMaxAngularSpeed, learner, cstEMeaning, cstRewardAlignment, cstPrefill,
                cstTieOrder, cstStickiness, salienceScaling, testEpsilon, testLearning, rewardNovelty, topDownWeight};
    }

    /** @return whether {@code o} holds the same parameters (doubles compared as {@link Double#equals}) */
    @Override
    public boolean equals(Object o) {
        return o instanceof ExperimentConfig c && Arrays.deepEquals(values(), c.values());
    }

    @Override
    public int hashCode() {
        return Arrays.deepHashCode(values());
    }

    /** @return every field as one line of JSON */
    @Override
    public String toString() {
        return JSON.valueToTree(this).toString();
    }

    /**
     * The parameters being put together: starts from the defaults or from a configuration
     * ({@link ExperimentConfig#toBuilder()}); each setter replaces one field; {@link #build(String)}
     * checks them all. The JSON readers fill it field by field, so its fields are the JSON's.
     */
    @JsonAutoDetect(fieldVisibility = JsonAutoDetect.Visibility.ANY, getterVisibility = JsonAutoDetect.Visibility.NONE,
            isGetterVisibility = JsonAutoDetect.Visibility.NONE, setterVisibility = JsonAutoDetect.Visibility.NONE,
            creatorVisibility = JsonAutoDetect.Visibility.NONE)
    public static final class Builder {

        private static double[] wheels(WheelCommand w) {
            return new double[] {w.left(), w.right()};
        }

        private int episodes = 1000;
        private int maxActions = 700;
        private int testRuns = 3;
        private int testMaxActions = 3000;
        private double alpha = AgentSpec.Learner.THESIS.alpha();
        private double gamma = AgentSpec.Learner.THESIS.gamma();
        private double epsilonStart = AgentSpec.Exploration.THESIS.epsilonStart();
        private double epsilonEnd = AgentSpec.Exploration.THESIS.epsilonEnd();
        private int tau = AgentSpec.Learner.THESIS.tau();
        private double lambda = AgentSpec.Learner.THESIS.lambda();
        private double rewardForward = AgentSpec.Rewards.THESIS.forward();
        private double rewardTurn = AgentSpec.Rewards.THESIS.turn();
        private double rewardDoNothing = AgentSpec.Rewards.THESIS.doNothing();
        private double rewardCollision = AgentSpec.Rewards.THESIS.collision();
        private int cyclePeriodMs = Mind.DEFAULT_CYCLE_PERIOD_MS;
        private int checkpointEvery = 50;
        private int windowSize = 50;
        private DirectionScore directionScore = DirectionScore.AGREEMENT;
        private double minStartClearance = PioneerWorld.START_CLEARANCE;
        private double[] forwardWheels = wheels(AgentSpec.Wheels.THESIS.forward());
        private double[] turnLeftWheels = wheels(AgentSpec.Wheels.THESIS.turnLeft());
        private double[] turnRightWheels = wheels(AgentSpec.Wheels.THESIS.turnRight());
        private TargetLatch rotateLatch = AgentSpec.Rotation.THESIS.latch();
        private double rotateMaxAngularSpeed = AgentSpec.Rotation.THESIS.maxAngularSpeed();
        private LearnerSemantics learner = AgentSpec.Learner.THESIS.semantics();
        private CstOptions.EMeaning cstEMeaning = CstOptions.DEFAULTS.eMeaning();
        private CstOptions.RewardAlignment cstRewardAlignment = CstOptions.DEFAULTS.rewardAlignment();
        private boolean cstPrefill = CstOptions.DEFAULTS.prefill();
        private CstOptions.TieOrder cstTieOrder = CstOptions.DEFAULTS.tieOrder();
        private double cstStickiness = CstOptions.DEFAULTS.stickiness();
        private StateDiscretiser.SalienceScaling salienceScaling = AgentSpec.Learner.THESIS.salienceScaling();
        private double testEpsilon = AgentSpec.Exploration.THESIS.testEpsilon();
        private boolean testLearning = false;
        private double rewardNovelty = AgentSpec.Rewards.THESIS.novelty();
        private double topDownWeight = 0.0;

        private Builder() {
        }

        private Builder(ExperimentConfig c) {
            episodes = c.episodes;
            maxActions = c.maxActions;
            testRuns = c.testRuns;
            testMaxActions = c.testMaxActions;
            alpha = c.alpha;
            gamma = c.gamma;
            epsilonStart = c.epsilonStart;
            epsilonEnd = c.epsilonEnd;
            tau = c.tau;
            lambda = c.lambda;
            rewardForward = c.rewardForward;
            rewardTurn = c.rewardTurn;
            rewardDoNothing = c.rewardDoNothing;
            rewardCollision = c.rewardCollision;
            cyclePeriodMs = c.cyclePeriodMs;
            checkpointEvery = c.checkpointEvery;
            windowSize = c.windowSize;
            directionScore = c.directionScore;
            minStartClearance = c.minStartClearance;
            forwardWheels = c.forwardWheels.clone();
            turnLeftWheels = c.turnLeftWheels.clone();
            turnRightWheels = c.turnRightWheels.clone();
            rotateLatch = c.rotateLatch;
            rotateMaxAngularSpeed = c.rotateMaxAngularSpeed;
            learner = c.learner;
            cstEMeaning = c.cstEMeaning;
            cstRewardAlignment = c.cstRewardAlignment;
            cstPrefill = c.cstPrefill;
            cstTieOrder = c.cstTieOrder;
            cstStickiness = c.cstStickiness;
            salienceScaling = c.salienceScaling;
            testEpsilon = c.testEpsilon;
            testLearning = c.testLearning;
            rewardNovelty = c.rewardNovelty;
            topDownWeight = c.topDownWeight;
        }

        /** @see ExperimentConfig#episodes() */
        public Builder episodes(int v) {
            episodes = v;
            return this;
        }

        /** @see ExperimentConfig#maxActions() */
        public Builder maxActions(int v) {
            maxActions = v;
            return this;
        }

        /** @see ExperimentConfig#testRuns() */
        public Builder testRuns(int v) {
            testRuns = v;
            return this;
        }

        /** @see ExperimentConfig#testMaxActions() */
        public Builder testMaxActions(int v) {
            testMaxActions = v;
            return this;
        }

        /** @see ExperimentConfig#alpha() */
        public Builder alpha(double v) {
            alpha = v;
            return this;
        }

        /** @see ExperimentConfig#gamma() */
        public Builder gamma(double v) {
            gamma = v;
            return this;
        }

        /** @see ExperimentConfig#epsilonStart() */
        public Builder epsilonStart(double v) {
            epsilonStart = v;
            return this;
        }

        /** @see ExperimentConfig#epsilonEnd() */
        public Builder epsilonEnd(double v) {
            epsilonEnd = v;
            return this;
        }

        /** @see ExperimentConfig#tau() */
        public Builder tau(int v) {
            tau = v;
            return this;
        }

        /** @see ExperimentConfig#lambda() */
        public Builder lambda(double v) {
            lambda = v;
            return this;
        }

        /** @see ExperimentConfig#rewardForward() */
        public Builder rewardForward(double v) {
            rewardForward = v;
            return this;
        }

        /** @see ExperimentConfig#rewardTurn() */
        public Builder rewardTurn(double v) {
            rewardTurn = v;
            return this;
        }

        /** @see ExperimentConfig#rewardDoNothing() */
        public Builder rewardDoNothing(double v) {
            rewardDoNothing = v;
            return this;
        }

        /** @see ExperimentConfig#rewardCollision() */
        public Builder rewardCollision(double v) {
            rewardCollision = v;
            return this;
        }

        /** @see ExperimentConfig#cyclePeriodMs() */
        public Builder cyclePeriodMs(int v) {
            cyclePeriodMs = v;
            return this;
        }

        /** @see ExperimentConfig#checkpointEvery() */
        public Builder checkpointEvery(int v) {
            checkpointEvery = v;
            return this;
        }

        /** @see ExperimentConfig#windowSize() */
        public Builder windowSize(int v) {
            windowSize = v;
            return this;
        }

        /** @see ExperimentConfig#directionScore() */
        public Builder directionScore(DirectionScore v) {
            directionScore = v;
            return this;
        }

        /** @see ExperimentConfig#minStartClearance() */
        public Builder minStartClearance(double v) {
            minStartClearance = v;
            return this;
        }

        /** @see ExperimentConfig#forwardWheels() */
        public Builder forwardWheels(double left, double right) {
            forwardWheels = new double[] {left, right};
            return this;
        }

        /** @see ExperimentConfig#forwardWheels() */
        public Builder forwardWheels(WheelCommand w) {
            return forwardWheels(w.left(), w.right());
        }

        /** @see ExperimentConfig#turnLeftWheels() */
        public Builder turnLeftWheels(double left, double right) {
            turnLeftWheels = new double[] {left, right};
            return this;
        }

        /** @see ExperimentConfig#turnLeftWheels() */
        public Builder turnLeftWheels(WheelCommand w) {
            return turnLeftWheels(w.left(), w.right());
        }

        /** @see ExperimentConfig#turnRightWheels() */
        public Builder turnRightWheels(double left, double right) {
            turnRightWheels = new double[] {left, right};
            return this;
        }

        /** @see ExperimentConfig#turnRightWheels() */
        public Builder turnRightWheels(WheelCommand w) {
            return turnRightWheels(w.left(), w.right());
        }

        /** @see ExperimentConfig#rotateLatch() */
        public Builder rotateLatch(TargetLatch v) {
            rotateLatch = v;
            return this;
        }

        /** @see ExperimentConfig#rotateMaxAngularSpeed() */
        public Builder rotateMaxAngularSpeed(double v) {
            rotateMaxAngularSpeed = v;
            return this;
        }

        /** @see ExperimentConfig#learner() */
        public Builder learner(LearnerSemantics v) {
            learner = v;
            return this;
        }

        /** @see ExperimentConfig#cstEMeaning() */
        public Builder cstEMeaning(CstOptions.EMeaning v) {
            cstEMeaning = v;
            return this;
        }

        /** @see ExperimentConfig#cstRewardAlignment() */
        public Builder cstRewardAlignment(CstOptions.RewardAlignment v) {
            cstRewardAlignment = v;
            return this;
        }

        /** @see ExperimentConfig#cstPrefill() */
        public Builder cstPrefill(boolean v) {
            cstPrefill = v;
            return this;
        }

        /** @see ExperimentConfig#cstTieOrder() */
        public Builder cstTieOrder(CstOptions.TieOrder v) {
            cstTieOrder = v;
            return this;
        }

        /** @see ExperimentConfig#cstStickiness() */
        public Builder cstStickiness(double v) {
            cstStickiness = v;
            return this;
        }

        /** @see ExperimentConfig#salienceScaling() */
        public Builder salienceScaling(StateDiscretiser.SalienceScaling v) {
            salienceScaling = v;
            return this;
        }

        /** @see ExperimentConfig#testEpsilon() */
        public Builder testEpsilon(double v) {
            testEpsilon = v;
            return this;
        }

        /** @see ExperimentConfig#testLearning() */
        public Builder testLearning(boolean v) {
            testLearning = v;
            return this;
        }

        /** @see ExperimentConfig#rewardNovelty() */
        public Builder rewardNovelty(double v) {
            rewardNovelty = v;
            return this;
        }

        /** @see ExperimentConfig#topDownWeight() */
        public Builder topDownWeight(double v) {
            topDownWeight = v;
            return this;
        }
        /**
         * @return the parameters
         * @throws IllegalArgumentException naming "parameters", the field and the value, if a value is out of range
         */
        public ExperimentConfig build() {
            return build(PARAMETERS);
        }

        /**
         * @param source names the parameters in errors (a file name, "command line")
         * @return the parameters
         * @throws IllegalArgumentException naming the source, the field and the value, if a value is out of range
         */
        public ExperimentConfig build(String source) {
            return new ExperimentConfig(this, source);
        }
    }
}

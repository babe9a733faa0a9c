package io.github.conaim.experiment;

import com.fasterxml.jackson.annotation.JsonAutoDetect;
import com.fasterxml.jackson.annotation.JsonPropertyOrder;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.cfg.CoercionAction;
import com.fasterxml.jackson.databind.cfg.CoercionInputShape;
import com.fasterxml.jackson.databind.exc.MismatchedInputException;
import com.fasterxml.jackson.databind.exc.UnrecognizedPropertyException;
import com.fasterxml.jackson.databind.type.LogicalType;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.github.conaim.agent.AgentSpec;
import io.github.conaim.attention.pioneer.AttentionParameters;
import io.github.conaim.behavior.TargetLatch;
import io.github.conaim.behavior.WheelCommand;
import io.github.conaim.core.io.JsonMessages;
import io.github.conaim.core.io.MemoryBudget;
import io.github.conaim.core.io.Range;
import io.github.conaim.core.io.TextFiles;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.CstOptions;
import io.github.conaim.learning.StateMode;
import io.github.conaim.learning.LearnerSemantics;
import io.github.conaim.learning.StateDiscretiser;
import io.github.conaim.sensory.pioneer.DirectionScore;
import io.github.conaim.sim.PioneerWorld;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import java.util.Map;
import java.util.stream.Collectors;

/**
 * Every parameter of a learning run, with the defaults of SPEC §6–§7. Loaded from JSON (missing
 * fields keep their defaults, unknown fields are errors) and validated with errors that name the
 * source, the field and the value.
 */
@JsonAutoDetect(fieldVisibility = JsonAutoDetect.Visibility.ANY,
        getterVisibility = JsonAutoDetect.Visibility.NONE, isGetterVisibility = JsonAutoDetect.Visibility.NONE)
@JsonPropertyOrder(alphabetic = false)
public final class ExperimentConfig {

    private static final ObjectMapper JSON = strict(new ObjectMapper()
            .enable(JsonParser.Feature.STRICT_DUPLICATE_DETECTION)
            .enable(DeserializationFeature.FAIL_ON_UNKNOWN_PROPERTIES)
            .enable(DeserializationFeature.FAIL_ON_NULL_FOR_PRIMITIVES)
            .disable(DeserializationFeature.ACCEPT_FLOAT_AS_INT)
            .enable(SerializationFeature.INDENT_OUTPUT));

    /** Numbers must be JSON numbers: Jackson would otherwise read "0.9" as 0.9 and 2.5 episodes as 2. */
    private static ObjectMapper strict(ObjectMapper m) {
        for (LogicalType t : new LogicalType[] {LogicalType.Integer, LogicalType.Float}) {
            m.coercionConfigFor(t).setCoercion(CoercionInputShape.String, CoercionAction.Fail)
                    .setCoercion(CoercionInputShape.Boolean, CoercionAction.Fail)
                    .setCoercion(CoercionInputShape.EmptyString, CoercionAction.Fail);
        }
        m.coercionConfigFor(LogicalType.Textual).setCoercion(CoercionInputShape.Integer, CoercionAction.Fail)
                .setCoercion(CoercionInputShape.Float, CoercionAction.Fail)
                .setCoercion(CoercionInputShape.Boolean, CoercionAction.Fail);
        return m;
    }

    /** Training episodes (§7.5: 1000); 0 tests an untrained agent. */
    public int episodes = 1000;
    /** Most actions per training episode (§7.5: 700). */
    public int maxActions = 700;
    /** Greedy test runs after training (SPEC §6: 3). */
    public int testRuns = 3;
    /** Most actions per test run (SPEC §6: 3000). */
    public int testMaxActions = 3000;
    /** Learning rate α. */
    public double alpha = 0.5;
    /** Discount γ. */
    public double gamma = 0.9;
    /** ε at the first training episode; it decays linearly to {@link #epsilonEnd} at the last. */
    public double epsilonStart = 0.95;
    /** ε at the last training episode. */
    public double epsilonEnd = 0.0;
    /** Discretisation levels τ of eq. 7.1. */
    public int tau = 5;
    /** Level width λ of eq. 7.1. */
    public double lambda = 0.2;
    /** Reward of moving forward (eq. 7.3). */
    public double rewardForward = 1.0;
    /** Reward of any turn or rotation. */
    public double rewardTurn = 0.5;
    /** Reward of doing nothing. */
    public double rewardDoNothing = 0.0;
    /** Reward of the step that collides (replaces the action's reward). */
    public double rewardCollision = 0.0;
    /** Simulated milliseconds per cognitive cycle (one action per cycle). */
    public int cyclePeriodMs = 100;
    /** Episodes between checkpoints. */
    public int checkpointEvery = 50;
    /** Episodes per window in the mean ± std reports and plots. */
    public int windowSize = 50;
    /** Direction feature scoring: AGREEMENT (eq. 6.2 as printed) or RARITY. */
    public String directionScore = "AGREEMENT";
    /**
     * Smallest distance from a random start pose to the nearest laser hit, m. The world applies
     * {@link PioneerWorld#START_CLEARANCE} and takes no other value yet, so only that one is valid.
     */
    public double minStartClearance = PioneerWorld.START_CLEARANCE;
    /** Wheel speeds {left, right} of Move forward, rad/s (SPEC §6 resolution: 4, 4). */
    public double[] forwardWheels = {4.0, 4.0};
    /** Wheel speeds {left, right} of Turn left, rad/s (SPEC §6 resolution: 0, 2). */
    public double[] turnLeftWheels = {0.0, 2.0};
    /** Wheel speeds {left, right} of Turn right, rad/s (SPEC §6 resolution: 2, 0). */
    public double[] turnRightWheels = {2.0, 0.0};
    /**
     * When the rotate behaviours fix their target heading: ON_SELECTION (default),
     * ON_SELECTION_OR_NEW_WINNER or EVERY_CYCLE (see docs/learning.md).
     */
    public String rotateLatch = "ON_SELECTION";
    /**
     * Largest |ω| of the rotate behaviours' P controller, rad/s (SPEC §6 resolution: 2; the wheels'
     * own limit of 12 rad/s allows 7.07).
     */
    public double rotateMaxAngularSpeed = 2.0;
    /** The Q-learner: STANDARD (SPEC §6) or CST (CST 1.6's {@code QLearning}, which the thesis used, §7.4). */
    public LearnerSemantics learner = LearnerSemantics.STANDARD;
    /** CST learner: what {@code e} means for the thesis's ε (our resolution: e = 1 − ε, the text's meaning). */
    public CstOptions.EMeaning cstEMeaning = CstOptions.DEFAULTS.eMeaning();
    /** CST learner: which action's reward the late update credits (our resolution: ALIGNED, the previous one). */
    public CstOptions.RewardAlignment cstRewardAlignment = CstOptions.DEFAULTS.rewardAlignment();
    /** CST learner: every state's actions recorded at 0 from the start (the 2018 application) or none (CST's code). */
    public boolean cstPrefill = CstOptions.DEFAULTS.prefill();
    /** CST learner: the order the greedy choice walks a state's actions in (CST's code: NAME_HASH). */
    public CstOptions.TieOrder cstTieOrder = CstOptions.DEFAULTS.tieOrder();
    /** CST learner: probability that a random choice repeats the previous action (CST's code: 0.95). */
    public double cstStickiness = CstOptions.DEFAULTS.stickiness();
    /**
     * How salience values become levels: MIN_MAX (eq. 7.1) or ABSOLUTE (beyond the thesis: the raw
     * values, which keep distance; never part of the cst-thesis profile).
     */
    public StateDiscretiser.SalienceScaling salienceScaling = StateDiscretiser.SalienceScaling.MIN_MAX;
    /** ε during the greedy test runs (SPEC §6 resolution: 0). */
    public double testEpsilon = 0.0;
    /** Whether the table keeps learning during the test runs (SPEC §6 resolution: false, frozen). */
    public boolean testLearning = false;

    /**
     * Fields added after the first results format. {@link #toJson()} writes each only when it
     * differs from its default, so configurations that do not use them serialise as before and
     * stored runs stay byte-identical; a missing field reads as its default.
     */
    private static final List<String> LATER_FIELDS = List.of("rotateMaxAngularSpeed", "learner", "cstEMeaning",
            "cstRewardAlignment", "cstPrefill", "cstTieOrder", "cstStickiness", "salienceScaling", "testEpsilon",
            "testLearning");

    /** The fields that only the test runs read: a training checkpoint holds nothing of them. */
    public static final List<String> TEST_FIELDS = List.of("testRuns", "testMaxActions", "testEpsilon", "testLearning");

    /**
     * The largest valid {@link #rotateMaxAngularSpeed}, rad/s: the body's angular speed with the
     * wheels at ∓12 rad/s is 12 · 0.0975 / 0.1655 ≈ 7.0695, rounded up here (the drive clamps the
     * wheels at 12 rad/s anyway).
     */
    public static final double MAX_ANGULAR_SPEED = 7.07;

    /** @return a configuration with every default */
    public static ExperimentConfig defaults() {
        return new ExperimentConfig();
    }

    /**
     * Reads a configuration file.
     *
     * @throws IllegalArgumentException naming the file, the field and the value
     */
    public static ExperimentConfig load(Path file) {
        return parse(read(file), file.toString());
    }

    /** @return the file's text, strictly UTF-8; @throws IllegalArgumentException naming the file */
    private static String read(Path file) {
        if (Files.isDirectory(file)) {
            throw new IllegalArgumentException(file + ": is a directory, expected a JSON file of parameters");
        }
        try {
            return TextFiles.readUtf8(file);
        } catch (NoSuchFileException e) {
            throw new IllegalArgumentException(file + ": no such file");
        } catch (TextFiles.NotTextException e) {
            throw new IllegalArgumentException(file + ": " + e.getMessage());
        } catch (IOException e) {
            throw new IllegalArgumentException(file + ": cannot read: " + e.getMessage());
        }
    }

    /**
     * Reads a configuration file over a base: the file's fields replace the base's.
     *
     * @throws IllegalArgumentException naming the file, the field and the value
     */
    public static ExperimentConfig load(Path file, ExperimentConfig base) {
        ExperimentConfig onDefaults = load(file); // checks the file on its own first
        JsonNode mine = JSON.valueToTree(onDefaults);
        JsonNode defaults = JSON.valueToTree(new ExperimentConfig());
        JsonNode tree;
        try {
            tree = JSON.readTree(read(file));
        } catch (IOException e) {
            throw new IllegalArgumentException(file + ": cannot read: " + JsonMessages.clean(e.getMessage()));
        }
        java.util.Map<String, Object> fields = new java.util.LinkedHashMap<>();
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
        JsonNode tree;
        try {
            tree = JSON.readTree(text);
        } catch (JsonProcessingException e) {
            String where = e.getLocation() == null ? "" : " at line " + e.getLocation().getLineNr()
                    + ", column " + e.getLocation().getColumnNr();
            throw new IllegalArgumentException(source + ": not valid JSON" + where + ": "
                    + JsonMessages.clean(e.getOriginalMessage()));
        }
        if (tree == null || tree.isMissingNode() || tree.isNull()) {
            throw new IllegalArgumentException(source + ": empty configuration");
        }
        if (!tree.isObject()) {
            throw new IllegalArgumentException(source + ": expected a JSON object of parameters, e.g. "
                    + "{\"episodes\": 100}, got " + tree.getNodeType().name().toLowerCase(java.util.Locale.ROOT));
        }
        ExperimentConfig c;
        try {
            c = JSON.treeToValue(tree, ExperimentConfig.class);
        } catch (UnrecognizedPropertyException e) {
            throw new IllegalArgumentException(source + ": unknown field '" + e.getPropertyName()
                    + "'; known fields: " + e.getKnownPropertyIds().stream().map(Object::toString)
                    .sorted().collect(Collectors.joining(", ")));
        } catch (MismatchedInputException e) { // also InvalidFormatException: 2.5 episodes, "0.9" for a number
            String field = path(e);
            throw new IllegalArgumentException(source + ": field '" + field + "': expected " + expected(e.getTargetType())
                    + ", got " + tree.path(field));
        } catch (JsonProcessingException e) { // e.g. a number out of the int range
            String field = e.getProcessor() instanceof JsonParser p ? p.getParsingContext().getCurrentName() : null;
            throw new IllegalArgumentException(source + ": field '" + field + "': expected an integer, got "
                    + (field == null ? "a value out of range" : tree.path(field)) + " ("
                    + JsonMessages.clean(e.getOriginalMessage()) + ")");
        }
        return c.validate(source);
    }

    private static String expected(Class<?> type) {
        if (type == int.class || type == Integer.class || type == long.class || type == Long.class) {
            return "an integer";
        }
        if (type == double.class || type == Double.class || type == float.class || type == Float.class) {
            return "a number";
        }
        if (type != null && type.isEnum()) {
            return "one of " + java.util.Arrays.toString(type.getEnumConstants());
        }
        return type == String.class ? "a string" : type == null ? "another value" : type.getSimpleName();
    }

    private static String path(MismatchedInputException e) {
        return e.getPath().stream().map(r -> r.getFieldName() != null ? r.getFieldName() : "[" + r.getIndex() + "]")
                .collect(Collectors.joining("."));
    }

    /**
     * Checks every parameter's range.
     *
     * @param source names the configuration in errors
     * @return this
     * @throws IllegalArgumentException naming the source, the field and the value
     */
    public ExperimentConfig validate(String source) {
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
        for (String f : List.of("rewardForward", "rewardTurn", "rewardDoNothing", "rewardCollision")) {
            double v = f.equals("rewardForward") ? rewardForward : f.equals("rewardTurn") ? rewardTurn
                    : f.equals("rewardDoNothing") ? rewardDoNothing : rewardCollision;
            finite(source, f, v);
            range(source, f, v, Range.REWARD);
        }
        positive(source, "cyclePeriodMs", cyclePeriodMs);
        range(source, "cyclePeriodMs", cyclePeriodMs, Range.CYCLE_PERIOD_MS);
        positive(source, "checkpointEvery", checkpointEvery);
        range(source, "checkpointEvery", checkpointEvery, Range.COUNT);
        positive(source, "windowSize", windowSize);
        range(source, "windowSize", windowSize, Range.COUNT);
        if (directionScore == null || !directionScore.equals("AGREEMENT") && !directionScore.equals("RARITY")) {
            throw bad(source, "directionScore", directionScore == null ? "null" : "\"" + directionScore + "\"",
                    "must be AGREEMENT or RARITY");
        }
        wheels(source, "forwardWheels", forwardWheels);
        wheels(source, "turnLeftWheels", turnLeftWheels);
        wheels(source, "turnRightWheels", turnRightWheels);
        if (rotateLatch == null
                || !java.util.Set.of("ON_SELECTION", "ON_SELECTION_OR_NEW_WINNER", "EVERY_CYCLE").contains(rotateLatch)) {
            throw bad(source, "rotateLatch", rotateLatch == null ? "null" : "\"" + rotateLatch + "\"",
                    "must be ON_SELECTION, ON_SELECTION_OR_NEW_WINNER or EVERY_CYCLE");
        }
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
        return this;
    }

    /**
     * The bytes of the Q table these parameters give {@code configuration}'s learner: states ×
     * actions doubles, plus one long per state for the CST learner's bookkeeping.
     *
     * @return the count, {@link Long#MAX_VALUE} when it overflows
     */
    public long tableBytes(Configuration configuration) {
        long states = StateDiscretiser.stateCount(configuration.mode(), tau);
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
        long states = StateDiscretiser.stateCount(worst.mode(), tau);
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

    private static void wheels(String source, String field, double[] v) {
        if (v == null || v.length != 2 || !Double.isFinite(v[0]) || !Double.isFinite(v[1])) {
            throw bad(source, field, v == null ? "null" : java.util.Arrays.toString(v),
                    "must be two finite wheel speeds [left, right] in rad/s");
        }
        for (int i = 0; i < 2; i++) {
            String p = Range.WHEEL_SPEED.problem(v[i]);
            if (p != null) {
                throw new IllegalArgumentException(source + ": field '" + field + "[" + i + "]' " + p
                        + " (the wheels' limit)");
            }
        }
    }

    private static void range(String source, String field, double v, Range r) {
        String p = r.problem(v);
        if (p != null) {
            throw new IllegalArgumentException(source + ": field '" + field + "' " + p);
        }
    }

    private static void notNull(String source, String field, Object v, Enum<?>[] values) {
        if (v == null) {
            throw bad(source, field, "null", "must be one of " + java.util.Arrays.toString(values));
        }
    }

    private static void positive(String source, String field, long v) {
        if (v <= 0) {
            throw bad(source, field, v, "must be positive");
        }
    }

    private static void nonNegative(String source, String field, long v) {
        if (v < 0) {
            throw bad(source, field, v, "must not be negative");
        }
    }

    private static void finite(String source, String field, double v) {
        if (!Double.isFinite(v)) {
            throw bad(source, field, v, "must be a finite number");
        }
    }

    private static void unit(String source, String field, double v, boolean zeroAllowed) {
        if (!(v <= 1.0) || !(zeroAllowed ? v >= 0.0 : v > 0.0)) {
            throw bad(source, field, v, zeroAllowed ? "must be in [0, 1]" : "must be in (0, 1]");
        }
    }

    private static IllegalArgumentException bad(String source, String field, Object value, String rule) {
        return new IllegalArgumentException(source + ": field '" + field + "' " + rule + ", got " + value);
    }

    /**
     * A copy with some fields replaced, as a JSON object of fields would replace them in a file.
     *
     * @param overrides field values; unknown fields and wrong types are errors, as in {@link #parse}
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
     * @return a normalised copy
     */
    public ExperimentConfig effectiveFor(Configuration configuration) {
        ExperimentConfig d = new ExperimentConfig();
        ExperimentConfig c = copy();
        ActionSet actions = configuration.experiment().actions();
        if (!actions.contains(Action.ROTATE_TOWARDS_WINNER) && !actions.contains(Action.ROTATE_AWAY_FROM_WINNER)) {
            c.rotateLatch = d.rotateLatch;
            c.rotateMaxAngularSpeed = d.rotateMaxAngularSpeed;
        }
        if (!actions.contains(Action.TURN_LEFT)) {
            c.turnLeftWheels = d.turnLeftWheels.clone();
        }
        if (!actions.contains(Action.TURN_RIGHT)) {
            c.turnRightWheels = d.turnRightWheels.clone();
        }
        if (!configuration.experiment().attentive()) {
            c.directionScore = d.directionScore;
        }
        if (configuration.mode() == StateMode.SONAR) {
            c.salienceScaling = d.salienceScaling;
        }
        if (learner == LearnerSemantics.STANDARD) {
            c.cstEMeaning = d.cstEMeaning;
            c.cstRewardAlignment = d.cstRewardAlignment;
            c.cstPrefill = d.cstPrefill;
            c.cstTieOrder = d.cstTieOrder;
            c.cstStickiness = d.cstStickiness;
        }
        return c;
    }

    /** @return a copy (not validated: {@link #validate} names the source of a bad value) */
    public ExperimentConfig copy() {
        return JSON.convertValue(this, ExperimentConfig.class);
    }

    /**
     * The agent these parameters describe for a configuration.
     *
     * @return the typed, validated spec
     * @throws IllegalArgumentException if a value is out of range
     */
    public AgentSpec agentSpec(Configuration configuration) {
        ExperimentId exp = configuration.experiment();
        return new AgentSpec(exp.attentive(), configuration.mode(), exp.actions(),
                new AgentSpec.Learner(learner, new CstOptions(cstEMeaning, cstRewardAlignment, cstPrefill, cstTieOrder,
                        cstStickiness), alpha, gamma, tau, lambda, salienceScaling),
                new AgentSpec.Rewards(rewardForward, rewardTurn, rewardDoNothing, rewardCollision),
                new AgentSpec.Wheels(new WheelCommand(forwardWheels[0], forwardWheels[1]),
                        new WheelCommand(turnLeftWheels[0], turnLeftWheels[1]),
                        new WheelCommand(turnRightWheels[0], turnRightWheels[1])),
                new AgentSpec.Rotation(rotateMaxAngularSpeed, TargetLatch.valueOf(rotateLatch)),
                AttentionParameters.DEFAULTS.withDirectionScore(DirectionScore.valueOf(directionScore)),
                cyclePeriodMs);
    }

    /**
     * @return this configuration as indented JSON: every field of the first format, and the later
     *         ones where they differ from their defaults
     */
    public String toJson() {
        try {
            ObjectNode tree = JSON.valueToTree(this);
            JsonNode defaults = JSON.valueToTree(new ExperimentConfig());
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
}

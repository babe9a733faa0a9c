package io.github.conaim.experiment;

import static io.github.conaim.experiment.ExperimentConfigChecks.bad;
import static io.github.conaim.experiment.ExperimentConfigChecks.notNull;
import static io.github.conaim.experiment.ExperimentConfigChecks.range;
import static io.github.conaim.experiment.ExperimentConfigChecks.reward;
import static io.github.conaim.experiment.ExperimentConfigChecks.unit;
import static io.github.conaim.experiment.ExperimentConfigChecks.wheels;

import io.github.conaim.agent.AgentSpec;
import io.github.conaim.attention.IorParameters;
import io.github.conaim.attention.WinnerScope;
import io.github.conaim.behavior.TargetLatch;
import io.github.conaim.behavior.WheelCommand;
import io.github.conaim.core.io.Range;
import io.github.conaim.learning.CstOptions;
import io.github.conaim.learning.LearnerSemantics;
import io.github.conaim.learning.StandardOptions;
import io.github.conaim.learning.StateDiscretiser;
import io.github.conaim.sensory.pioneer.DirectionScore;
import io.github.conaim.sensory.pioneer.ReadingConvention;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.function.BiFunction;
import java.util.function.Function;

/**
 * One field of {@code config.json}, the flat JSON of an {@link ExperimentConfig}: its name, its
 * type, how it is read from the typed model ({@link Protocol} and the records of
 * {@link io.github.conaim.agent.AgentSpec}), its check, its valid range and its meaning.
 * {@link #ALL} lists every field in the order {@link ExperimentConfig#toJson()} writes them; it
 * drives the JSON reading and writing, {@link ExperimentConfig#differences}, the builder, the
 * assembly of the typed records from the fields' values ({@link #assemble}) and the table of
 * docs/reproduction-howto.md ({@link #markdownTable()}).
 *
 * @param <T> the Java type of the value: {@code Integer}, {@code Double}, {@code Boolean}, an enum,
 *            or {@code double[]} for a pair of wheel speeds
 */
public final class ConfigField<T> {

    /** What else a field is, beyond its value. */
    private enum Flag {
        /** Added after the first results format: written only when it differs from its default. */
        LATER,
        /** Read only by the test runs: a training checkpoint holds nothing of it. */
        TEST
    }

    private static final List<ConfigField<?>> DECLARED = new ArrayList<>();

    private static final String UNIT = "[0, 1]";

    /** τS and τM of the attentional course, ms. */
    private static final Range IOR_TIME = new Range(0, 1e6, true, "ms");

    /** σ of the attentional course's spread, map indices. */
    private static final Range IOR_SPREAD = new Range(0, 1e4, true, "");

    /** Training episodes. */
    public static final ConfigField<Integer> EPISODES = protocol("episodes", c -> c.protocol().episodes(),
            Range.EPISODES, "training episodes (§7.5); 0 tests an untrained agent");
    /** Most actions per training episode. */
    public static final ConfigField<Integer> MAX_ACTIONS = protocol("maxActions", c -> c.protocol().maxActions(),
            Range.COUNT, "most actions per training episode; at the limit the episode is truncated and the last"
                    + " update bootstraps");
    /** Test runs after training. */
    public static final ConfigField<Integer> TEST_RUNS = protocol("testRuns", c -> c.protocol().testRuns(),
            Range.TEST_RUNS, "test runs after training (with the defaults greedy, ε = 0, and Q frozen); 0 allowed",
            Flag.TEST);
    /** Most actions per test run. */
    public static final ConfigField<Integer> TEST_MAX_ACTIONS = protocol("testMaxActions",
            c -> c.protocol().testMaxActions(), Range.COUNT, "most actions per test run **[resolution]**", Flag.TEST);
    /** Learning rate α. */
    public static final ConfigField<Double> ALPHA = number("alpha", c -> c.learner().alpha(),
            (f, v) -> unit(f, v, false), "(0, 1]", "learning rate α");
    /** Discount γ. */
    public static final ConfigField<Double> GAMMA = number("gamma", c -> c.learner().gamma(), ConfigField::unit01,
            UNIT, "discount γ");
    /** ε of the first training episode. */
    public static final ConfigField<Double> EPSILON_START = number("epsilonStart",
            c -> c.learner().exploration().epsilonStart(), ConfigField::unit01, UNIT,
            "ε, the probability of a random action, of the first training episode");
    /** ε of the last training episode. */
    public static final ConfigField<Double> EPSILON_END = number("epsilonEnd",
            c -> c.learner().exploration().epsilonEnd(), ConfigField::unit01, UNIT,
            "ε of the last training episode; linear in between");
    /** Discretisation levels τ. */
    public static final ConfigField<Integer> TAU = new ConfigField<>("tau", Integer.class, null,
            c -> c.learner().tau(), (f, v) -> v < 2 ? bad(f, v, "must be at least 2") : range(f, v, Range.TAU),
            Range.TAU.describe() + ", and the Q table (τ^8 states, τ^9 for `salience-sonar`, × actions × 8 bytes,"
                    + " × `--jobs` runs in parallel) must fit in 75% of the JVM's `-Xmx` (so τ = 10 needs a larger"
                    + " heap: `CONAIM_JAVA_OPTS=-Xmx…`)", "levels τ of the state discretisation (eq. 7.1)");
    /** Level width λ. */
    public static final ConfigField<Double> LAMBDA = number("lambda", c -> c.learner().lambda(),
            (f, v) -> !(v > 0) || !Double.isFinite(v) ? bad(f, v, "must be a positive number")
                    : range(f, v, Range.LAMBDA),
            Range.LAMBDA.describe(), "level width λ (eq. 7.1)");
    /** Reward of moving forward. */
    public static final ConfigField<Double> REWARD_FORWARD = reward("rewardForward", c -> c.rewards().forward(),
            "reward of moving forward (eq. 7.3)");
    /** Reward of a turn or a rotation. */
    public static final ConfigField<Double> REWARD_TURN = reward("rewardTurn", c -> c.rewards().turn(),
            "reward of a turn or a rotation towards/away from the winner");
    /** Reward of doing nothing. */
    public static final ConfigField<Double> REWARD_DO_NOTHING = reward("rewardDoNothing",
            c -> c.rewards().doNothing(), "reward of doing nothing");
    /** Reward of the step that collides. */
    public static final ConfigField<Double> REWARD_COLLISION = reward("rewardCollision",
            c -> c.rewards().collision(), "reward of the step that collides (replaces the action's); the update's"
                    + " target is this reward alone");
    /** Simulated ms per cognitive cycle. */
    public static final ConfigField<Integer> CYCLE_PERIOD_MS = new ConfigField<>("cyclePeriodMs", Integer.class, null,
            c -> c.protocol().cyclePeriodMs(), null, Range.CYCLE_PERIOD_MS.describe() + ", and one physics sub-step"
                    + " (`cyclePeriodMs` / the scene's `subSteps`) in " + Range.SUB_STEP_MS.describe() + ": at the"
                    + " wheels' 12 rad/s the robot moves 0.12 m in 100 ms, under a third of its width, so it cannot"
                    + " pass through a wall", "simulated ms per cognitive cycle, one action each; the world is"
                    + " stepped with it too (its sub-step count stays the scene's)");
    /** Training episodes between checkpoints. */
    public static final ConfigField<Integer> CHECKPOINT_EVERY = protocol("checkpointEvery",
            c -> c.protocol().checkpointEvery(), Range.COUNT,
            "training episodes between checkpoints (the last episode always gets one)");
    /** Episodes per window of the curves. */
    public static final ConfigField<Integer> WINDOW_SIZE = protocol("windowSize", c -> c.protocol().windowSize(),
            Range.COUNT, "episodes per window in the mean ± std curves and the progress bar");
    /** How F1 scores a direction. */
    public static final ConfigField<DirectionScore> DIRECTION_SCORE = constant("directionScore", DirectionScore.class,
            DirectionScore.values(), c -> c.attention().features().directionScore(),
            "how F1 scores a direction: `AGREEMENT` (eq. 6.2 as printed) or `RARITY` (SPEC §4)");
    /** Nearest laser hit from a random start pose. */
    public static final ConfigField<Double> MIN_START_CLEARANCE = new ConfigField<>("minStartClearance", Double.class,
            null, c -> c.protocol().minStartClearance(), null, Range.format(Protocol.THESIS.minStartClearance())
                    + " only", "nearest laser hit from a random start pose, m; the world's fixed value, the only one"
                    + " accepted for now");
    /** Wheel speeds of Move forward. */
    public static final ConfigField<double[]> FORWARD_WHEELS = wheels("forwardWheels", c -> c.wheels().forward(),
            "wheel speeds {left, right} of Move forward, rad/s (SPEC §6 resolution)");
    /** Wheel speeds of Turn left. */
    public static final ConfigField<double[]> TURN_LEFT_WHEELS = wheels("turnLeftWheels", c -> c.wheels().turnLeft(),
            "wheel speeds of Turn left, rad/s; e.g. [-2, 2] turns in place");
    /** Wheel speeds of Turn right. */
    public static final ConfigField<double[]> TURN_RIGHT_WHEELS = wheels("turnRightWheels",
            c -> c.wheels().turnRight(), "wheel speeds of Turn right, rad/s");
    /** When the rotate behaviours fix their target heading. */
    public static final ConfigField<TargetLatch> ROTATE_LATCH = constant("rotateLatch", TargetLatch.class,
            TargetLatch.values(), c -> c.rotation().latch(),
            "when the rotate behaviours fix their target heading ([learning.md](learning.md))");
    /** Largest |ω| of the rotate behaviours. */
    public static final ConfigField<Double> ROTATE_MAX_ANGULAR_SPEED = new ConfigField<>("rotateMaxAngularSpeed",
            Double.class, null, c -> c.rotation().maxAngularSpeed(), (f, v) -> !(v > 0)
                    || !(v <= ExperimentConfig.MAX_ANGULAR_SPEED) ? bad(f, v, "must be in (0, "
                    + ExperimentConfig.MAX_ANGULAR_SPEED + "] rad/s (the wheels' 12 rad/s limit)") : null,
            "(0, " + ExperimentConfig.MAX_ANGULAR_SPEED + "] rad/s (the wheels' 12 rad/s limit)",
            "largest \\|ω\\| of the rotate behaviours' P controller, rad/s (SPEC §6 resolution)", Flag.LATER);
    /** The Q-learner. */
    public static final ConfigField<LearnerSemantics> LEARNER = constant("learner", LearnerSemantics.class,
            LearnerSemantics.values(), c -> c.learner().semantics(), "the Q-learner: `STANDARD` (SPEC §6) or `CST`"
                    + " (CST 1.6's `QLearning`, which the thesis used, §7.4; [learning.md](learning.md))", Flag.LATER);
    /** CST learner: what e means. */
    public static final ConfigField<CstOptions.EMeaning> CST_E_MEANING = constant("cstEMeaning",
            CstOptions.EMeaning.class, CstOptions.EMeaning.values(), c -> c.learner().cst().eMeaning(),
            "CST learner: what its `e` means for the thesis's ε (our resolution: e = 1 − ε, the text's meaning)",
            Flag.LATER);
    /** CST learner: which action's reward the late update credits. */
    public static final ConfigField<CstOptions.RewardAlignment> CST_REWARD_ALIGNMENT = constant("cstRewardAlignment",
            CstOptions.RewardAlignment.class, CstOptions.RewardAlignment.values(),
            c -> c.learner().cst().rewardAlignment(),
            "CST learner: which action's reward the late update credits (our resolution: the previous one)",
            Flag.LATER);
    /** CST learner: every state's actions recorded at 0 from the start. */
    public static final ConfigField<Boolean> CST_PREFILL = new ConfigField<>("cstPrefill", Boolean.class, null,
            c -> c.learner().cst().prefill(), null, "true or false", "CST learner: every state's actions recorded"
                    + " at 0 from the start (the 2018 application) or none (CST's code)", Flag.LATER);
    /** CST learner: the order of the greedy choice. */
    public static final ConfigField<CstOptions.TieOrder> CST_TIE_ORDER = constant("cstTieOrder",
            CstOptions.TieOrder.class, CstOptions.TieOrder.values(), c -> c.learner().cst().tieOrder(),
            "CST learner: the order the greedy choice walks a state's actions in", Flag.LATER);
    /** CST learner: probability that a random choice repeats the previous action. */
    public static final ConfigField<Double> CST_STICKINESS = number("cstStickiness",
            c -> c.learner().cst().stickiness(), ConfigField::unit01, UNIT,
            "CST learner: probability that a random choice repeats the previous action", Flag.LATER);
    /** How salience values become levels. */
    public static final ConfigField<StateDiscretiser.SalienceScaling> SALIENCE_SCALING = constant("salienceScaling",
            StateDiscretiser.SalienceScaling.class, StateDiscretiser.SalienceScaling.values(),
            c -> c.learner().salienceScaling(), "how salience values become levels: `MIN_MAX` (eq. 7.1) or"
                    + " `ABSOLUTE` (**beyond the thesis**: the raw values, which keep distance)", Flag.LATER);
    /** ε of the test runs. */
    public static final ConfigField<Double> TEST_EPSILON = number("testEpsilon",
            c -> c.learner().exploration().testEpsilon(), ConfigField::unit01, UNIT,
            "the probability of a random action in the test runs, under every learner and `cstEMeaning` (0: greedy)",
            Flag.LATER, Flag.TEST);
    /** Whether the table keeps learning in the test runs. */
    public static final ConfigField<Boolean> TEST_LEARNING = new ConfigField<>("testLearning", Boolean.class, null,
            c -> c.protocol().testLearning(), null, "true or false", "whether the table keeps learning in the test"
                    + " runs", Flag.LATER, Flag.TEST);
    /** The novelty reward. */
    public static final ConfigField<Double> REWARD_NOVELTY = reward("rewardNovelty", c -> c.rewards().novelty(),
            "**beyond the thesis**: added for each step that enters a 0.25 m cell not yet visited in the episode"
                    + " ([learning.md](learning.md))", Flag.LATER);
    /** The weight of a top-down map. */
    public static final ConfigField<Double> TOP_DOWN_WEIGHT = number("topDownWeight",
            c -> ExperimentConfig.topDownWeight(c.attention()), (f, v) -> !(v >= 0)
                    || !(v <= ExperimentConfig.MAX_TOP_DOWN_WEIGHT) ? bad(f, v, "must be in [0, "
                    + ExperimentConfig.MAX_TOP_DOWN_WEIGHT + "] (0: no top-down map)") : null,
            "[0, " + Range.format(ExperimentConfig.MAX_TOP_DOWN_WEIGHT) + "]", "**beyond the thesis**: the weight of"
                    + " a top-down map towards the most free space in the combined map; 0 is none"
                    + " ([attention.md](attention.md))", Flag.LATER);

    // ---- the group's code as factors (docs/resolutions.md, "What the thesis's code did")

    /** τS of the inhibition of return's kernel. */
    public static final ConfigField<Double> IOR_TAU_S_MS = number("iorTauSMs", c -> c.attention().ior().tauSMs(),
            (f, v) -> range(f, v, IOR_TIME), IOR_TIME.describe() + ", below `iorTauMMs`", "τS, the fast time constant"
                    + " of the attentional course's kernel e^(−x/τM) − e^(−x/τS), ms (SPEC §5: 100; the group's code: 1)",
            Flag.LATER);
    /** τM of the inhibition of return's kernel. */
    public static final ConfigField<Double> IOR_TAU_M_MS = number("iorTauMMs", c -> c.attention().ior().tauMMs(),
            (f, v) -> range(f, v, IOR_TIME), IOR_TIME.describe() + ", above `iorTauSMs`", "τM, the slow time constant"
                    + " of the kernel, ms (SPEC §5: 1000; the group's code: 20)", Flag.LATER);
    /** σ of the inhibition of return's spread. */
    public static final ConfigField<Double> IOR_SIGMA = number("iorSigma", c -> c.attention().ior().sigma(),
            (f, v) -> range(f, v, IOR_SPREAD), IOR_SPREAD.describe(), "σ of the Gaussian spread of a winner's course"
                    + " to the other directions, in map indices (SPEC §5: 0.5; the 2021 CST jar: 500, the same δ"
                    + " everywhere)", Flag.LATER);
    /** Which salience maps the winner-takes-all looks at. */
    public static final ConfigField<WinnerScope> WINNER_SCOPE = constant("winnerScope", WinnerScope.class,
            WinnerScope.values(), c -> c.attention().winnerScope(), "which salience maps the winner-takes-all looks"
                    + " at: `CURRENT_MAP` (SPEC §5) or `BUFFER`, the last 50 (the group's code)", Flag.LATER);
    /** What F1 makes of a sonar with nothing in range. */
    public static final ConfigField<ReadingConvention.SonarNoDetection> SONAR_NO_DETECTION = constant(
            "sonarNoDetection", ReadingConvention.SonarNoDetection.class, ReadingConvention.SonarNoDetection.values(),
            c -> c.attention().features().readings().sonar(), "a sonar with nothing in range: `RANGE`, its 1 m"
                    + " reading (SPEC §3), or `ZERO`, 0 in the learner's sonar state and, in F1, a change that counts"
                    + " only between two detections (the group's code); every agent, attentive or not", Flag.LATER);
    /** Whether the laser's readings are rounded before the feature maps. */
    public static final ConfigField<ReadingConvention.LaserRounding> LASER_ROUNDING = constant("laserRounding",
            ReadingConvention.LaserRounding.class, ReadingConvention.LaserRounding.values(),
            c -> c.attention().features().readings().laserRounding(), "the laser's readings before the feature maps:"
                    + " `NONE` (SPEC §3) or `CENTIMETRE`, rounded to 0.01 m (the group's code)", Flag.LATER);
    /** The order of the laser's readings in the feature maps. */
    public static final ConfigField<ReadingConvention.LaserOrder> LASER_ORDER = constant("laserOrder",
            ReadingConvention.LaserOrder.class, ReadingConvention.LaserOrder.values(),
            c -> c.attention().features().readings().laserOrder(), "the order of the laser's readings in the feature"
                    + " maps: `AS_SCANNED`, leftmost first like the sonars (SPEC §4), or `REVERSED`", Flag.LATER);

    // ---------------------------------------------------------------- the learner's factors beyond the thesis

    /** The progress reward, per metre moved forward. */
    public static final ConfigField<Double> REWARD_PROGRESS = reward("rewardProgress", c -> c.rewards().progress(),
            "**beyond the thesis**: added for each step that does not collide, per metre the robot moved forward"
                    + " along its heading in it ([learning.md](learning.md))", Flag.LATER);
    /** The standard learner's initial Q value. */
    public static final ConfigField<Double> Q_INIT = number("qInit", c -> c.learner().standard().initialValue(),
            ExperimentConfigChecks::reward, Range.REWARD.describe(), "**beyond the thesis**: the value every"
                    + " Q(s, a) of the `STANDARD` learner starts at (optimistic initial values when positive; the"
                    + " thesis's 0)", Flag.LATER);
    /** β of the count-based exploration bonus. */
    public static final ConfigField<Double> EXPLORATION_BONUS = number("explorationBonus",
            c -> c.learner().standard().explorationBonus(), (f, v) -> !(v >= 0) || !(v <= Range.REWARD.max())
                    ? bad(f, v, "must be in [0, " + Range.format(Range.REWARD.max()) + "] (0: no bonus)") : null,
            "[0, " + Range.format(Range.REWARD.max()) + "]", "**beyond the thesis**: β of a count-based exploration"
                    + " bonus of the `STANDARD` learner: a training update of (s, a) learns from r + β/√n(s, a), n the"
                    + " pair's training updates so far; never in the test runs; 0 is none", Flag.LATER);
    /** Double Q-learning. */
    public static final ConfigField<Boolean> DOUBLE_Q = new ConfigField<>("doubleQ", Boolean.class, null,
            c -> c.learner().standard().doubleQ(), null, "true or false", "**beyond the thesis**: double"
                    + " Q-learning for the `STANDARD` learner: two tables, each update changes one drawn with the"
                    + " learner's generator, the agent acts on their mean", Flag.LATER);

    /** Every field, in the order {@link ExperimentConfig#toJson()} writes them. */
    public static final List<ConfigField<?>> ALL = List.copyOf(DECLARED);

    private final String name;
    private final Class<T> type;
    private final T[] constants;
    private final Function<ExperimentConfig, T> get;
    private final BiFunction<String, T, String> check;
    private final String range;
    private final String meaning;
    private final List<Flag> flags;
    private final int index;

    private ConfigField(String name, Class<T> type, T[] constants, Function<ExperimentConfig, T> get,
            BiFunction<String, T, String> check, String range, String meaning, Flag... flags) {
        this.name = name;
        this.type = type;
        this.constants = constants;
        this.get = get;
        this.check = check;
        this.range = range;
        this.meaning = meaning;
        this.flags = List.of(flags);
        this.index = DECLARED.size();
        DECLARED.add(this);
    }

    /** A field of the {@link Protocol}, which checks it. */
    private static ConfigField<Integer> protocol(String name, Function<ExperimentConfig, Integer> get, Range r,
            String meaning, Flag... flags) {
        return new ConfigField<>(name, Integer.class, null, get, null, r.describe(), meaning, flags);
    }

    private static ConfigField<Double> number(String name, Function<ExperimentConfig, Double> get,
            BiFunction<String, Double, String> check, String range, String meaning, Flag... flags) {
        return new ConfigField<>(name, Double.class, null, get, check, range, meaning, flags);
    }

    private static ConfigField<Double> reward(String name, Function<ExperimentConfig, Double> get, String meaning,
            Flag... flags) {
        return number(name, get, ExperimentConfigChecks::reward, Range.REWARD.describe(), meaning, flags);
    }

    private static ConfigField<double[]> wheels(String name, Function<ExperimentConfig, WheelCommand> get,
            String meaning) {
        return new ConfigField<>(name, double[].class, null, c -> pair(get.apply(c)), ExperimentConfigChecks::wheels,
                "two speeds, each in " + Range.WHEEL_SPEED.describe() + " (the wheels' limit)", meaning);
    }

    private static <E extends Enum<E>> ConfigField<E> constant(String name, Class<E> type, E[] constants,
            Function<ExperimentConfig, E> get, String meaning, Flag... flags) {
        return new ConfigField<>(name, type, constants, get, (f, v) -> notNull(f, v, constants),
                ExperimentConfigJson.alternatives(constants), meaning, flags);
    }

    private static String unit01(String field, double v) {
        return unit(field, v, true);
    }

    /** @return {left, right} */
    static double[] pair(WheelCommand w) {
        return new double[] {w.left(), w.right()};
    }

    /** @return the field of this JSON name, null if none */
    static ConfigField<?> named(String name) {
        for (ConfigField<?> f : ALL) {
            if (f.name.equals(name)) {
                return f;
            }
        }
        return null;
    }

    /** @return the JSON name */
    public String name() {
        return name;
    }

    /** @return what the field means, in Markdown */
    public String meaning() {
        return meaning;
    }

    /** @return its valid values, in Markdown */
    public String validRange() {
        return range;
    }

    /** @return whether it was added after the first results format: written only when not its default */
    public boolean later() {
        return flags.contains(Flag.LATER);
    }

    /** @return whether only the test runs read it (a training checkpoint holds nothing of it) */
    public boolean testOnly() {
        return flags.contains(Flag.TEST);
    }

    /** @return its value in {@code c} (a pair of wheel speeds as a new array) */
    public T get(ExperimentConfig c) {
        return get.apply(c);
    }

    /** @return its value in {@link ExperimentConfig#defaults()} */
    public T defaultValue() {
        return get(ExperimentConfig.defaults());
    }

    /** @return the Java type of its value */
    Class<T> type() {
        return type;
    }

    /** @return the constants of an enum field, null for another */
    T[] constants() {
        return constants == null ? null : constants.clone();
    }

    /** @return position in {@link #ALL} */
    int index() {
        return index;
    }

    /**
     * @return null when {@code value} is valid here, else {@code field 'NAME' RULE, got VALUE}; the
     *         {@link Protocol}'s fields are checked by the protocol
     */
    String problem(Object value) {
        return check == null ? null : check.apply(name, type.cast(value));
    }

    private static <T> T get(Object[] values, ConfigField<T> f) {
        return f.type.cast(values[f.index]);
    }

    private static WheelCommand wheel(Object[] values, ConfigField<double[]> f) {
        double[] w = get(values, f);
        return new WheelCommand(w[0], w[1]);
    }

    /**
     * Writes the fields into the typed model: checks every field (the {@link Protocol}'s first, then
     * the rest in {@link #ALL}'s order) and assembles the records.
     *
     * @param values every field's value, by {@link #index()}
     * @param source names the values in errors
     * @throws IllegalArgumentException naming the source, the field and the value, if a value is out of range
     */
    static ExperimentConfig assemble(Object[] values, String source) {
        Protocol protocol;
        try {
            protocol = new Protocol(get(values, EPISODES), get(values, MAX_ACTIONS), get(values, TEST_RUNS),
                    get(values, TEST_MAX_ACTIONS), get(values, TEST_LEARNING), get(values, CHECKPOINT_EVERY),
                    get(values, WINDOW_SIZE), get(values, MIN_START_CLEARANCE), get(values, CYCLE_PERIOD_MS));
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException(source + ": " + e.getMessage(), e);
        }
        for (ConfigField<?> f : ALL) {
            String p = f.problem(values[f.index]);
            if (p != null) {
                throw new IllegalArgumentException(source + ": " + p);
            }
        }
        if (get(values, LEARNER) == LearnerSemantics.CST) {
            for (ConfigField<?> f : List.of(Q_INIT, EXPLORATION_BONUS, DOUBLE_Q)) {
                if (!ExperimentConfigJson.node(values[f.index]).equals(ExperimentConfigJson.node(f.defaultValue()))) {
                    throw new IllegalArgumentException(source + ": " + bad(f.name, values[f.index],
                            "is the STANDARD learner's and must keep its default under learner CST (set 'learner' to"
                            + " STANDARD with it)"));
                }
            }
        }
        CstOptions cst = new CstOptions(get(values, CST_E_MEANING), get(values, CST_REWARD_ALIGNMENT),
                get(values, CST_PREFILL), get(values, CST_TIE_ORDER), get(values, CST_STICKINESS));
        AgentSpec.Exploration exploration = new AgentSpec.Exploration(get(values, EPSILON_START),
                get(values, EPSILON_END), get(values, TEST_EPSILON));
        AgentSpec.Learner learner = new AgentSpec.Learner(get(values, LEARNER), cst, get(values, ALPHA),
                get(values, GAMMA), get(values, TAU), get(values, LAMBDA), get(values, SALIENCE_SCALING), exploration,
                new StandardOptions(get(values, Q_INIT), get(values, EXPLORATION_BONUS), get(values, DOUBLE_Q)));
        AgentSpec.Rewards rewards = new AgentSpec.Rewards(get(values, REWARD_FORWARD), get(values, REWARD_TURN),
                get(values, REWARD_DO_NOTHING), get(values, REWARD_COLLISION), get(values, REWARD_NOVELTY))
                .withProgress(get(values, REWARD_PROGRESS));
        AgentSpec.Wheels wheels = new AgentSpec.Wheels(wheel(values, FORWARD_WHEELS), wheel(values, TURN_LEFT_WHEELS),
                wheel(values, TURN_RIGHT_WHEELS));
        AgentSpec.Rotation rotation = new AgentSpec.Rotation(get(values, ROTATE_MAX_ANGULAR_SPEED),
                get(values, ROTATE_LATCH));
        double tauS = get(values, IOR_TAU_S_MS);
        double tauM = get(values, IOR_TAU_M_MS);
        if (!(tauS < tauM)) {
            throw new IllegalArgumentException(source + ": " + bad(IOR_TAU_S_MS.name, tauS, "must be below field '"
                    + IOR_TAU_M_MS.name + "' (" + tauM + "), so that the kernel excites"));
        }
        IorParameters d = IorParameters.DEFAULTS;
        IorParameters ior = new IorParameters(d.preMs(), d.excitationMs(), d.inhibitionMs(), tauS, tauM,
                get(values, IOR_SIGMA));
        ReadingConvention readings = new ReadingConvention(get(values, SONAR_NO_DETECTION), get(values, LASER_ROUNDING),
                get(values, LASER_ORDER));
        return new ExperimentConfig(protocol, learner, rewards, wheels, rotation,
                ExperimentConfig.attention(get(values, DIRECTION_SCORE), get(values, TOP_DOWN_WEIGHT), ior,
                        get(values, WINNER_SCOPE), readings));
    }

    /**
     * The table of docs/reproduction-howto.md: a row per field, in {@link #ALL}'s order, its
     * default as {@code config.json} writes it; the {@link #later()} fields say that a file has
     * them only when they are not their defaults.
     *
     * @return the Markdown table, newline-terminated
     */
    public static String markdownTable() {
        StringBuilder sb = new StringBuilder("| field | default | valid range | meaning |\n|---|---|---|---|\n");
        for (ConfigField<?> f : ALL) {
            Object d = f.defaultValue();
            String text = d instanceof double[] w ? Arrays.toString(w) : ExperimentConfigJson.node(d).toString();
            sb.append("| `").append(f.name).append("` | `").append(text).append("` | ").append(f.range).append(" | ")
                    .append(f.meaning).append(f.later() ? " *(written only when not the default)*" : "").append(" |\n");
        }
        return sb.toString();
    }

    /** @return the JSON name */
    @Override
    public String toString() {
        return name;
    }

}

package io.github.conaim.agent;

import io.github.conaim.attention.ExponentialInhibitionOfReturn;
import io.github.conaim.attention.pioneer.AttentionPathway;
import io.github.conaim.core.Mind;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.EpisodeListener;
import io.github.conaim.learning.RewardFunction;
import io.github.conaim.robot.LaserScanner;
import io.github.conaim.robot.Pose;
import io.github.conaim.robot.PoseSensor;
import io.github.conaim.robot.SimulatedBody;
import io.github.conaim.robot.SonarArray;
import io.github.conaim.robot.WorldView;
import io.github.conaim.sensory.TimedMap;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.SplittableRandom;

/**
 * A Gym-style environment for a learner of one's own: the agent's mind (senses, attention
 * pathway, state discretiser, behaviours, motor) wired as {@link LearningAgent} wires it, without
 * the Q-learner; the caller chooses each action from the observation.
 *
 * <ul>
 *   <li>{@link #reset(long)}: the body is put at a start drawn with the seed
 *       ({@link SimulatedBody#resetRandom}), perception is forgotten, and the mind senses:
 *       the first observation;</li>
 *   <li>{@link #reset()}: the same with the environment's next seed (see there): a sequence of
 *       seedless resets continues deterministically from the last seeded one;</li>
 *   <li>{@link #step(Action)}: the behaviours and the motor carry out the action, the body
 *       steps, the mind senses again; the reward is the spec's (or the builder's)
 *       {@link RewardFunction} of that step; a collision terminates the episode, the action
 *       limit truncates it;</li>
 *   <li>{@link #observationSpace()} and {@link #actionSpace()}: what each observation field and
 *       action index is, its shape and range;</li>
 *   <li>{@link #render()}, {@link #render(Path)}: a picture of the world, for a body that has a
 *       {@link WorldView} (the simulated world does);</li>
 *   <li>{@link #close()}: the environment is done with; it refuses to reset, step or render
 *       after it.</li>
 * </ul>
 * Each cycle is one {@link Mind} cycle split in two ({@link Mind#stepUntil}, {@link Mind#finishStep}):
 * exactly the codelets and order of a learning agent's cycle, with the decision between them, run
 * by a {@link CycleDriver} with the decision from outside (the same end rule as an {@link Episode}).
 * Deterministic: the same spec, body, seeds and actions give the same observations. Not
 * thread-safe: one thread at a time (a {@link VectorEnvironment} steps several, each on its own body).
 *
 * <pre>{@code
 * SimOutsideCommunication body = SimOutsideCommunication.of(new SceneLoader().loadStandard("static"));
 * Environment env = LearningAgent.builder(AgentSpec.thesis(true, StateMode.SALIENCE, ActionSet.GO_TO_SALIENCE), body)
 *         .buildEnvironment(700);
 * Environment.Observation o = env.reset(1L).observation();
 * Environment.StepResult r = env.step(Action.MOVE_FORWARD);
 * }</pre>
 */
public final class Environment implements Env {

    /**
     * What the agent perceives after a cycle's sensing, as copies: a dictionary-style observation
     * (Gymnasium's {@code Dict}), field name to value, in {@link #observationSpace()}'s order. A
     * box field's value is a {@code double[]}, a discrete field's an {@link Integer}; an absent field
     * (a non-attentive agent's laser and salience) is not in it. The thesis's fields have accessors
     * of their own ({@link #sonar()}, {@link #laser()}, {@link #salience()}, {@link #winner()},
     * {@link #state()}); every sense that declares an observation space adds its reading under its
     * name ({@link #get}, {@link #box}). Immutable: arrays are copied in and out.
     */
    public static final class Observation {

        private final ObservationMap fields;

        private Observation(ObservationMap fields) {
            this.fields = fields;
        }

        /**
         * The thesis's five fields.
         *
         * @param sonar    the range readings in metres
         * @param laser    the laser readings in metres, or null for a non-attentive spec
         * @param salience the salience map, or null for a non-attentive spec (or before it has one)
         * @param winner   the attentional winner's index, or −1 when there is none
         * @param state    the discretised state of eq. 7.1, the index a tabular learner uses
         */
        public Observation(double[] sonar, double[] laser, double[] salience, int winner, int state) {
            this(ObservationMap.thesis(sonar, laser, salience, winner, state));
        }

        /**
         * @param fields field name to value, in order: {@code double[]} (copied) or {@link Integer};
         *               a null value leaves the field out
         * @return the observation
         * @throws IllegalArgumentException on a value of another type
         */
        public static Observation of(Map<String, ?> fields) {
            return new Observation(ObservationMap.of(fields));
        }

        /** @return the range readings in metres (a copy) */
        public double[] sonar() {
            return fields.box("sonar");
        }

        /** @return the laser readings in metres (a copy), or null for a non-attentive spec */
        public double[] laser() {
            return fields.box("laser");
        }

        /** @return the salience map (a copy), or null for a non-attentive spec */
        public double[] salience() {
            return fields.box("salience");
        }

        /** @return the attentional winner's index, or −1 when there is none */
        public int winner() {
            Integer w = fields.discrete("winner");
            return w == null ? -1 : w;
        }

        /** @return the discretised state, or −1 for an observation without one */
        public int state() {
            Integer v = fields.discrete("state");
            return v == null ? -1 : v;
        }

        /** @return the names of the fields it holds, in order */
        public List<String> names() {
            return fields.names();
        }

        /** @return field {@code name}'s value ({@code double[]}, a copy, or {@link Integer}), or null when it holds none */
        public Object get(String name) {
            return fields.get(name);
        }

        /** @return box field {@code name}'s values (a copy), or null when it holds none or it is not a box */
        public double[] box(String name) {
            return fields.box(name);
        }

        /** @return discrete field {@code name}'s value, or null when it holds none or it is not discrete */
        public Integer discrete(String name) {
            return fields.discrete(name);
        }

        /**
         * @return every field in order in one array: a box's values, a discrete field's value as one
         *         real; the layout of {@link ObservationSpace#flat()} for an observation of that
         *         space ({@link ObservationSpace#flatten} writes into an array of one's own)
         */
        public double[] flatten() {
            return fields.flatten();
        }

        /** @return whether {@code o} holds the same fields, in the same order, with equal values (arrays element by element) */
        @Override
        public boolean equals(Object o) {
            return o instanceof Observation b && fields.equals(b.fields);
        }

        @Override
        public int hashCode() {
            return fields.hashCode();
        }

        @Override
        public String toString() {
            return fields.toString();
        }
    }

    static final List<String> THESIS_FIELDS = List.of("sonar", "laser", "salience", "winner", "state");

    /**
     * What came with an observation.
     *
     * @param episode  the episode's number, counted from 0 by the resets
     * @param seed     the seed the episode started with ({@link #reset(long)}'s, or the one
     *                 {@link #reset()} drew)
     * @param actions  the actions executed in the episode so far
     * @param timeMs   the body's simulated time
     * @param pose     the body's pose, or null when it has no {@link PoseSensor}
     * @param collided whether the body has collided
     * @param extra    what wrappers add, by key (e.g. {@code episode} from
     *                 {@link RecordEpisodeStatistics}), in insertion order; empty from the environment
     */
    public record Info(int episode, long seed, int actions, long timeMs, Pose pose, boolean collided,
            Map<String, Object> extra) {

        /** Copies the extra entries. */
        public Info {
            extra = extra.isEmpty() ? Map.of() : Collections.unmodifiableMap(new LinkedHashMap<>(extra));
        }

        /** An environment's own information, with no extra entry. */
        public Info(int episode, long seed, int actions, long timeMs, Pose pose, boolean collided) {
            this(episode, seed, actions, timeMs, pose, collided, Map.of());
        }

        /**
         * @param key   the entry's key
         * @param value its value, not null
         * @return this information with the entry added (or replaced)
         */
        public Info with(String key, Object value) {
            Map<String, Object> m = new LinkedHashMap<>(extra);
            m.put(Objects.requireNonNull(key, "key"), Objects.requireNonNull(value, "value"));
            return new Info(episode, seed, actions, timeMs, pose, collided, m);
        }

        @Override
        public String toString() {
            return "Info[episode=" + episode + ", seed=" + seed + ", actions=" + actions + ", timeMs=" + timeMs
                    + ", pose=" + pose + ", collided=" + collided + (extra.isEmpty() ? "" : ", extra=" + extra) + "]";
        }
    }

    /**
     * What {@link #step} returns.
     *
     * @param observation the observation after the action
     * @param reward      the reward of the step
     * @param terminated  the step ended in a collision
     * @param truncated   the step reached the action limit without a collision
     * @param info        the step's information
     */
    public record StepResult(Observation observation, double reward, boolean terminated, boolean truncated,
            Info info) {

        /** @return whether the episode is over */
        public boolean done() {
            return terminated || truncated;
        }
    }

    /**
     * What {@link #reset} returns.
     *
     * @param observation the first observation
     * @param info        the start's information
     */
    public record Reset(Observation observation, Info info) {
    }

    /** The seed of the generator {@link #reset()} draws from until the first {@link #reset(long)}. */
    public static final long DEFAULT_SEED = 0L;

    private final AgentSpec spec;
    private final SimulatedBody body;
    private final MindWiring.Wiring w;
    private final int maxActions;
    private final CycleDriver driver;
    private final EnvSpec envSpec;
    private final List<Sense.Installed> observedSenses;
    private CycleDriver.End lastEnd = CycleDriver.End.NONE;
    private final ObservationSpace observationSpace;
    private final ActionSpace actionSpace;
    /** What {@link #random()}'s seed differs from the reset's seed by, so that the two generators differ. */
    public static final long RANDOM_SALT = 0x9E3779B97F4A7C15L;

    private SplittableRandom seeds = new SplittableRandom(DEFAULT_SEED);
    private SplittableRandom random = new SplittableRandom(DEFAULT_SEED ^ RANDOM_SALT);
    private long seed;
    private int episode = -1;
    private int state;
    private boolean open;
    private boolean closed;

    Environment(MindWiring.Assembly b, EnvSpec envSpec) {
        this.envSpec = envSpec;
        int maxActions = envSpec.maxEpisodeSteps();
        if (!(b.body() instanceof SimulatedBody sb)) {
            throw new IllegalArgumentException("the body " + b.body().getClass().getName()
                    + " is not a SimulatedBody (reset, step, collision), which an environment needs");
        }
        this.body = sb;
        this.maxActions = maxActions;
        this.w = MindWiring.wire(b, false);
        this.driver = CycleDriver.outside(w.mind(), sb, w.action(), maxActions);
        this.spec = b.spec();
        this.observationSpace = EnvironmentSpaces.observationSpace(b, w);
        this.observedSenses = EnvironmentSpaces.observedSenses(b, w);
        this.actionSpace = EnvironmentSpaces.actionSpace(spec.actions());
    }

    /**
     * Starts an episode: the body at a start drawn with {@code seed}, perception forgotten, the
     * first observation sensed. An open cycle of the last episode is finished first, with no
     * action chosen (the body is not stepped). It also reseeds the generator of the seedless
     * {@link #reset()}s that follow: {@code new SplittableRandom(seed)}.
     *
     * @param seed the seed of the start and of the body's random choices
     * @return the first observation and its information
     * @throws IllegalStateException after {@link #close()}
     */
    @Override
    public Reset reset(long seed) {
        requireNotClosed("reset");
        seeds = new SplittableRandom(seed);
        random = new SplittableRandom(seed ^ RANDOM_SALT);
        return start(seed);
    }

    /**
     * Starts an episode as {@link #reset(long)} does, with the next seed of the environment's
     * generator: {@code seeds.nextLong()}, {@code seeds} the {@code new SplittableRandom(s)} of
     * the last {@code reset(s)} (before any, of {@value #DEFAULT_SEED}). So {@code reset(7); reset()}
     * start with the seeds 7 and {@code new SplittableRandom(7).nextLong()}: the same calls give the
     * same episodes; {@link Info#seed()} tells the seed drawn, and {@code reset(thatSeed)} replays it.
     *
     * @return the first observation and its information
     * @throws IllegalStateException after {@link #close()}
     */
    @Override
    public Reset reset() {
        requireNotClosed("reset");
        return start(seeds.nextLong());
    }

    private Reset start(long episodeSeed) {
        driver.abandon();
        body.resetRandom(episodeSeed);
        seed = episodeSeed;
        if (w.senses().attention() != null) {
            w.senses().attention().reset();
        }
        episode++;
        driver.begin(episode);
        for (EpisodeListener l : w.behaviourListeners()) {
            l.episodeStarted(episode);
        }
        driver.toDecision();
        open = true;
        Observation o = observe();
        state = o.state();
        return new Reset(o, info());
    }

    /**
     * Carries out one action and senses its outcome.
     *
     * @param action an action of the spec's set
     * @return the observation, the reward and whether the episode ended
     * @throws IllegalStateException    before {@link #reset}, after the episode ended, or after
     *                                  {@link #close()}
     * @throws IllegalArgumentException if the action is not in the spec's set
     */
    public StepResult step(Action action) {
        double r = advance(check(action));
        return new StepResult(observe(), r, lastEnd == CycleDriver.End.TERMINATED,
                lastEnd == CycleDriver.End.TRUNCATED, info());
    }

    private Action check(Action action) {
        Objects.requireNonNull(action, "action");
        requireNotClosed("step");
        if (!open) {
            throw new IllegalStateException(episode < 0 ? "call reset(seed) or reset() before step"
                    : "episode " + episode + " is over: call reset(seed) or reset()");
        }
        if (spec.actions().indexOf(action) < 0) {
            throw new IllegalArgumentException("action " + action.name() + " is not one of " + spec.actions());
        }
        return action;
    }

    /** The rest of the cycle and the next one's first part; the reward of the step. */
    private double advance(Action action) {
        CycleDriver.End end = driver.complete(action, CycleDriver.Hooks.NONE);
        driver.toDecision();
        int next = (Integer) w.state().getI();
        double r = w.rewards().reward(new RewardFunction.Step(action, state, next, end == CycleDriver.End.TERMINATED));
        if (!Double.isFinite(r)) {
            throw new IllegalStateException("the reward function returned " + r);
        }
        state = next;
        lastEnd = end;
        open = !end.over();
        return r;
    }

    /** {@link #step(int)} into {@code out} (flattened), no result objects; the reward, the end in {@link #lastEnd()}. */
    double stepFlat(int index, double[] out) {
        double r = advance(check(spec.actions().get(index)));
        EnvironmentSpaces.flatten(w, observedSenses, observationSpace, out);
        return r;
    }

    CycleDriver.End lastEnd() {
        return lastEnd;
    }

    Reset current() { // the observation and information the mind and body hold now
        return new Reset(observe(), info());
    }

    /**
     * @param index a Q-table index of the spec's action set, in {@link #actionSpace()}
     * @return as {@link #step(Action)}
     * @throws IllegalArgumentException if the index is not in {@link #actionSpace()}
     * @throws IllegalStateException    as {@link #step(Action)}
     */
    @Override
    public StepResult step(int index) {
        if (!actionSpace.contains(index)) {
            requireNotClosed("step");
            throw new IllegalArgumentException("action index " + index + " is outside 0 … " + (actionSpace.size() - 1)
                    + " " + actionSpace.names());
        }
        return step(spec.actions().get(index));
    }

    /** @return the actions, in index order */
    public ActionSet actions() {
        return spec.actions();
    }

    /** @return the number of discretised states (the observations' {@code state} is below it) */
    public int stateCount() {
        return w.encoder().stateCount();
    }

    /**
     * The action indices {@link #step(int)} takes: {@code Discrete(actions().size())}, index i
     * the spec's i-th action.
     *
     * @return the action space
     */
    @Override
    public ActionSpace actionSpace() {
        return actionSpace;
    }

    /**
     * What each field of an {@link Observation} is, its shape and range, for this spec and body:
     * sonar {@code [0, R]} m (R the body's {@link SonarArray#getSonarRange()}), laser
     * {@code [0, R]} m ({@link LaserScanner#getLaserRange()}; absent without attention), each
     * further sense's declared space, the salience map (bounded for the thesis's pathway by the
     * feature weights and SPEC §5's {@link ExponentialInhibitionOfReturn}, unbounded beyond it;
     * absent without attention), the winner {@code −1 … n − 1}, the state
     * {@code 0 … stateCount() − 1}. The derivation of each bound is in {@code EnvironmentSpaces}.
     *
     * @return the observation space
     */
    @Override
    public ObservationSpace observationSpace() {
        return observationSpace;
    }

    /**
     * @return the width in pixels of {@link #render()}'s pictures
     * @throws UnsupportedOperationException if the body has no {@link WorldView}
     */
    public int renderWidth() {
        return view().viewWidth();
    }

    /**
     * @return the height in pixels of {@link #render()}'s pictures
     * @throws UnsupportedOperationException if the body has no {@link WorldView}
     */
    public int renderHeight() {
        return view().viewHeight();
    }

    /** @return whether {@link #render()} can draw this environment's body (it has a {@link WorldView}) */
    public boolean canRender() {
        return body instanceof WorldView;
    }

    /**
     * Draws the world as it is now, with the mind's current winner and salience map overlaid
     * (for the simulated world: walls, obstacles, robots, laser rays, sonar cones, the winner's
     * direction and a salience bar strip, by {@code sim.WorldRenderer}).
     *
     * @return a new RGB picture of {@link #renderWidth()} × {@link #renderHeight()} pixels
     * @throws UnsupportedOperationException if the body has no {@link WorldView}
     * @throws IllegalStateException         after {@link #close()}
     */
    public BufferedImage render() {
        requireNotClosed("render");
        WorldView v = view();
        AttentionPathway a = w.senses().attention();
        TimedMap salience = a == null ? null : a.salience();
        return v.drawView(a == null ? -1 : a.winner(), salience == null ? null : salience.toArray(), "");
    }

    /**
     * Writes {@link #render()}'s picture to {@code file} as PNG, atomically (a temporary file,
     * then a rename), creating the parent folders. PNG only: no vector format (the library has no
     * SVG writer among its dependencies), whatever the file's name ends with.
     *
     * @param file where to write
     * @return {@code file}
     * @throws java.io.UncheckedIOException naming the file if it cannot be written
     * @throws UnsupportedOperationException if the body has no {@link WorldView}
     * @throws IllegalStateException         after {@link #close()}
     */
    public Path render(Path file) {
        return EnvironmentSpaces.writePng(render(), Objects.requireNonNull(file, "file"));
    }

    /**
     * Closes the environment: {@link #reset}, {@link #step} and {@link #render} throw an
     * {@link IllegalStateException} after it; the spaces, the spec and the mind's memories can
     * still be read. Idempotent.
     */
    @Override
    public void close() {
        closed = true;
        open = false;
    }

    /** @return whether {@link #close()} has been called */
    @Override
    public boolean isClosed() {
        return closed;
    }

    /** @return the action limit: the step that reaches it is truncated */
    public int maxActions() {
        return maxActions;
    }

    /**
     * The environment's own seeded generator, Gymnasium's {@code np_random}: for a caller's random
     * choices, e.g. {@code env.actionSpace().sample(env.random())}. {@link #reset(long) reset(seed)}
     * reseeds it, {@code new SplittableRandom(seed ^ }{@link #RANDOM_SALT}{@code )} (before any,
     * with {@link #DEFAULT_SEED}); the environment itself never draws from it, so using it changes
     * no observation.
     *
     * @return the generator
     */
    @Override
    public SplittableRandom random() {
        return random;
    }

    /** @return this environment */
    @Override
    public Environment unwrapped() {
        return this;
    }

    /** @return what the environment was made as: the registry's id, profile and metadata, or {@link EnvSpec#custom} */
    @Override
    public EnvSpec envSpec() {
        return envSpec;
    }

    /** @return the spec the environment's mind was built from */
    public AgentSpec spec() {
        return spec;
    }

    /** @return the mind, for reading its memories */
    public Mind mind() {
        return w.mind();
    }

    /** @return the body, for {@link VectorEnvironment}'s check that no two environments share one */
    SimulatedBody body() {
        return body;
    }

    private void requireNotClosed(String what) {
        if (closed) {
            throw new IllegalStateException("cannot " + what + ": the environment is closed");
        }
    }

    private WorldView view() {
        if (!(body instanceof WorldView v)) {
            throw new UnsupportedOperationException("the body " + body.getClass().getName()
                    + " cannot be drawn: it has no WorldView");
        }
        return v;
    }


    private Observation observe() {
        return EnvironmentSpaces.observe(w, observedSenses);
    }

    private Info info() {
        Pose pose = body instanceof PoseSensor p ? p.getGroundTruth().getData() : null;
        return new Info(episode, seed, driver.actions(), body.getTimeMs(), pose, body.isCollided());
    }
}

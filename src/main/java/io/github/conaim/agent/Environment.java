package io.github.conaim.agent;

import io.github.conaim.attention.pioneer.AttentionPathway;
import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.Mind;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.EpisodeListener;
import io.github.conaim.learning.RewardFunction;
import io.github.conaim.robot.Pose;
import io.github.conaim.robot.PoseSensor;
import io.github.conaim.robot.SimulatedBody;
import io.github.conaim.sensory.TimedMap;
import java.util.Objects;

/**
 * A Gym-style environment for a learner of one's own: the agent's mind (senses, attention
 * pathway, state discretiser, behaviours, motor) wired as {@link LearningAgent} wires it, without
 * the Q-learner; the caller chooses each action from the observation.
 *
 * <ul>
 *   <li>{@link #reset(long)}: the body is put at a start drawn with the seed
 *       ({@link SimulatedBody#resetRandom}), perception is forgotten, and the mind senses:
 *       the first observation;</li>
 *   <li>{@link #step(Action)}: the behaviours and the motor carry out the action, the body
 *       steps, the mind senses again; the reward is the spec's (or the builder's)
 *       {@link RewardFunction} of that step; a collision terminates the episode, the action
 *       limit truncates it.</li>
 * </ul>
 * Each cycle is one {@link Mind} cycle split in two ({@link Mind#stepUntil}, {@link Mind#finishStep}):
 * exactly the codelets and order of a learning agent's cycle, with the decision between them.
 * Deterministic: the same spec, body, seeds and actions give the same observations.
 *
 * <pre>{@code
 * SimOutsideCommunication body = SimOutsideCommunication.of(new SceneLoader().loadStandard("static"));
 * Environment env = LearningAgent.builder(AgentSpec.thesis(true, StateMode.SALIENCE, ActionSet.GO_TO_SALIENCE), body)
 *         .buildEnvironment(700);
 * Environment.Observation o = env.reset(1L).observation();
 * Environment.StepResult r = env.step(Action.MOVE_FORWARD);
 * }</pre>
 */
public final class Environment {

    /**
     * What the agent perceives after a cycle's sensing, as copies.
     *
     * @param sonar    the range readings in metres
     * @param laser    the laser readings in metres, or null for a non-attentive spec
     * @param salience the salience map, or null for a non-attentive spec (or before it has one)
     * @param winner   the attentional winner's index, or −1 when there is none
     * @param state    the discretised state of eq. 7.1, the index a tabular learner uses
     */
    public record Observation(double[] sonar, double[] laser, double[] salience, int winner, int state) {

        /** Copies the arrays. */
        public Observation {
            sonar = copy(sonar);
            laser = copy(laser);
            salience = copy(salience);
        }

        @Override
        public double[] sonar() {
            return copy(sonar);
        }

        @Override
        public double[] laser() {
            return copy(laser);
        }

        @Override
        public double[] salience() {
            return copy(salience);
        }

        private static double[] copy(double[] a) {
            return a == null ? null : a.clone();
        }
    }

    /**
     * What came with an observation.
     *
     * @param episode  the episode's number, counted from 0 by the resets
     * @param actions  the actions executed in the episode so far
     * @param timeMs   the body's simulated time
     * @param pose     the body's pose, or null when it has no {@link PoseSensor}
     * @param collided whether the body has collided
     */
    public record Info(int episode, int actions, long timeMs, Pose pose, boolean collided) {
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

    private final AgentSpec spec;
    private final SimulatedBody body;
    private final MindWiring.Wiring w;
    private final int maxActions;
    private int episode = -1;
    private int actions;
    private int state;
    private boolean open;

    Environment(MindWiring.Assembly b, int maxActions) {
        if (maxActions <= 0) {
            throw new IllegalArgumentException("maxActions must be positive, got " + maxActions);
        }
        if (!(b.body() instanceof SimulatedBody sb)) {
            throw new IllegalArgumentException("the body " + b.body().getClass().getName()
                    + " is not a SimulatedBody (reset, step, collision), which an environment needs");
        }
        this.body = sb;
        this.maxActions = maxActions;
        this.w = MindWiring.wire(b, false);
        this.spec = b.spec();
    }

    /**
     * Starts an episode: the body at a start drawn with {@code seed}, perception forgotten, the
     * first observation sensed. An open cycle of the last episode is finished first, with no
     * action chosen (the body is not stepped).
     *
     * @param seed the seed of the start and of the body's random choices
     * @return the first observation and its information
     */
    public Reset reset(long seed) {
        Mind mind = w.mind();
        if (mind.isCycleOpen()) {
            w.action().setI(null);
            mind.finishStep();
        }
        body.resetRandom(seed);
        if (w.senses().attention() != null) {
            w.senses().attention().reset();
        }
        episode++;
        actions = 0;
        for (EpisodeListener l : w.behaviourListeners()) {
            l.episodeStarted(episode);
        }
        mind.stepUntil(CyclePhase.BEHAVIOR);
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
     * @throws IllegalStateException    before {@link #reset} or after the episode ended
     * @throws IllegalArgumentException if the action is not in the spec's set
     */
    public StepResult step(Action action) {
        Objects.requireNonNull(action, "action");
        if (!open) {
            throw new IllegalStateException(episode < 0 ? "call reset(seed) before step"
                    : "episode " + episode + " is over: call reset(seed)");
        }
        if (spec.actions().indexOf(action) < 0) {
            throw new IllegalArgumentException("action " + action.name() + " is not one of " + spec.actions());
        }
        Mind mind = w.mind();
        w.action().setI(action);
        mind.finishStep();
        body.step();
        actions++;
        boolean collided = body.isCollided();
        mind.stepUntil(CyclePhase.BEHAVIOR);
        Observation o = observe();
        double r = w.rewards().reward(new RewardFunction.Step(action, state, o.state(), collided));
        if (!Double.isFinite(r)) {
            throw new IllegalStateException("the reward function returned " + r);
        }
        state = o.state();
        boolean truncated = !collided && actions == maxActions;
        open = !collided && !truncated;
        return new StepResult(o, r, collided, truncated, info());
    }

    /**
     * @param index a Q-table index of the spec's action set
     * @return as {@link #step(Action)}
     */
    public StepResult step(int index) {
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

    /** @return the spec the environment's mind was built from */
    public AgentSpec spec() {
        return spec;
    }

    /** @return the mind, for reading its memories */
    public Mind mind() {
        return w.mind();
    }

    private Observation observe() {
        AttentionPathway a = w.senses().attention();
        double[] sonar = (double[]) w.senses().sonar().getI();
        double[] laser = a == null ? null : (double[]) a.getLaserMemory().getI();
        TimedMap salience = a == null ? null : a.salience();
        return new Observation(sonar, laser, salience == null ? null : salience.toArray(),
                a == null ? -1 : a.winner(), (Integer) w.state().getI());
    }

    private Info info() {
        Pose pose = body instanceof PoseSensor p ? p.getGroundTruth().getData() : null;
        return new Info(episode, actions, body.getTimeMs(), pose, body.isCollided());
    }
}

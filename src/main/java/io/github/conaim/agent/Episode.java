package io.github.conaim.agent;

import io.github.conaim.learning.LearnerCodelet;
import io.github.conaim.robot.SimulatedBody;
import java.util.Objects;

/**
 * One episode of an {@link EpisodicAgent} (a {@link LearningAgent}, or any mind with a
 * {@link LearnerCodelet}) on a {@link SimulatedBody}: the protocol every runner
 * uses (training, greedy tests, the demo, the Piagetian runs). Per cycle, as {@link CycleDriver} runs it:
 * <ol>
 *   <li>the mind steps: perception, state, the learner (which rewards and updates the previous
 *       action and chooses the next), behaviours, motor;</li>
 *   <li>{@link Observer#afterMind} sees the mind's state;</li>
 *   <li>the body steps: the chosen action is executed;</li>
 *   <li>{@link Observer#afterBody} sees the body;</li>
 *   <li>a collision ends the episode ({@link LearnerCodelet#endEpisodeTerminal()}); the action
 *       limit truncates it ({@link LearnerCodelet#endEpisodeTruncated()}). When the learner then
 *       asks for a final cycle (a truncated step bootstraps from the next state; the CST learner
 *       has no terminal case), the episode runs it: one more mind step, no body step, not
 *       observed.</li>
 * </ol>
 * The body is placed by the caller before {@link #begin}; the agent's perception is reset and
 * the learner's episode opened here. An agent without a learner (a {@link LookingAgent}) runs
 * the same cycles with no learning: its outcome has no reward and no action counts.
 *
 * <pre>{@code
 * Pose start = body.resetRandom(seed);
 * Episode.Outcome o = Episode.run(agent, body, 0, 700, Episode.Observer.NONE);
 * }</pre>
 */
public final class Episode {

    /** Sees each cycle of an episode; both methods default to doing nothing. */
    public interface Observer {

        /** Observes nothing. */
        Observer NONE = new Observer() {
        };

        /**
         * After the mind's step of cycle {@code t} (0-based), before the body executes its action.
         *
         * @param agent the agent
         * @param t     the cycle, 0 for the first
         */
        default void afterMind(EpisodicAgent agent, int t) {
        }

        /**
         * After the body's step of cycle {@code t}: {@code t + 1} actions have been executed.
         *
         * @param body the body
         * @param t    the cycle, 0 for the first
         */
        default void afterBody(SimulatedBody body, int t) {
        }
    }

    /**
     * How an episode went.
     *
     * @param index        the episode's number
     * @param reward       the sum of the rewards credited
     * @param steps        the actions chosen
     * @param collided     whether it ended in a collision
     * @param actionCounts how often each action (Q-table order) was chosen
     * @param cycles       the mind's cycles it took, its final cycle included
     */
    public record Outcome(int index, double reward, int steps, boolean collided, int[] actionCounts, long cycles) {
    }

    private final EpisodicAgent agent;
    private final SimulatedBody body;
    private final LearnerCodelet learner;
    private final int index;
    private final Observer observer;
    private final CycleDriver driver;
    private final CycleDriver.Hooks hooks;
    private boolean over;
    private boolean collided;

    private Episode(EpisodicAgent agent, SimulatedBody body, int index, int maxActions, Observer observer) {
        this.agent = Objects.requireNonNull(agent, "agent");
        this.body = Objects.requireNonNull(body, "body");
        this.observer = Objects.requireNonNull(observer, "observer");
        if (maxActions <= 0) {
            throw new IllegalArgumentException("maxActions must be positive, got " + maxActions);
        }
        this.learner = agent.learner();
        this.index = index;
        this.driver = CycleDriver.learning(agent.mind(), body, learner, maxActions);
        this.hooks = new CycleDriver.Hooks() {
            @Override
            public void afterMind(int t) {
                Episode.this.observer.afterMind(Episode.this.agent, t);
            }

            @Override
            public void afterBody(int t) {
                Episode.this.observer.afterBody(Episode.this.body, t);
            }
        };
    }

    /**
     * Opens an episode: the agent forgets its perception and the learner opens episode {@code index}.
     *
     * @param maxActions the action limit, positive
     * @return the open episode; {@link #cycle()} runs it
     */
    public static Episode begin(EpisodicAgent agent, SimulatedBody body, int index, int maxActions,
            Observer observer) {
        Episode e = new Episode(agent, body, index, maxActions, observer);
        agent.resetPerception();
        e.driver.begin(index);
        return e;
    }

    /**
     * Opens and runs a whole episode.
     *
     * @return how it went
     */
    public static Outcome run(EpisodicAgent agent, SimulatedBody body, int index, int maxActions,
            Observer observer) {
        Episode e = begin(agent, body, index, maxActions, observer);
        while (e.cycle()) {
            // one action per cycle
        }
        return e.outcome();
    }

    /**
     * Runs one cycle ({@link CycleDriver#cycle}): the mind chooses, the body acts, and the episode
     * ends on a collision or at the action limit.
     *
     * @return whether the episode is still open
     * @throws IllegalStateException if it is over
     */
    public boolean cycle() {
        if (over) {
            throw new IllegalStateException("episode " + index + " is over");
        }
        CycleDriver.End end = driver.cycle(hooks);
        collided = end == CycleDriver.End.TERMINATED;
        over = end.over();
        return !over;
    }

    /**
     * Ends the episode now, as if it had collided, without stepping the body (a viewer's reset).
     * No effect if it is over.
     */
    public void abort() {
        if (!over) {
            driver.endNow();
            over = true;
        }
    }

    /** @return whether the episode is over */
    public boolean isOver() {
        return over;
    }

    /** @return the mind's cycles run so far, a final cycle included */
    public long cycles() {
        return driver.cycles();
    }

    /** @return the actions executed so far */
    public int actionsExecuted() {
        return driver.actions();
    }

    /**
     * @return how it went
     * @throws IllegalStateException if it is not over
     */
    public Outcome outcome() {
        if (!over) {
            throw new IllegalStateException("episode " + index + " is still open");
        }
        if (learner == null) {
            return new Outcome(index, 0.0, driver.actions(), collided, new int[0], driver.cycles());
        }
        return new Outcome(index, learner.getEpisodeReward(), learner.getEpisodeSteps(), collided,
                learner.getActionCounts(), driver.cycles());
    }
}

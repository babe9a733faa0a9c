package io.github.conaim.agent;

import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.LearnerCodelet;
import io.github.conaim.robot.SimulatedBody;
import java.util.Objects;

/**
 * Runs an agent's cycles on its body: the one place the order of a cycle and the end rule of an
 * episode are written. {@link Episode}, {@link Environment} and the attentional validations step
 * through it. One cycle is:
 * <ol>
 *   <li>the mind up to its decision ({@link Mind#stepUntil} of {@link CyclePhase#BEHAVIOR}:
 *       sensing, attention, the state and, for a learning mind, the learner's choice);</li>
 *   <li>the decision: the learner's, or, for a driver {@link #outside outside}, the action the
 *       caller gives, written to the mind's action memory;</li>
 *   <li>the rest of the mind ({@link Mind#finishStep}: behaviours, motor); together with the first
 *       part exactly one {@link Mind#step()};</li>
 *   <li>the body's step: the chosen action is carried out;</li>
 *   <li>the end rule: a collision ends the episode ({@link End#TERMINATED}, and the learner's
 *       {@link LearnerCodelet#endEpisodeTerminal()}); otherwise the action limit truncates it
 *       ({@link End#TRUNCATED}, {@link LearnerCodelet#endEpisodeTruncated()}). When the learner
 *       then asks for a final cycle ({@link LearnerCodelet#isFinalCycleDue()}), it runs here: one
 *       more mind step, no body step.</li>
 * </ol>
 * The driver reports an end and leaves stopping to its caller: a validation run that ignores
 * collisions keeps stepping. A driver with no body ({@code body} null) steps a mind alone: no body
 * step and no end. Not thread-safe.
 *
 * <pre>{@code
 * CycleDriver d = CycleDriver.learning(agent.mind(), body, agent.learner(), 700);
 * d.begin(0);
 * while (!d.cycle(CycleDriver.Hooks.NONE).over()) {
 *     // one action per cycle
 * }
 * }</pre>
 */
public final class CycleDriver {

    /** What the end rule said after a cycle. */
    public enum End {
        /** The episode goes on. */
        NONE,
        /** The body collided: the episode is over. */
        TERMINATED,
        /** The action limit was reached without a collision: the episode is over. */
        TRUNCATED;

        /** @return whether the episode is over */
        public boolean over() {
            return this != NONE;
        }
    }

    /** Sees the two points of a cycle between its parts; both do nothing by default. */
    public interface Hooks {

        /** Sees nothing. */
        Hooks NONE = new Hooks() {
        };

        /**
         * After the mind's whole step, before the body's.
         *
         * @param t the actions executed before this cycle
         */
        default void afterMind(int t) {
        }

        /**
         * After the body's step, before the end rule.
         *
         * @param t the actions executed before this cycle
         */
        default void afterBody(int t) {
        }
    }

    private final Mind mind;
    private final SimulatedBody body;
    private final LearnerCodelet learner;
    private final MemoryObject actionMemory;
    private final int maxActions;
    private int actions;
    private long cycles;

    private CycleDriver(Mind mind, SimulatedBody body, LearnerCodelet learner, MemoryObject actionMemory,
            int maxActions) {
        this.mind = Objects.requireNonNull(mind, "mind");
        this.body = body;
        this.learner = learner;
        this.actionMemory = actionMemory;
        if (maxActions <= 0) {
            throw new IllegalArgumentException("maxActions must be positive, got " + maxActions);
        }
        this.maxActions = maxActions;
    }

    /**
     * A driver whose mind decides: its learner, or, with no learner, its own codelets (a looking
     * agent's fixed wheels).
     *
     * @param mind       the stepped mind
     * @param body       the body, or null for a mind alone
     * @param learner    the mind's learner, told of the episode's end, or null
     * @param maxActions the action limit, positive
     * @return the driver
     */
    public static CycleDriver learning(Mind mind, SimulatedBody body, LearnerCodelet learner, int maxActions) {
        return new CycleDriver(mind, body, learner, null, maxActions);
    }

    /**
     * A driver whose decision comes from outside: {@link #complete(Action, Hooks)} writes the
     * caller's action to {@code actionMemory}, where the behaviours read it.
     *
     * @param mind         the stepped mind, with no learner choosing
     * @param body         the body
     * @param actionMemory the memory the behaviours read the action from
     * @param maxActions   the action limit, positive
     * @return the driver
     */
    public static CycleDriver outside(Mind mind, SimulatedBody body, MemoryObject actionMemory, int maxActions) {
        return new CycleDriver(mind, Objects.requireNonNull(body, "body"), null,
                Objects.requireNonNull(actionMemory, "actionMemory"), maxActions);
    }

    /**
     * Opens an episode: the counts start again and the learner, if any, opens episode {@code index}
     * ({@link LearnerCodelet#beginEpisode(int)}).
     *
     * @param index the episode's number
     */
    public void begin(int index) {
        actions = 0;
        cycles = 0;
        if (learner != null) {
            learner.beginEpisode(index);
        }
    }

    /**
     * Runs a whole cycle with the mind's own decision.
     *
     * @param hooks what sees the cycle
     * @return the end rule's verdict
     * @throws IllegalStateException for a driver {@link #outside outside}, which needs an action
     */
    public End cycle(Hooks hooks) {
        if (actionMemory != null) {
            throw new IllegalStateException("the decision comes from outside: use toDecision and complete(action)");
        }
        mind.step();
        return afterMind(hooks);
    }

    /**
     * The first part of a cycle: the mind up to its decision. {@link #complete} runs the rest.
     */
    public void toDecision() {
        mind.stepUntil(CyclePhase.BEHAVIOR);
    }

    /** @return whether {@link #toDecision()} opened a cycle that {@link #complete} has not run */
    public boolean isAtDecision() {
        return mind.isCycleOpen();
    }

    /**
     * The rest of a cycle {@link #toDecision()} opened: the decision, the rest of the mind, the
     * body's step and the end rule.
     *
     * @param action the action for a driver {@link #outside outside}; ignored (may be null) when
     *               the mind decides
     * @param hooks  what sees the cycle
     * @return the end rule's verdict
     */
    public End complete(Action action, Hooks hooks) {
        if (actionMemory != null) {
            actionMemory.setI(Objects.requireNonNull(action, "action"));
        }
        mind.finishStep();
        return afterMind(hooks);
    }

    /**
     * Closes a cycle left open at its decision with no action (the behaviours see none and the
     * body is not stepped): what a reset does to the last episode's open cycle. No effect when
     * none is open.
     */
    public void abandon() {
        if (mind.isCycleOpen()) {
            if (actionMemory != null) {
                actionMemory.setI(null);
            }
            mind.finishStep();
        }
    }

    /**
     * Ends the episode now, as a collision would, without stepping the body (a viewer's reset):
     * the learner's {@link LearnerCodelet#endEpisodeTerminal()} and its final cycle if due.
     */
    public void endNow() {
        if (learner != null) {
            learner.endEpisodeTerminal();
        }
        finalCycle();
    }

    private End afterMind(Hooks hooks) {
        cycles++;
        int t = actions;
        hooks.afterMind(t);
        if (body == null) {
            actions++;
            hooks.afterBody(t);
            return End.NONE;
        }
        body.step();
        actions++;
        hooks.afterBody(t);
        if (body.isCollided()) {
            if (learner != null) {
                learner.endEpisodeTerminal();
            }
            finalCycle();
            return End.TERMINATED;
        }
        if (actions == maxActions) {
            if (learner != null) {
                learner.endEpisodeTruncated();
            }
            finalCycle();
            return End.TRUNCATED;
        }
        return End.NONE;
    }

    private void finalCycle() {
        if (learner != null && learner.isFinalCycleDue()) {
            mind.step();
            cycles++;
        }
    }

    /** @return the actions executed since {@link #begin} */
    public int actions() {
        return actions;
    }

    /** @return the mind's cycles run since {@link #begin}, final cycles included */
    public long cycles() {
        return cycles;
    }

    /** @return the action limit */
    public int maxActions() {
        return maxActions;
    }

    /** @return the learner told of the ends, or null */
    public LearnerCodelet learner() {
        return learner;
    }
}

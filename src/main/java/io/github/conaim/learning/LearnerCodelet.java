package io.github.conaim.learning;

import io.github.conaim.core.Codelet;
import io.github.conaim.core.Memory;
import java.util.List;
import java.util.Objects;
import java.util.concurrent.CopyOnWriteArrayList;

/**
 * The Learner Codelet of thesis §7.4 and Fig. 7.2. Every cognitive cycle it reads the current
 * state s_t from its {@value #STATE_MEMORY} input (an {@link Integer}, e.g. written by a
 * {@link StateDiscretiserCodelet}), rewards the action a_{t−1} it chose in the previous cycle,
 * updates Q(s_{t−1}, a_{t−1}) bootstrapping from s_t, selects a_t ε-greedily and writes it, an
 * {@link Action}, to its {@value #ACTION_MEMORY} output, where the behaviour codelets read it.
 *
 * <p>It runs either learner semantics ({@link LearnerSemantics}), chosen by the learner it is
 * given: a {@link QLearning} (STANDARD) or a {@link CstQLearning} (CST), e.g.
 * {@code new LearnerCodelet(TabularLearner.create(LearnerSemantics.CST, CstOptions.DEFAULTS, n, actions, seed), actions, rewards)}.
 *
 * <h2>STANDARD: protocol with an experiment runner (stepped mind)</h2>
 * <pre>{@code
 * learner.beginEpisode(k);          // ε from the schedule, listeners told, no pending transition
 * for (int t = 0; ; t++) {
 *     mind.step();                  // learner: update (s_{t-1}, a_{t-1}) from s_t, choose a_t
 *     body.step();                  // a_t is executed
 *     if (body.isCollided()) { learner.endEpisodeTerminal(); break; }     // target = r (collision reward)
 *     if (t + 1 == actionLimit) {
 *         learner.endEpisodeTruncated();   // arms the final cycle …
 *         mind.step();                     // … which bootstraps (s_t, a_t) from s_{t+1} and chooses nothing
 *         break;
 *     }
 * }
 * }</pre>
 * A truncated step bootstraps because the episode could have gone on; that needs the next state,
 * which only the next cycle's perception provides, hence the final cycle. In that cycle the
 * learner writes no new action (the behaviours repeat the last one; the runner resets the body
 * after it). {@link #beginEpisode(int)} refuses to start while a final cycle is due, so a runner
 * that forgets it fails loudly rather than losing updates. A cycle run with no open episode (e.g.
 * in threaded mode, where nobody calls {@code beginEpisode}) opens the next one.
 *
 * <p>Each executed action is rewarded once, by the {@link RewardFunction}: with
 * {@code collided = false} in the next cycle, or with {@code collided = true} by
 * {@link #endEpisodeTerminal()}. {@link #setLearning(boolean) setLearning(false)} freezes Q for
 * testing; rewards are still counted. All methods are synchronised, so a threaded mind may run it too.
 *
 * <h2>CST: the late update, and a final cycle after a collision too</h2>
 * Each cycle: read s_t; choose a_t = {@code getAction(s_t)} (sticky relative to a_{t−1}); take
 * r = reward(a_{t−1}) ({@link CstOptions.RewardAlignment#ALIGNED}) or r = reward(a_t)
 * ({@link CstOptions.RewardAlignment#SHIFTED}); call the late {@code update(s_t, a_t, r)}, which
 * updates (s_{t−1}, a_{t−1}) bootstrapping from s_t (floored at 0) and remembers (s_t, a_t). CST has
 * no terminal update, so both endings arm a final cycle:
 * <pre>{@code
 * learner.beginEpisode(k);
 * for (int t = 0; ; t++) {
 *     mind.step();
 *     body.step();
 *     if (body.isCollided()) { learner.endEpisodeTerminal(); break; }
 *     if (t + 1 == actionLimit) { learner.endEpisodeTruncated(); break; }
 * }
 * if (learner.isFinalCycleDue()) {
 *     mind.step();   // reads the state after the last action, updates the pending pair, chooses nothing
 * }
 * }</pre>
 * In the final cycle after {@link #endEpisodeTerminal()} the pending pair (s_T, a_T) is credited
 * with the collision reward (the reward of a_T with {@code collided} true) and updated bootstrapping from the
 * post-collision state (floored at 0, as CST would). After {@link #endEpisodeTruncated()}: ALIGNED
 * credits {@code reward(a_T, false)} the same way; SHIFTED has no reward for that pair (it would be
 * the reward of an action never taken), so the pair is dropped without an update. The pending
 * pair is cleared at every episode end; the sticky previous action carries over into the next
 * episode, as in CST. {@link #isFinalCycleDue()} tells the runner whether to step once more (it
 * is false when no action was taken), which also works for STANDARD runners.
 *
 * <p>Counted rewards ({@link #getEpisodeReward()}, {@link #getLastReward()}) are the rewards
 * actually credited to a pair, once each. ALIGNED: reward(a_0) … reward(a_{T−1}) and the final
 * cycle's reward of a_T, as in STANDARD. SHIFTED: cycle t ≥ 1 credits reward(a_t) to
 * (s_{t−1}, a_{t−1}); reward(a_0) is credited to no pair and not counted; a collision adds the
 * collision reward of a_T, a truncation nothing. {@link #setLearning(boolean) setLearning(false)}
 * freezes the table here too; the sticky action and the pending pair are still tracked.
 */
public class LearnerCodelet extends Codelet {

    /** Default name of the state input memory (an Integer state index). */
    public static final String STATE_MEMORY = "STATE";
    /** Default name of the action output memory (an {@link Action}); the thesis's ActionListMO. */
    public static final String ACTION_MEMORY = "ACTION";

    private final TabularLearner learner;
    private final QLearning standard;
    private final CstQLearning cst;
    private final CstOptions.RewardAlignment alignment;
    private final ActionSet actions;
    private final RewardFunction rewards;
    private final List<EpisodeListener> listeners = new CopyOnWriteArrayList<>();
    private final int[] actionCounts;
    private EpsilonSchedule schedule;
    private boolean training;
    private boolean learning = true;
    private Memory stateMemory;
    private Memory actionMemory;

    private int episode = -1;
    private boolean open;
    private boolean finalCycleDue;
    private boolean finalTerminal;
    private int pendingState = -1;
    private int pendingAction = -1;
    private int steps;
    private double episodeReward;
    private double lastReward = Double.NaN;
    private int lastState = -1;
    private Action lastAction;

    /**
     * @param learner the Q table and its selection, which fixes the semantics: a {@link QLearning}
     *                (STANDARD) or a {@link CstQLearning} (CST, whose options give the reward
     *                alignment); its action count must be the set's size
     * @param actions the actions, in Q-table order
     * @param rewards the reward of each executed action
     */
    public LearnerCodelet(TabularLearner learner, ActionSet actions, RewardFunction rewards) {
        this.learner = Objects.requireNonNull(learner, "learner");
        this.standard = learner instanceof QLearning ? (QLearning) learner : null;
        this.cst = learner instanceof CstQLearning ? (CstQLearning) learner : null;
        this.alignment = cst != null ? cst.options().rewardAlignment() : CstOptions.RewardAlignment.ALIGNED;
        this.actions = Objects.requireNonNull(actions, "actions");
        this.rewards = Objects.requireNonNull(rewards, "rewards");
        if (learner.getActionsCount() != actions.size()) {
            throw new IllegalArgumentException("the Q table has " + learner.getActionsCount()
                    + " actions but the action set " + actions + " has " + actions.size());
        }
        this.actionCounts = new int[actions.size()];
        setName("Learner");
    }

    // ---------------------------------------------------------------- configuration

    /**
     * @param schedule sets ε, the probability of a random action, at each {@link #beginEpisode(int)},
     *                 under every learner and option (a test's ε); null leaves ε alone. Updates from
     *                 now on get no exploration bonus ({@link StandardOptions#explorationBonus()})
     */
    public synchronized void setEpsilonSchedule(EpsilonSchedule schedule) {
        this.schedule = schedule;
        this.training = false;
        if (standard != null) {
            standard.setExplorationBonusActive(training);
        }
    }

    /**
     * @param schedule the training schedule: at each {@link #beginEpisode(int)} its value goes to
     *                 {@link TabularLearner#setTrainingEpsilon(double)}, which the CST learner maps
     *                 by {@link CstOptions#eMeaning()}; null leaves ε alone. Updates from now on
     *                 get the exploration bonus, if the learner has one
     */
    public synchronized void setTrainingSchedule(EpsilonSchedule schedule) {
        this.schedule = schedule;
        this.training = true;
        if (standard != null) {
            standard.setExplorationBonusActive(training);
        }
    }

    /** @param learning false freezes the table (testing); selection and rewards go on */
    public synchronized void setLearning(boolean learning) {
        this.learning = learning;
    }

    /** @return whether the table is updated */
    public synchronized boolean isLearning() {
        return learning;
    }

    /** @param listener told when episodes begin and end */
    public void addEpisodeListener(EpisodeListener listener) {
        listeners.add(Objects.requireNonNull(listener, "listener"));
    }

    /** @param listener no longer told */
    public void removeEpisodeListener(EpisodeListener listener) {
        listeners.remove(listener);
    }

    // ---------------------------------------------------------------- codelet

    @Override
    public void accessMemoryObjects() {
        stateMemory = requireInput(STATE_MEMORY);
        actionMemory = requireOutput(ACTION_MEMORY);
    }

    @Override
    public void calculateActivation() {
        // Runs every cycle: the default activation 0 meets the default threshold 0.
    }

    @Override
    public synchronized void proc() {
        if (!open) {
            beginEpisode(episode + 1);
        }
        int s = readState();
        if (cst != null) {
            procCst(s);
            return;
        }
        if (pendingAction >= 0) {
            double r = reward(pendingState, pendingAction, s, false);
            credit(r);
            if (learning) {
                standard.update(pendingState, pendingAction, r, s);
            }
            pendingAction = -1;
        }
        lastState = s;
        if (finalCycleDue) {
            close(false);
            return;
        }
        int a = learner.getAction(s);
        pendingState = s;
        pendingAction = a;
        steps++;
        actionCounts[a]++;
        lastAction = actions.get(a);
        actionMemory.setI(lastAction);
    }

    private void procCst(int s) {
        lastState = s;
        if (finalCycleDue) {
            if (pendingAction >= 0 && (finalTerminal || alignment == CstOptions.RewardAlignment.ALIGNED)) {
                double r = reward(pendingState, pendingAction, s, finalTerminal);
                credit(r);
                if (learning) {
                    cst.updatePending(s, r);
                }
            }
            close(finalTerminal);
            return;
        }
        boolean pending = pendingAction >= 0;
        double r = 0.0;
        if (pending && alignment == CstOptions.RewardAlignment.ALIGNED) {
            r = reward(pendingState, pendingAction, s, false);
            checkReward(r);
        }
        int a = cst.getAction(s);
        if (alignment == CstOptions.RewardAlignment.SHIFTED) {
            r = reward(s, a, RewardFunction.Step.NONE, false);
            checkReward(r);
        }
        if (pending) {
            credit(r);
        }
        if (learning) {
            cst.update(s, a, r);
        } else {
            cst.remember(s, a);
        }
        pendingState = s;
        pendingAction = a;
        steps++;
        actionCounts[a]++;
        lastAction = actions.get(a);
        actionMemory.setI(lastAction);
    }

    private int readState() {
        Object info = stateMemory.getI();
        if (!(info instanceof Integer)) {
            throw new IllegalStateException("codelet '" + getName() + "': memory '" + stateMemory.getName()
                    + "' must hold an Integer state, holds " + (info == null ? "nothing" : info.getClass().getName()));
        }
        int s = (Integer) info;
        if (s < 0 || s >= learner.getStatesCount()) {
            throw new IllegalStateException("codelet '" + getName() + "': state " + s + " in memory '"
                    + stateMemory.getName() + "' is outside [0, " + learner.getStatesCount() + ")");
        }
        return s;
    }

    private double reward(int state, int action, int nextState, boolean collided) {
        return rewards.reward(new RewardFunction.Step(actions.get(action), state, nextState, collided));
    }

    private void checkReward(double r) {
        if (!Double.isFinite(r)) {
            throw new IllegalStateException("codelet '" + getName() + "': the reward function returned " + r);
        }
    }

    private void credit(double r) {
        checkReward(r);
        lastReward = r;
        episodeReward += r;
    }

    // ---------------------------------------------------------------- episodes

    /**
     * Opens episode {@code episode}: no pending transition, counters at 0, ε from the schedule if
     * one is set, listeners told.
     *
     * @throws IllegalStateException if the previous episode has an action not yet rewarded, or its
     *                               truncation's final cycle has not run
     */
    public synchronized void beginEpisode(int episode) {
        if (finalCycleDue) {
            throw new IllegalStateException("episode " + this.episode + " was "
                    + (finalTerminal ? "ended by a collision" : "truncated") + " but its final cycle has"
                    + " not run: step the mind once more before beginning episode " + episode);
        }
        if (open && pendingAction >= 0) {
            throw new IllegalStateException("episode " + this.episode + " is still open: end it with"
                    + " endEpisodeTerminal() or endEpisodeTruncated() before beginning episode " + episode);
        }
        if (episode < 0) {
            throw new IllegalArgumentException("episode must be non-negative, got " + episode);
        }
        this.episode = episode;
        open = true;
        pendingAction = -1;
        pendingState = -1;
        steps = 0;
        episodeReward = 0.0;
        lastReward = Double.NaN;
        lastAction = null;
        lastState = -1;
        java.util.Arrays.fill(actionCounts, 0);
        if (cst != null) {
            cst.clearPending();
        }
        if (schedule != null) {
            double v = schedule.epsilon(episode);
            if (training) {
                learner.setTrainingEpsilon(v);
            } else {
                learner.setEpsilon(v);
            }
        }
        for (EpisodeListener l : listeners) {
            l.episodeStarted(episode);
        }
    }

    /**
     * Ends the episode with a collision after the last chosen action: that action earns
     * the reward of a step with {@code collided} true. STANDARD: its update's target is that reward alone,
     * and the episode closes now. CST: like a truncation, a final cycle is armed (if an action was
     * taken), which updates the pending pair with that reward bootstrapping from the
     * post-collision state; the runner must step the mind once more ({@link #isFinalCycleDue()}).
     *
     * @throws IllegalStateException if no episode is open or a final cycle is already due
     */
    public synchronized void endEpisodeTerminal() {
        requireOpen("endEpisodeTerminal");
        if (cst != null) {
            armFinalCycle(true);
            return;
        }
        if (pendingAction >= 0) {
            double r = reward(pendingState, pendingAction, RewardFunction.Step.NONE, true);
            credit(r);
            if (learning) {
                standard.updateTerminal(pendingState, pendingAction, r);
            }
            pendingAction = -1;
        }
        close(true);
    }

    /**
     * Ends the episode at the action limit. The last action's update bootstraps from the next
     * state, so the runner must run one more cycle, in which the learner rewards and updates it and
     * chooses nothing; the episode closes then. With no action taken it closes at once.
     *
     * @throws IllegalStateException if no episode is open or a final cycle is already due
     */
    public synchronized void endEpisodeTruncated() {
        requireOpen("endEpisodeTruncated");
        armFinalCycle(false);
    }

    private void armFinalCycle(boolean terminal) {
        if (pendingAction < 0) {
            close(terminal);
        } else {
            finalCycleDue = true;
            finalTerminal = terminal;
        }
    }

    private void requireOpen(String what) {
        if (!open) {
            throw new IllegalStateException(what + ": no episode is open");
        }
        if (finalCycleDue) {
            throw new IllegalStateException(what + ": episode " + episode
                    + " has already ended; its final cycle is due");
        }
    }

    private void close(boolean terminal) {
        open = false;
        finalCycleDue = false;
        finalTerminal = false;
        pendingAction = -1;
        if (cst != null) {
            cst.clearPending();
        }
        for (EpisodeListener l : listeners) {
            l.episodeEnded(episode, terminal);
        }
    }

    // ---------------------------------------------------------------- observation

    /** @return the current or last episode, −1 before the first */
    public synchronized int getEpisode() {
        return episode;
    }

    /** @return whether an episode is open (a truncated one stays open until its final cycle) */
    public synchronized boolean isEpisodeOpen() {
        return open;
    }

    /** @return whether an ended episode still waits for its final cycle (truncation; in CST also a collision) */
    public synchronized boolean isFinalCycleDue() {
        return finalCycleDue;
    }

    /** @return the actions chosen in this episode */
    public synchronized int getEpisodeSteps() {
        return steps;
    }

    /** @return the sum of the rewards credited in this episode */
    public synchronized double getEpisodeReward() {
        return episodeReward;
    }

    /** @return the last reward credited, NaN if none in this episode */
    public synchronized double getLastReward() {
        return lastReward;
    }

    /** @return how many times each action (Q-table order) was chosen in this episode */
    public synchronized int[] getActionCounts() {
        return actionCounts.clone();
    }

    /** @return the last action chosen in this episode, or null */
    public synchronized Action getLastAction() {
        return lastAction;
    }

    /** @return the last state read in this episode, −1 if none */
    public synchronized int getLastState() {
        return lastState;
    }

    /**
     * @return the STANDARD Q-learner
     * @throws IllegalStateException if this codelet runs a CST learner ({@link #getLearner()})
     */
    public QLearning getQLearning() {
        if (standard == null) {
            throw new IllegalStateException("this learner runs " + learner.semantics() + " semantics: use getLearner()");
        }
        return standard;
    }

    /** @return the learner, of either semantics */
    public TabularLearner getLearner() {
        return learner;
    }

    /** @return the learner's semantics */
    public LearnerSemantics getSemantics() {
        return learner.semantics();
    }

    /** @return the action set */
    public ActionSet getActionSet() {
        return actions;
    }
}

package io.github.conaim.learning;

import java.io.IOException;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;
import java.util.random.RandomGenerator;

/**
 * The Q-learning of CST 1.6's {@code br.unicamp.cst.learning.QLearning}, which the thesis used
 * ({@link LearnerSemantics#CST}), written from what that class does, over primitive arrays: one
 * {@code double[]} of values, row-major by state, and per state a {@code long} bitmask of the
 * actions that are <em>recorded</em> (CST's nested hash map holds an entry for them). A pair never
 * set is unrecorded and reads 0; setting it records it. A state with no recorded action is
 * unknown. Up to 64 actions.
 *
 * <h2>Selection ({@link #getAction(int)})</h2>
 * Draw u uniform in [0, 1). If u ≤ e (CST's {@code e}, the probability of the <em>best</em>
 * action) the greedy branch runs, otherwise a random choice among all actions.
 * <ul>
 *   <li>Greedy branch, unknown state: a random choice among all actions.</li>
 *   <li>Greedy branch, known state: the state's recorded actions are walked in the
 *       {@link CstOptions.TieOrder tie order}, keeping the first strictly larger value (starting from
 *       −∞): ties go to the first in that order. If that best value is negative and some action is
 *       unrecorded in the state, a random choice among the unrecorded ones (in action-list order)
 *       instead.</li>
 *   <li>Random choice ("sticky"): draw v; if v ≥ b ({@link CstOptions#stickiness()}) or there is no
 *       previous action, a uniform draw from the list; otherwise the previous action (the one given
 *       to the last {@link #update(int, int, double)}), even when it is not in the list. Exploration
 *       therefore comes in runs of about 1/(1 − b) = 20 cycles.</li>
 * </ul>
 * Draws: one double, plus one double when a random choice is made, plus one int when that choice
 * draws from the list.
 *
 * <h2>Update ({@link #update(int, int, double)})</h2>
 * One call late, with no terminal case: {@code update(s, a, r)} updates the pair remembered by the
 * previous call, {@code Q(s_p, a_p) += α (r + γ·maxQsl(s) − Q(s_p, a_p))}, then remembers (s, a);
 * {@code a} is also the sticky previous action. {@link #maxQsl(int)} starts at 0 and keeps larger
 * recorded values, so the bootstrap is never negative (0 for an unknown state).
 * {@link #updatePending(int, double)} does the same update without remembering a new pair (the end
 * of an episode), {@link #clearPending()} forgets the pair but keeps the sticky action, as CST does
 * between episodes.
 *
 * <h2>ε</h2>
 * {@link #setEpsilon(double)} takes ε, the probability of a random action, and sets
 * {@code e = 1 − ε}, whatever the options: a test's ε means the same under every e meaning.
 * {@link #setTrainingEpsilon(double)} takes the value of the training schedule and maps it by
 * {@link CstOptions#eMeaning()}: {@code e = 1 − ε} (the text's meaning) or {@code e = ε} (the
 * schedule's value passed straight to CST's {@code setE}, as the thesis's code may have done).
 * {@link #setE(double)} sets CST's {@code e} directly.
 *
 * <p>A checkpoint is {@link #getRandomState()} plus {@link #storeQ(Path)}, which keeps the values,
 * the recorded masks, the pending pair and the sticky action ({@link CstQTableFile}). Not
 * thread-safe.
 */
public final class CstQLearning implements TabularLearner {

    private final int stateCount;
    private final int actionCount;
    private final CstOptions options;
    private final List<String> actionNames;
    private final double[] q;
    private final long[] recorded;
    private final long fullMask;
    private final int[] order;
    private final RandomGenerator random;
    private final SplitMix64 splitMix; // null with a scripted generator (tests)
    private final double stickiness;
    private double alpha = QLearning.DEFAULT_ALPHA;
    private double gamma = QLearning.DEFAULT_GAMMA;
    private double epsilon;
    private double e;
    private int pendingState = -1;
    private int pendingAction = -1;
    private int stickyAction = -1;

    /**
     * A learner with α = 0.5, γ = 0.9, ε = 0.95 (mapped to e by the options), nothing pending and
     * no previous action; the table empty, or every pair recorded at 0 with {@link CstOptions#prefill()}.
     *
     * @param stateCount  number of states, positive
     * @param actionCount number of actions, 1..64
     * @param seed        seed of the selection generator
     * @param options     the CST choices
     * @param actionNames one distinct name per action, in Q-table order (for {@link CstOptions.TieOrder#NAME_HASH})
     */
    public CstQLearning(int stateCount, int actionCount, long seed, CstOptions options, List<String> actionNames) {
        this(stateCount, actionCount, new SplitMix64(seed), options, actionNames);
    }

    /** With any generator: tests script the draws; checkpoints need a {@link SplitMix64}. */
    CstQLearning(int stateCount, int actionCount, RandomGenerator random, CstOptions options, List<String> actionNames) {
        if (stateCount <= 0) {
            throw new IllegalArgumentException("stateCount must be positive, got " + stateCount);
        }
        if (actionCount <= 0 || actionCount > 64) {
            throw new IllegalArgumentException("actionCount must be in [1, 64], got " + actionCount);
        }
        long cells = (long) stateCount * actionCount;
        if (cells > Integer.MAX_VALUE - 8) {
            throw new IllegalArgumentException("a table of " + stateCount + " states × " + actionCount
                    + " actions (" + cells + " cells) does not fit in one array");
        }
        this.options = Objects.requireNonNull(options, "options");
        this.actionNames = List.copyOf(Objects.requireNonNull(actionNames, "actionNames"));
        if (this.actionNames.size() != actionCount) {
            throw new IllegalArgumentException(actionNames.size() + " action names for " + actionCount + " actions");
        }
        if (this.actionNames.stream().distinct().count() != actionCount) {
            throw new IllegalArgumentException("action names must be distinct, got " + actionNames);
        }
        this.stateCount = stateCount;
        this.actionCount = actionCount;
        this.q = new double[(int) cells];
        this.recorded = new long[stateCount];
        this.fullMask = actionCount == 64 ? -1L : (1L << actionCount) - 1;
        this.order = options.tieOrder() == CstOptions.TieOrder.NAME_HASH
                ? hashMapOrder(this.actionNames) : identity(actionCount);
        this.random = Objects.requireNonNull(random, "random");
        this.splitMix = random instanceof SplitMix64 ? (SplitMix64) random : null;
        this.stickiness = options.stickiness();
        setEpsilon(QLearning.DEFAULT_EPSILON);
        if (options.prefill()) {
            Arrays.fill(recorded, fullMask);
        }
    }

    /**
     * The order in which a {@code java.util.HashMap} of default capacity 16 (no resize up to 12
     * entries) iterates {@code names}: ascending bucket {@code (h ^ (h >>> 16)) & 15} of the
     * string hash; names in one bucket keep their list order (a real HashMap keeps insertion order
     * there, see {@link CstOptions.TieOrder#NAME_HASH}).
     *
     * @return a permutation of the action indices
     */
    static int[] hashMapOrder(List<String> names) {
        int n = names.size();
        Integer[] idx = new Integer[n];
        int[] bucket = new int[n];
        for (int i = 0; i < n; i++) {
            int h = names.get(i).hashCode();
            bucket[i] = (h ^ (h >>> 16)) & 15;
            idx[i] = i;
        }
        Arrays.sort(idx, (x, y) -> bucket[x] != bucket[y] ? Integer.compare(bucket[x], bucket[y]) : Integer.compare(x, y));
        int[] out = new int[n];
        for (int i = 0; i < n; i++) {
            out[i] = idx[i];
        }
        return out;
    }

    private static int[] identity(int n) {
        int[] out = new int[n];
        for (int i = 0; i < n; i++) {
            out[i] = i;
        }
        return out;
    }

    /** @return {@link LearnerSemantics#CST} */
    @Override
    public LearnerSemantics semantics() {
        return LearnerSemantics.CST;
    }

    /** @return the options */
    public CstOptions options() {
        return options;
    }

    /** @return the action names, in Q-table order */
    public List<String> actionNames() {
        return actionNames;
    }

    /** @return the tie order as a permutation of the action indices (a copy) */
    public int[] tieOrder() {
        return order.clone();
    }

    // ---------------------------------------------------------------- table

    @Override
    public double getQ(int state, int action) {
        return q[cell(state, action)]; // unrecorded pairs hold 0
    }

    /** Sets and records Q(state, action). */
    @Override
    public void setQ(double value, int state, int action) {
        requireFinite(value, "Q value");
        q[cell(state, action)] = value;
        recorded[state] |= 1L << action;
    }

    /** @return whether Q(state, action) is recorded */
    public boolean isRecorded(int state, int action) {
        cell(state, action);
        return (recorded[state] >>> action & 1L) != 0;
    }

    /** @return whether the state has at least one recorded action */
    public boolean isKnown(int state) {
        row(state);
        return recorded[state] != 0;
    }

    /** @return the state's recorded actions as a bitmask (bit a = action a) */
    public long recordedMask(int state) {
        row(state);
        return recorded[state];
    }

    /** @return CST's bootstrap: the largest recorded value of the state, or 0 if that is larger or none is recorded */
    @Override
    public double maxQsl(int state) {
        int base = row(state);
        long mask = recorded[state];
        double best = 0.0;
        for (int a = 0; a < actionCount; a++) {
            if ((mask >>> a & 1L) != 0) {
                double v = q[base + a];
                if (v > best) {
                    best = v;
                }
            }
        }
        return best;
    }

    @Override
    public double[] getActionValues(int state) {
        int base = row(state);
        return Arrays.copyOfRange(q, base, base + actionCount);
    }

    /** Every value back to 0; the table empty again, or all recorded with prefill. The pending pair stays. */
    @Override
    public void clearQ() {
        Arrays.fill(q, 0.0);
        Arrays.fill(recorded, options.prefill() ? fullMask : 0L);
    }

    // ---------------------------------------------------------------- selection

    @Override
    public int getAction(int state) {
        int base = row(state);
        if (random.nextDouble() <= e) {
            long mask = recorded[state];
            if (mask == 0) {
                return randomAmongAll();
            }
            double best = Double.NEGATIVE_INFINITY;
            int selected = -1;
            for (int i = 0; i < actionCount; i++) {
                int a = order[i];
                if ((mask >>> a & 1L) != 0) {
                    double v = q[base + a];
                    if (v > best) {
                        best = v;
                        selected = a;
                    }
                }
            }
            if (best < 0 && mask != fullMask) {
                return randomAmongUnrecorded(mask);
            }
            return selected;
        }
        return randomAmongAll();
    }

    private int randomAmongAll() {
        int previous = stickyAction;
        if (random.nextDouble() >= stickiness || previous < 0) {
            return random.nextInt(actionCount);
        }
        return previous;
    }

    private int randomAmongUnrecorded(long mask) {
        int previous = stickyAction;
        if (random.nextDouble() >= stickiness || previous < 0) {
            long free = ~mask & fullMask;
            int k = random.nextInt(Long.bitCount(free));
            for (int i = 0; i < k; i++) {
                free &= free - 1; // drop the lowest unrecorded action
            }
            return Long.numberOfTrailingZeros(free);
        }
        return previous;
    }

    // ---------------------------------------------------------------- learning

    /**
     * CST's late update: updates the pair remembered by the previous call (if any) with
     * {@code Q += α (reward + γ·maxQsl(state) − Q)}, then remembers (state, action), which also
     * becomes the sticky previous action.
     *
     * @param state  s_t, the current state
     * @param action a_t, the action chosen in it
     * @param reward the reward given to the remembered pair, finite
     */
    public void update(int state, int action, double reward) {
        requireFinite(reward, "reward");
        cell(state, action);
        if (pendingState >= 0) {
            apply(pendingState, pendingAction, reward, maxQsl(state));
        }
        remember(state, action);
    }

    /**
     * Remembers (state, action) as {@link #update(int, int, double)} does, without touching the
     * table: the learner's bookkeeping with learning frozen.
     */
    public void remember(int state, int action) {
        cell(state, action);
        pendingState = state;
        pendingAction = action;
        stickyAction = action;
    }

    /**
     * Updates the remembered pair, if any, bootstrapping from {@code nextState} (floored at 0),
     * and forgets it; the sticky action stays. The end of an episode.
     *
     * @return whether a pair was pending
     */
    public boolean updatePending(int nextState, double reward) {
        requireFinite(reward, "reward");
        row(nextState);
        boolean had = pendingState >= 0;
        if (had) {
            apply(pendingState, pendingAction, reward, maxQsl(nextState));
        }
        clearPending();
        return had;
    }

    /** Forgets the remembered pair; the sticky previous action stays (CST keeps it). */
    public void clearPending() {
        pendingState = -1;
        pendingAction = -1;
    }

    private void apply(int s, int a, double reward, double bootstrap) {
        int c = s * actionCount + a;
        double old = q[c];
        q[c] = old + alpha * (reward + gamma * bootstrap - old);
        recorded[s] |= 1L << a;
    }

    /** @return the state of the remembered pair, −1 if none */
    public int getPendingState() {
        return pendingState;
    }

    /** @return the action of the remembered pair, −1 if none */
    public int getPendingAction() {
        return pendingAction;
    }

    /** @return the previous action a random choice repeats, −1 if none yet */
    public int getStickyAction() {
        return stickyAction;
    }

    // ---------------------------------------------------------------- parameters

    @Override
    public double getAlpha() {
        return alpha;
    }

    @Override
    public void setAlpha(double alpha) {
        this.alpha = requireUnit(alpha, "alpha");
    }

    @Override
    public double getGamma() {
        return gamma;
    }

    @Override
    public void setGamma(double gamma) {
        this.gamma = requireUnit(gamma, "gamma");
    }

    @Override
    public double getEpsilon() {
        return epsilon;
    }

    /** Sets ε, the probability of a random action, and CST's e = 1 − ε, under every e meaning. */
    @Override
    public void setEpsilon(double epsilon) {
        this.epsilon = requireUnit(epsilon, "epsilon");
        this.e = 1.0 - epsilon;
    }

    /**
     * Sets CST's e from the training schedule's value by {@link CstOptions#eMeaning()}: e = 1 − v,
     * or e = v; {@link #getEpsilon()} then reports the probability of a random action, 1 − e.
     */
    @Override
    public void setTrainingEpsilon(double v) {
        requireUnit(v, "epsilon");
        if (options.eMeaning() == CstOptions.EMeaning.GREEDY_IS_ONE_MINUS_EPSILON) {
            setEpsilon(v);
        } else {
            setE(v);
        }
    }

    /** @return CST's e: a draw u ≤ e takes the greedy branch */
    public double getE() {
        return e;
    }

    /** Sets CST's e directly, and ε = 1 − e, the probability of a random action. */
    public void setE(double e) {
        this.e = requireUnit(e, "e");
        this.epsilon = 1.0 - e;
    }

    @Override
    public int getStatesCount() {
        return stateCount;
    }

    @Override
    public int getActionsCount() {
        return actionCount;
    }

    // ---------------------------------------------------------------- checkpoints

    @Override
    public long getRandomState() {
        return splitMix().getState();
    }

    @Override
    public void setRandomState(long state) {
        splitMix().setState(state);
    }

    private SplitMix64 splitMix() {
        if (splitMix == null) {
            throw new UnsupportedOperationException("this learner's generator is not a SplitMix64: no state to save");
        }
        return splitMix;
    }

    /** Writes values, recorded masks, pending pair and sticky action ({@link CstQTableFile}), atomically. */
    @Override
    public void storeQ(Path file) throws IOException {
        CstQTableFile.write(file, new CstQTableFile.Table(stateCount, actionCount, q, recorded, pendingState,
                pendingAction, stickyAction));
    }

    /**
     * Replaces the table, the pending pair and the sticky action with those in {@code file}.
     *
     * @throws QTableFileException when the file is missing, corrupt or of other dimensions; nothing changes then
     */
    @Override
    public void recoverQ(Path file) throws IOException {
        CstQTableFile.Table t = CstQTableFile.read(file);
        if (t.stateCount() != stateCount || t.actionCount() != actionCount) {
            throw new QTableFileException(file, "holds " + t.stateCount() + " states × " + t.actionCount()
                    + " actions, this learner has " + stateCount + " × " + actionCount);
        }
        System.arraycopy(t.values(), 0, q, 0, q.length);
        System.arraycopy(t.recorded(), 0, recorded, 0, recorded.length);
        pendingState = t.pendingState();
        pendingAction = t.pendingAction();
        stickyAction = t.stickyAction();
    }

    // ---------------------------------------------------------------- checks

    private int row(int state) {
        return TableChecks.row(state, stateCount, actionCount);
    }

    private int cell(int state, int action) {
        return TableChecks.cell(state, action, stateCount, actionCount);
    }

    private static void requireFinite(double v, String what) {
        TableChecks.requireFinite(v, what);
    }

    private static double requireUnit(double v, String what) {
        return TableChecks.requireUnit(v, what);
    }
}

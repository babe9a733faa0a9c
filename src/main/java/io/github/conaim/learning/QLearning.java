package io.github.conaim.learning;

import java.io.IOException;
import java.nio.file.Path;
import java.util.Arrays;

/**
 * Tabular Q-learning (Watkins) with ε-greedy selection: the operations of CST's
 * {@code br.unicamp.cst.learning.QLearning} ({@code getQ}, {@code setQ}, {@code maxQsl},
 * {@code update}, {@code getAction}, {@code getAlpha}/{@code setAlpha}, {@code getGamma}/{@code setGamma},
 * {@code getE}/{@code setE}, {@code storeQ}/{@code recoverQ}, {@code clearQ}) over integer state and
 * action indices.
 *
 * <p>Unlike CST's string-keyed maps, the table is one {@code double[]} of
 * {@code stateCount × actionCount} entries, row-major by state, all 0 at the start (SPEC §6). A
 * 5^9 × 3 table takes 47 MB; 5^8 × 4 takes 12.5 MB.
 *
 * <p>Update rule (SPEC §6), for the transition (s, a, r, s'):
 * <ul>
 *   <li>non-terminal, including a truncated last step, which bootstraps:
 *       {@code Q(s,a) += α (r + γ max_a' Q(s',a') − Q(s,a))} — {@link #update(int, int, double, int)};</li>
 *   <li>terminal (a collision): {@code Q(s,a) += α (r − Q(s,a))} — {@link #updateTerminal(int, int, double)}.</li>
 * </ul>
 *
 * <p>Selection: with probability ε a uniformly random action, otherwise a greedy one, ties broken
 * uniformly at random. Every random choice comes from this learner's {@link SplitMix64}, seeded at
 * construction; its state ({@link #getRandomState()}) and the table ({@link #storeQ(Path)}) are all
 * a checkpoint needs. Each {@link #getAction(int)} draws exactly one double, plus one integer when
 * it explores or breaks a tie.
 *
 * <p>Beyond the thesis, {@link StandardOptions} (all off by default) start the table at another
 * value, add a count-based exploration bonus to training updates, or keep two tables (double
 * Q-learning). With any of the latter two, {@link #storeQ(Path)} writes a {@link QTableSetFile}
 * (the tables and the counts); otherwise the {@link QTableFile} of the thesis's learner.
 *
 * <p>This is the {@link LearnerSemantics#STANDARD} learner. CST's class itself behaves differently
 * (sticky exploration, first-maximum ties, unrecorded pairs, a late update without terminal case);
 * that behaviour is {@link CstQLearning}.
 *
 * <p>Not thread-safe: one learner belongs to one run.
 */
public final class QLearning implements TabularLearner {

    /** SPEC §6: learning rate. */
    public static final double DEFAULT_ALPHA = 0.5;
    /** SPEC §6: discount factor. */
    public static final double DEFAULT_GAMMA = 0.9;
    /**
     * The learner's ε until a schedule sets it: SPEC §6's exploration probability at the first
     * episode, {@link LinearEpsilonSchedule#DEFAULT_START}.
     */
    public static final double DEFAULT_EPSILON = LinearEpsilonSchedule.DEFAULT_START;

    private final int stateCount;
    private final int actionCount;
    private final double[] q;
    private final SplitMix64 random;
    private final StandardOptions options;
    /** Table B of double Q-learning, null with one table. */
    private final double[] q2;
    /** n(s, a), training updates per pair, for the exploration bonus; null without one. */
    private final double[] counts;
    private boolean bonusActive = true;
    private double alpha = DEFAULT_ALPHA;
    private double gamma = DEFAULT_GAMMA;
    private double epsilon = DEFAULT_EPSILON;

    /**
     * A learner with every Q value 0, α = 0.5, γ = 0.9, ε = 0.95.
     *
     * @param stateCount  number of states, positive
     * @param actionCount number of actions, positive
     * @param seed        seed of the selection generator
     * @throws IllegalArgumentException if a count is not positive or the table would not fit in an array
     */
    public QLearning(int stateCount, int actionCount, long seed) {
        this(stateCount, actionCount, seed, StandardOptions.DEFAULTS);
    }

    /**
     * A learner with options beyond the thesis: every Q value at {@code options.initialValue()},
     * α = 0.5, γ = 0.9, ε = 0.95.
     *
     * @param stateCount  number of states, positive
     * @param actionCount number of actions, positive
     * @param seed        seed of the selection generator (which also draws the table a double-Q
     *                    update changes)
     * @param options     initial value, exploration bonus, double Q
     * @throws IllegalArgumentException if a count is not positive or the table would not fit in an array
     */
    public QLearning(int stateCount, int actionCount, long seed, StandardOptions options) {
        this.options = java.util.Objects.requireNonNull(options, "options");
        if (stateCount <= 0) {
            throw new IllegalArgumentException("stateCount must be positive, got " + stateCount);
        }
        if (actionCount <= 0) {
            throw new IllegalArgumentException("actionCount must be positive, got " + actionCount);
        }
        long cells = (long) stateCount * actionCount;
        if (cells > Integer.MAX_VALUE - 8) {
            throw new IllegalArgumentException("a table of " + stateCount + " states × " + actionCount
                    + " actions (" + cells + " cells) does not fit in one array");
        }
        this.stateCount = stateCount;
        this.actionCount = actionCount;
        this.q = new double[(int) cells];
        this.random = new SplitMix64(seed);
        this.q2 = options.doubleQ() ? new double[(int) cells] : null;
        this.counts = options.explorationBonus() > 0 ? new double[(int) cells] : null;
        fillInitial();
    }

    private void fillInitial() {
        if (options.initialValue() != 0.0 || Double.doubleToRawLongBits(options.initialValue()) != 0L) {
            Arrays.fill(q, options.initialValue());
            if (q2 != null) {
                Arrays.fill(q2, options.initialValue());
            }
        }
    }

    /** @return the options beyond the thesis */
    public StandardOptions options() {
        return options;
    }

    /**
     * @param active whether updates get the exploration bonus (training) or not (test runs); the
     *               learner starts active; no effect without a bonus
     */
    public void setExplorationBonusActive(boolean active) {
        this.bonusActive = active;
    }

    /** @return n(s, a): the training updates of the pair so far, counted only with an exploration bonus */
    public long getVisitCount(int state, int action) {
        int c = cell(state, action);
        return counts == null ? 0L : (long) counts[c];
    }

    /** @return {@link LearnerSemantics#STANDARD} */
    @Override
    public LearnerSemantics semantics() {
        return LearnerSemantics.STANDARD;
    }

    // ---------------------------------------------------------------- table

    /** @return Q(state, action) */
    public double getQ(int state, int action) {
        return value(cell(state, action));
    }

    /** @return Q(c), with double Q the mean of the two tables */
    private double value(int c) {
        return q2 == null ? q[c] : (q[c] + q2[c]) / 2.0;
    }

    /**
     * Sets Q(state, action); CST's argument order.
     *
     * @throws IllegalArgumentException if {@code value} is not finite
     */
    public void setQ(double value, int state, int action) {
        requireFinite(value, "Q value");
        int c = cell(state, action);
        q[c] = value;
        if (q2 != null) {
            q2[c] = value;
        }
    }

    /** @return max over actions of Q(state, ·), CST's name */
    public double maxQsl(int state) {
        int base = row(state);
        if (q2 != null) {
            return max(q, base, q2, base);
        }
        double best = q[base];
        for (int a = 1; a < actionCount; a++) {
            double v = q[base + a];
            if (v > best) {
                best = v;
            }
        }
        return best;
    }

    /** @return max over a of (x[xb + a] + y[yb + a]) / 2 */
    private double max(double[] x, int xb, double[] y, int yb) {
        double best = (x[xb] + y[yb]) / 2.0;
        for (int a = 1; a < actionCount; a++) {
            best = Math.max(best, (x[xb + a] + y[yb + a]) / 2.0);
        }
        return best;
    }

    /** Puts every Q value back to its initial value (0 in the thesis), and every visit count to 0. */
    public void clearQ() {
        Arrays.fill(q, 0.0);
        if (q2 != null) {
            Arrays.fill(q2, 0.0);
        }
        if (counts != null) {
            Arrays.fill(counts, 0.0);
        }
        fillInitial();
    }

    /** @return a copy of Q(state, ·) */
    public double[] getActionValues(int state) {
        int base = row(state);
        if (q2 != null) {
            double[] v = new double[actionCount];
            for (int a = 0; a < actionCount; a++) {
                v[a] = value(base + a);
            }
            return v;
        }
        return Arrays.copyOfRange(q, base, base + actionCount);
    }

    // ---------------------------------------------------------------- learning

    /**
     * The non-terminal update, which bootstraps from the next state; also the right update for a
     * step cut short by the action limit (truncation), since the episode could have continued.
     *
     * @param state     s, the state the action was taken in
     * @param action    a
     * @param reward    r, finite
     * @param nextState s', the state the action led to
     */
    public void update(int state, int action, double reward, int nextState) {
        requireFinite(reward, "reward");
        int c = cell(state, action);
        double r = counts == null ? reward : reward + bonus(c);
        if (q2 != null) {
            int next = row(nextState);
            boolean updateA = random.nextDouble() < 0.5;
            double[] self = updateA ? q : q2;
            double[] other = updateA ? q2 : q;
            double target = r + gamma * other[next + firstArgmax(self, next)];
            self[c] += alpha * (target - self[c]);
            return;
        }
        double target = r + gamma * maxQsl(nextState);
        q[c] += alpha * (target - q[c]);
    }

    /** @return the exploration bonus of an update of cell c, counting it: β/√n, 0 without a bonus or at test */
    private double bonus(int c) {
        if (counts == null || !bonusActive) {
            return 0.0;
        }
        counts[c] += 1.0;
        return options.explorationBonus() / Math.sqrt(counts[c]);
    }

    /** @return the first action with the largest value in the row at {@code base} of {@code t} */
    private int firstArgmax(double[] t, int base) {
        int best = 0;
        for (int a = 1; a < actionCount; a++) {
            if (t[base + a] > t[base + best]) {
                best = a;
            }
        }
        return best;
    }

    /**
     * The terminal update: the episode ended in this step (a collision), so the target is the
     * reward alone.
     *
     * @param state  s
     * @param action a
     * @param reward r, finite
     */
    public void updateTerminal(int state, int action, double reward) {
        requireFinite(reward, "reward");
        int c = cell(state, action);
        double r = counts == null ? reward : reward + bonus(c);
        double[] self = q2 != null && random.nextDouble() >= 0.5 ? q2 : q;
        self[c] += alpha * (r - self[c]);
    }

    /**
     * ε-greedy selection (CST's name): with probability ε an action drawn uniformly from all of
     * them, otherwise {@link #getBestAction(int)}.
     *
     * @return the chosen action index
     */
    public int getAction(int state) {
        int base = row(state);
        if (random.nextDouble() < epsilon) {
            return random.nextInt(actionCount);
        }
        return greedy(base);
    }

    /**
     * A greedy action: the one with the largest Q(state, ·); ties drawn uniformly at random.
     *
     * @return the chosen action index
     */
    public int getBestAction(int state) {
        return greedy(row(state));
    }

    private int greedy(int base) {
        double best = value(base);
        int bestAction = 0;
        int ties = 1;
        for (int a = 1; a < actionCount; a++) {
            double v = value(base + a);
            if (v > best) {
                best = v;
                bestAction = a;
                ties = 1;
            } else if (v == best) {
                ties++;
            }
        }
        if (ties == 1) {
            return bestAction;
        }
        int pick = random.nextInt(ties);
        for (int a = bestAction; a < actionCount; a++) {
            if (value(base + a) == best && pick-- == 0) {
                return a;
            }
        }
        throw new IllegalStateException("tie count out of step"); // unreachable: ties counted above
    }

    // ---------------------------------------------------------------- parameters

    /** @return α, the learning rate */
    public double getAlpha() {
        return alpha;
    }

    /** @param alpha the learning rate, in [0, 1] */
    public void setAlpha(double alpha) {
        this.alpha = requireUnit(alpha, "alpha");
    }

    /** @return γ, the discount factor */
    public double getGamma() {
        return gamma;
    }

    /** @param gamma the discount factor, in [0, 1] */
    public void setGamma(double gamma) {
        this.gamma = requireUnit(gamma, "gamma");
    }

    /** @return ε, the probability of a random action (the thesis's ε, §7.5) */
    public double getEpsilon() {
        return epsilon;
    }

    /** @param epsilon the probability of a random action, in [0, 1] */
    public void setEpsilon(double epsilon) {
        this.epsilon = requireUnit(epsilon, "epsilon");
    }

    /**
     * CST's {@code e}, which is the probability of the <em>greedy</em> choice: {@code 1 − ε}.
     * Kept so that CST code ports; new code should use {@link #getEpsilon()}.
     *
     * @return 1 − ε
     */
    public double getE() {
        return 1.0 - epsilon;
    }

    /**
     * CST's {@code setE}: the probability of the greedy choice; sets ε = 1 − e.
     *
     * @param e the probability of the greedy choice, in [0, 1]
     */
    public void setE(double e) {
        this.epsilon = 1.0 - requireUnit(e, "e");
    }

    /** @return the number of states */
    public int getStatesCount() {
        return stateCount;
    }

    /** @return the number of actions */
    public int getActionsCount() {
        return actionCount;
    }

    // ---------------------------------------------------------------- checkpoints

    /** @return the selection generator's state, to save in a checkpoint */
    public long getRandomState() {
        return random.getState();
    }

    /** @param state a value from {@link #getRandomState()}: later selections continue from there */
    public void setRandomState(long state) {
        random.setState(state);
    }

    /**
     * Writes the table to {@code file} atomically (temporary file + rename), in the versioned,
     * checksummed format of {@link QTableFile}.
     *
     * @throws IOException naming the file when it cannot be written
     */
    public void storeQ(Path file) throws IOException {
        if (q2 == null && counts == null) {
            QTableFile.write(file, stateCount, actionCount, q);
            return;
        }
        double[][] t = tables();
        double[] defaults = new double[t.length];
        Arrays.fill(defaults, options.initialValue());
        if (counts != null) {
            defaults[t.length - 1] = 0.0;
        }
        QTableSetFile.write(file, stateCount, actionCount, t, defaults);
    }

    /** @return the tables a {@link QTableSetFile} holds: A, then B with double Q, then the counts with a bonus */
    private double[][] tables() {
        java.util.List<double[]> t = new java.util.ArrayList<>();
        t.add(q);
        if (q2 != null) {
            t.add(q2);
        }
        if (counts != null) {
            t.add(counts);
        }
        return t.toArray(new double[0][]);
    }

    /**
     * Replaces the table with the one in {@code file}.
     *
     * @throws QTableFileException naming the file and the problem when it is missing, corrupt,
     *                             truncated, of another format version, or of other dimensions;
     *                             the table is left unchanged then
     * @throws IOException         when the file cannot be read
     */
    public void recoverQ(Path file) throws IOException {
        if (q2 != null || counts != null) {
            double[][] mine = tables();
            double[][] read = QTableSetFile.read(file, stateCount, actionCount, mine.length);
            for (int i = 0; i < mine.length; i++) {
                System.arraycopy(read[i], 0, mine[i], 0, mine[i].length);
            }
            return;
        }
        QTableFile.Table t = QTableFile.read(file);
        if (t.stateCount() != stateCount || t.actionCount() != actionCount) {
            throw new QTableFileException(file, "holds " + t.stateCount() + " states × " + t.actionCount()
                    + " actions, this learner has " + stateCount + " × " + actionCount);
        }
        System.arraycopy(t.values(), 0, q, 0, q.length);
    }

    /** @return the raw table, row-major by state; for file writing and tests in this package */
    double[] table() {
        return q;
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

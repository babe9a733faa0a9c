package io.github.conaim.learning;

import java.util.Objects;

/**
 * The choices {@link CstQLearning} leaves open: points on which CST 1.6's code, the 2018
 * application and the thesis text do not settle one reading.
 *
 * @param eMeaning        how the thesis's ε maps to CST's {@code e}; default
 *                        {@link EMeaning#GREEDY_IS_ONE_MINUS_EPSILON} (our resolution: thesis §7.5
 *                        calls ε "the probability of a random action", while CST's {@code e} is
 *                        the probability of the best action)
 * @param rewardAlignment which action's reward the late update receives; default
 *                        {@link RewardAlignment#ALIGNED} (our resolution: the reading in which
 *                        the pair (s_{t−1}, a_{t−1}) is updated with its own action's reward)
 * @param prefill         whether every state starts with every action recorded at 0; default
 *                        {@code false} (CST's code: the table starts empty; {@code true} is the
 *                        2018 application)
 * @param tieOrder        the order in which a state's actions are walked for the first maximum;
 *                        default {@link TieOrder#NAME_HASH} (CST's code: {@code java.util.HashMap}
 *                        iteration order of the action names)
 * @param stickiness      b, the probability that a random choice repeats the previous action
 *                        instead of drawing one; default {@value #DEFAULT_STICKINESS} (CST's code)
 */
public record CstOptions(EMeaning eMeaning, RewardAlignment rewardAlignment, boolean prefill, TieOrder tieOrder,
        double stickiness) {

    /** CST 1.6: {@code b = 0.95}. */
    public static final double DEFAULT_STICKINESS = 0.95;

    /** The defaults, each documented on its component above. */
    public static final CstOptions DEFAULTS = new CstOptions(EMeaning.GREEDY_IS_ONE_MINUS_EPSILON,
            RewardAlignment.ALIGNED, false, TieOrder.NAME_HASH, DEFAULT_STICKINESS);

    /** How the thesis's ε (probability of a random action) becomes CST's {@code e}. */
    public enum EMeaning {
        /** e = 1 − ε: the text's meaning (ε is the probability of a random action). */
        GREEDY_IS_ONE_MINUS_EPSILON,
        /** e = ε: the schedule's value passed straight to CST's {@code setE}. */
        GREEDY_IS_EPSILON
    }

    /** Which reward the late update of cycle t passes for the pair (s_{t−1}, a_{t−1}). */
    public enum RewardAlignment {
        /** r = reward(a_{t−1}): the pair is credited with its own action's reward. */
        ALIGNED,
        /**
         * r = reward(a_t): the reward of the action just chosen, one step late ("updated at
         * position e_{t−1}, a_{t−1} … with r_t").
         */
        SHIFTED
    }

    /** The order in which a state's recorded actions are walked (the first strict maximum wins). */
    public enum TieOrder {
        /** The action list's order (Q-table index order). */
        ACTION_ORDER,
        /**
         * The order in which a {@code java.util.HashMap} of default capacity 16 iterates the action
         * names: by bucket {@code (h ^ (h >>> 16)) & 15} of {@code String.hashCode()}. Within one
         * bucket a real HashMap iterates in insertion order, which in CST is the order in which the
         * state's actions were first set; we use the action list's order there instead. That is
         * exact when the names fall in distinct buckets, or with {@link CstOptions#prefill()} when
         * the prefill follows the action list; otherwise an approximation. With the names
         * {@link Action#name()}, the sets {@link ActionSet#NON_ATTENTIVE} (order TURN_RIGHT,
         * TURN_LEFT, MOVE_FORWARD, DO_NOTHING) and {@link ActionSet#GO_TO_SALIENCE}
         * (ROTATE_TOWARDS_WINNER, MOVE_FORWARD, DO_NOTHING) are exact; in
         * {@link ActionSet#KEEP_AWAY} MOVE_FORWARD and ROTATE_AWAY_FROM_WINNER share bucket 9.
         */
        NAME_HASH
    }

    /**
     * @throws NullPointerException     if an enum is null
     * @throws IllegalArgumentException if the stickiness is not in [0, 1]
     */
    public CstOptions {
        Objects.requireNonNull(eMeaning, "eMeaning");
        Objects.requireNonNull(rewardAlignment, "rewardAlignment");
        Objects.requireNonNull(tieOrder, "tieOrder");
        if (!(stickiness >= 0.0 && stickiness <= 1.0)) {
            throw new IllegalArgumentException("stickiness must be in [0, 1], got " + stickiness);
        }
    }

    /** @return these options with another e meaning */
    public CstOptions withEMeaning(EMeaning m) {
        return new CstOptions(m, rewardAlignment, prefill, tieOrder, stickiness);
    }

    /** @return these options with another reward alignment */
    public CstOptions withRewardAlignment(RewardAlignment r) {
        return new CstOptions(eMeaning, r, prefill, tieOrder, stickiness);
    }

    /** @return these options with prefill on or off */
    public CstOptions withPrefill(boolean p) {
        return new CstOptions(eMeaning, rewardAlignment, p, tieOrder, stickiness);
    }

    /** @return these options with another tie order */
    public CstOptions withTieOrder(TieOrder t) {
        return new CstOptions(eMeaning, rewardAlignment, prefill, t, stickiness);
    }

    /** @return these options with another stickiness */
    public CstOptions withStickiness(double b) {
        return new CstOptions(eMeaning, rewardAlignment, prefill, tieOrder, b);
    }
}

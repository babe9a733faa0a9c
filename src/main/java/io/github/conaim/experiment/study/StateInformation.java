package io.github.conaim.experiment.study;

import java.util.Arrays;
import java.util.HashMap;
import java.util.Map;
import java.util.Objects;

/**
 * How much a discrete state tells about a binary event, estimated on held-out data: a per-state
 * rate fitted on training steps predicts the event on held-out steps.
 * <ul>
 *   <li>the model: {@code p(s) = (k(s) + p0)/(n(s) + 1)}, the event's count k and visits n of
 *       state s in training smoothed by one pseudo-visit at the training base rate p0 (an unseen
 *       state predicts p0);</li>
 *   <li>{@link Result#auc()}: the held-out area under the ROC curve of p, ties counted one half
 *       (0.5 is no information, 1 a perfect ranking);</li>
 *   <li>{@link Result#entropyShare()}: the share of the event's entropy explained on held-out
 *       steps, {@code 1 − CE(p)/CE(p0)}, the cross-entropy of the model against that of the base
 *       rate (0 is no information, 1 a certain prediction; negative when the model does worse
 *       than the base rate on new data);</li>
 *   <li>{@link Result#distinctStates()}: the states visited in training;</li>
 *   <li>{@link Result#unseenShare()}: the share of held-out steps in a state never seen in training.</li>
 * </ul>
 */
public final class StateInformation {

    /** Probabilities are kept in [ε, 1 − ε] for the cross-entropy. */
    static final double CLIP = 1e-6;

    /**
     * The estimates.
     *
     * @param auc            held-out ROC area, NaN when the held-out steps hold only one class
     * @param entropyShare   held-out share of entropy explained, NaN when the base rate is 0 or 1
     * @param distinctStates states visited in training
     * @param unseenShare    share of held-out steps in states unseen in training
     * @param baseRate       the event's rate in training
     */
    public record Result(double auc, double entropyShare, int distinctStates, double unseenShare, double baseRate) {
    }

    private StateInformation() {
    }

    /**
     * @param trainStates   the state of each training step
     * @param trainEvents   whether the event followed each training step
     * @param heldOutStates the state of each held-out step
     * @param heldOutEvents whether the event followed each held-out step
     * @return the estimates
     * @throws IllegalArgumentException if the arrays of one part differ in length or a part is empty
     */
    public static Result estimate(int[] trainStates, boolean[] trainEvents, int[] heldOutStates,
            boolean[] heldOutEvents) {
        requireSame(trainStates, trainEvents, "training");
        requireSame(heldOutStates, heldOutEvents, "held-out");
        Map<Integer, int[]> counts = new HashMap<>(); // state -> {visits, events}
        int events = 0;
        for (int i = 0; i < trainStates.length; i++) {
            int[] c = counts.computeIfAbsent(trainStates[i], k -> new int[2]);
            c[0]++;
            if (trainEvents[i]) {
                c[1]++;
                events++;
            }
        }
        double p0 = (double) events / trainStates.length;
        double[] score = new double[heldOutStates.length];
        int unseen = 0;
        for (int i = 0; i < heldOutStates.length; i++) {
            int[] c = counts.get(heldOutStates[i]);
            if (c == null) {
                unseen++;
                score[i] = p0;
            } else {
                score[i] = (c[1] + p0) / (c[0] + 1.0);
            }
        }
        double share = Double.NaN;
        if (p0 > 0 && p0 < 1) {
            double model = crossEntropy(score, heldOutEvents);
            double[] base = new double[score.length];
            Arrays.fill(base, p0);
            share = 1.0 - model / crossEntropy(base, heldOutEvents);
        }
        return new Result(auc(score, heldOutEvents), share, counts.size(),
                (double) unseen / heldOutStates.length, p0);
    }

    /**
     * The ROC area of scores for labels: the probability that a random positive scores above a
     * random negative, ties counting one half (the Mann–Whitney statistic over n₁·n₀).
     *
     * @return the area, NaN when the labels hold only one class
     */
    public static double auc(double[] score, boolean[] label) {
        Objects.requireNonNull(score, "score");
        Objects.requireNonNull(label, "label");
        if (score.length != label.length) {
            throw new IllegalArgumentException(score.length + " scores for " + label.length + " labels");
        }
        int n = score.length;
        Integer[] order = new Integer[n];
        for (int i = 0; i < n; i++) {
            order[i] = i;
        }
        Arrays.sort(order, (a, b) -> Double.compare(score[a], score[b]));
        double rankSum = 0;
        long positives = 0;
        int i = 0;
        while (i < n) {
            int j = i;
            while (j + 1 < n && score[order[j + 1]] == score[order[i]]) {
                j++;
            }
            double rank = (i + j) / 2.0 + 1.0; // the mean of ranks i+1 .. j+1
            for (int k = i; k <= j; k++) {
                if (label[order[k]]) {
                    rankSum += rank;
                    positives++;
                }
            }
            i = j + 1;
        }
        long negatives = n - positives;
        if (positives == 0 || negatives == 0) {
            return Double.NaN;
        }
        return (rankSum - positives * (positives + 1) / 2.0) / ((double) positives * negatives);
    }

    /**
     * Marks the steps of one episode followed by a collision within {@code k} actions: step t (the
     * t-th action, 0-based) of an episode of {@code steps} actions that ended in a collision is
     * marked when the colliding action, the last, is among actions t … t + k − 1.
     *
     * @return one mark per action
     */
    public static boolean[] collisionWithin(int steps, boolean collided, int k) {
        if (k < 1) {
            throw new IllegalArgumentException("k must be at least 1, got " + k);
        }
        boolean[] out = new boolean[steps];
        if (collided) {
            for (int t = Math.max(0, steps - k); t < steps; t++) {
                out[t] = true;
            }
        }
        return out;
    }

    private static double crossEntropy(double[] p, boolean[] y) {
        double s = 0;
        for (int i = 0; i < p.length; i++) {
            double q = Math.min(1 - CLIP, Math.max(CLIP, p[i]));
            s -= y[i] ? Math.log(q) : Math.log(1 - q);
        }
        return s / p.length;
    }

    private static void requireSame(int[] s, boolean[] e, String what) {
        Objects.requireNonNull(s, what + " states");
        Objects.requireNonNull(e, what + " events");
        if (s.length != e.length) {
            throw new IllegalArgumentException(what + ": " + s.length + " states for " + e.length + " events");
        }
        if (s.length == 0) {
            throw new IllegalArgumentException(what + ": no steps");
        }
    }
}

package io.github.conaim.attention;

import java.util.Arrays;
import java.util.Iterator;
import java.util.List;

/**
 * CONAIM's attentional map M (thesis §3.2.1, SPEC §5): 1.0 everywhere ("an environment without
 * winners") plus the contribution of each active winner's attentional course.
 */
public final class AttentionalMap {

    /** SPEC §5: the attentional map's value with no active winner, and its initial value. */
    public static final double BASELINE = 1.0;

    private AttentionalMap() {
    }

    /**
     * Computes M(now) from the active winners, first removing from {@code active} every winner
     * whose course is over at {@code now} (SPEC §5: they leave the list while M(t) is computed).
     *
     * @param active the active winners, oldest first; modified
     * @param now    the mind-clock time, ms
     * @param ior    the attentional course
     * @param out    receives M(now)
     */
    public static void compute(List<Winner> active, long now, InhibitionOfReturn ior, double[] out) {
        Arrays.fill(out, BASELINE);
        for (Iterator<Winner> it = active.iterator(); it.hasNext();) {
            Winner w = it.next();
            if (ior.isOver(w, now)) {
                it.remove();
            } else {
                ior.contribute(w, now, out);
            }
        }
    }
}

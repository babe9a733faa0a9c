package io.github.conaim.attention;

/**
 * The attentional course of a winner: how it raises and then inhibits the attentional map over
 * time (thesis §3.2.1, §6.1.1: "negative exponentials as a function of time"), and when it is
 * over. Pluggable; {@link ExponentialInhibitionOfReturn} is SPEC §5's default.
 *
 * <p>The attentional map at time t is {@code 1.0} plus the contributions of every active winner.
 * Implementations read time only from the arguments, so they run on the mind's clock.
 */
public interface InhibitionOfReturn {

    /**
     * @param winner a winner in the active list
     * @param now    the current mind-clock time, ms
     * @return true when the winner's course is over at {@code now}: it leaves the active list and
     *         contributes nothing more
     */
    boolean isOver(Winner winner, long now);

    /**
     * Adds the winner's contribution at {@code now} to the attentional map, at its index and,
     * spread, at the others.
     *
     * @param winner a winner whose course is not over
     * @param now    the current mind-clock time, ms
     * @param map    the attentional map being computed
     */
    void contribute(Winner winner, long now, double[] map);
}

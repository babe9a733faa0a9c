package io.github.conaim.experiment.piaget;

/**
 * The learning and episode parameters of a Piagetian experiment run.
 *
 * @param trainEpisodes  training episodes of the learned agent
 * @param testEpisodes   greedy test episodes (and episodes of the random agent)
 * @param episodeCycles  cognitive cycles (actions) per episode
 * @param epsilonStart   ε at the first training episode (linear decay to 0 at the last)
 * @param alpha          learning rate
 * @param gamma          discount
 * @param tau            discretisation levels of eq. 7.1
 * @param lambda         level width of eq. 7.1
 * @param cyclePeriodMs  simulated ms per cycle (the scene's)
 */
public record PiagetParameters(int trainEpisodes, int testEpisodes, int episodeCycles, double epsilonStart,
        double alpha, double gamma, int tau, double lambda, int cyclePeriodMs) {

    /** @throws IllegalArgumentException naming the parameter out of range */
    public PiagetParameters {
        if (trainEpisodes < 1 || testEpisodes < 1 || episodeCycles < 1 || cyclePeriodMs < 1) {
            throw new IllegalArgumentException("episodes, test episodes, cycles per episode and the cycle period must be"
                    + " positive, got " + trainEpisodes + ", " + testEpisodes + ", " + episodeCycles + ", " + cyclePeriodMs);
        }
        if (!(epsilonStart >= 0 && epsilonStart <= 1) || !(alpha > 0 && alpha <= 1) || !(gamma >= 0 && gamma <= 1)) {
            throw new IllegalArgumentException("epsilonStart and gamma must be in [0, 1], alpha in (0, 1]");
        }
    }

    /** @return these parameters with other episode counts */
    public PiagetParameters withEpisodes(int train, int test) {
        return new PiagetParameters(train, test, episodeCycles, epsilonStart, alpha, gamma, tau, lambda, cyclePeriodMs);
    }
}

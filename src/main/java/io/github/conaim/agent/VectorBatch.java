package io.github.conaim.agent;

/**
 * Arrays a caller keeps and {@link VectorEnvironment#stepInto}/{@link VectorEnvironment#resetInto} overwrite: row i for
 * environment i. The accessors return the arrays themselves (no copies), so that a learner reads
 * them in place.
 */
public final class VectorBatch {
    final double[][] observations;
    final double[][] finalObservations;
    final double[] rewards;
    final boolean[] terminated;
    final boolean[] truncated;
    final boolean[] hasFinal;

    /**
     * @param size    how many environments
     * @param obsSize the length of a flattened observation
     */
    public VectorBatch(int size, int obsSize) {
        observations = new double[size][obsSize];
        finalObservations = new double[size][obsSize];
        rewards = new double[size];
        terminated = new boolean[size];
        truncated = new boolean[size];
        hasFinal = new boolean[size];
    }

    /** @return each environment's flattened observation (after a same-step reset, the next episode's first) */
    public double[][] observations() {
        return observations;
    }

    /** @return same-step mode: row i the ending step's flattened observation where {@link #hasFinal()} */
    public double[][] finalObservations() {
        return finalObservations;
    }

    /** @return the step's rewards */
    public double[] rewards() {
        return rewards;
    }

    /** @return whether the step ended the episode in a collision */
    public boolean[] terminated() {
        return terminated;
    }

    /** @return whether the step reached the action limit */
    public boolean[] truncated() {
        return truncated;
    }

    /** @return whether row i of {@link #finalObservations()} was written by the last step */
    public boolean[] hasFinal() {
        return hasFinal;
    }

    /** @return how many environments */
    public int size() {
        return rewards.length;
    }
}

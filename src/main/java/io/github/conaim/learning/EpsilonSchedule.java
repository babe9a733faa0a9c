package io.github.conaim.learning;

/** The exploration probability ε as a function of the episode (0-based). */
@FunctionalInterface
public interface EpsilonSchedule {

    /**
     * @param episode the episode, 0-based
     * @return ε for that episode, in [0, 1]
     */
    double epsilon(int episode);

    /**
     * @param epsilon the same ε for every episode, in [0, 1] (0 for greedy testing)
     * @return the schedule
     */
    static EpsilonSchedule constant(double epsilon) {
        if (!(epsilon >= 0.0 && epsilon <= 1.0)) {
            throw new IllegalArgumentException("epsilon must be in [0, 1], got " + epsilon);
        }
        return episode -> epsilon;
    }
}

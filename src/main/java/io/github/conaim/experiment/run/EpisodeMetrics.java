package io.github.conaim.experiment.run;

import java.util.Arrays;

/**
 * The metrics of one episode (SPEC §6): total reward, steps, collision, distance travelled,
 * area covered (distinct 0.25 m cells visited), distinct states visited and the count of each
 * action, in the order of the experiment's action set.
 *
 * @param phase         {@code train} or {@code test}
 * @param episode       0-based index within its phase
 * @param totalReward   sum of the rewards credited in the episode
 * @param steps         actions taken
 * @param collided      whether it ended in a collision
 * @param distance      path length of the robot, m
 * @param areaCells     distinct cells of {@link EpisodeTracker#CELL_SIZE} visited
 * @param visitedStates distinct learner states seen
 * @param actionCounts  how often each action was chosen
 */
public record EpisodeMetrics(String phase, int episode, double totalReward, int steps, boolean collided,
        double distance, int areaCells, int visitedStates, int[] actionCounts) {

    /** Training phase name. */
    public static final String TRAIN = "train";
    /** Test phase name. */
    public static final String TEST = "test";

    /** Copies the counts, so the record stays a value. */
    public EpisodeMetrics {
        actionCounts = actionCounts.clone();
    }

    @Override
    public int[] actionCounts() {
        return actionCounts.clone();
    }

    /** @return the count of action {@code index} */
    public int actionCount(int index) {
        return actionCounts[index];
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof EpisodeMetrics m && phase.equals(m.phase) && episode == m.episode
                && Double.compare(totalReward, m.totalReward) == 0 && steps == m.steps && collided == m.collided
                && Double.compare(distance, m.distance) == 0 && areaCells == m.areaCells
                && visitedStates == m.visitedStates && Arrays.equals(actionCounts, m.actionCounts);
    }

    @Override
    public int hashCode() {
        return 31 * java.util.Objects.hash(phase, episode, totalReward, steps, collided, distance, areaCells,
                visitedStates) + Arrays.hashCode(actionCounts);
    }

    @Override
    public String toString() {
        return phase + "#" + episode + "[reward=" + totalReward + ", steps=" + steps + ", collided=" + collided
                + ", distance=" + distance + ", area=" + areaCells + ", states=" + visitedStates
                + ", actions=" + Arrays.toString(actionCounts) + "]";
    }
}

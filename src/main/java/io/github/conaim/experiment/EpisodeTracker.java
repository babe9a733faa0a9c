package io.github.conaim.experiment;

import io.github.conaim.robot.Pose;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

/** Accumulates the pose-based metrics of one episode: distance, area cells, states, trajectory. */
public final class EpisodeTracker {

    /** Side of the cells counted as area covered, m (SPEC §6). */
    public static final double CELL_SIZE = 0.25;

    private final Set<Long> cells = new HashSet<>();
    private final Set<Integer> states = new HashSet<>();
    private final List<Pose> trajectory;
    private Pose last;
    private double distance;

    /** @param keepTrajectory whether to keep every pose (test runs plot them) */
    public EpisodeTracker(boolean keepTrajectory) {
        this.trajectory = keepTrajectory ? new ArrayList<>() : null;
    }

    /** Records the robot's pose after a cycle (and the start pose). */
    public void pose(Pose p) {
        if (last != null) {
            distance += Math.hypot(p.x() - last.x(), p.y() - last.y());
        }
        last = p;
        long cx = (long) Math.floor(p.x() / CELL_SIZE);
        long cy = (long) Math.floor(p.y() / CELL_SIZE);
        cells.add((cx << 32) ^ (cy & 0xffffffffL));
        if (trajectory != null) {
            trajectory.add(p);
        }
    }

    /** Records a learner state seen. */
    public void state(int s) {
        if (s >= 0) {
            states.add(s);
        }
    }

    /** @return path length so far, m */
    public double distance() {
        return distance;
    }

    /** @return distinct cells visited */
    public int areaCells() {
        return cells.size();
    }

    /** @return distinct states seen */
    public int visitedStates() {
        return states.size();
    }

    /** @return the poses recorded, or an empty list when not kept */
    public List<Pose> trajectory() {
        return trajectory == null ? List.of() : List.copyOf(trajectory);
    }
}

package io.github.conaim.experiment.run;

import io.github.conaim.robot.Pose;
import java.util.ArrayList;
import java.util.List;

/** Accumulates the pose-based metrics of one episode: distance, area cells, states, trajectory. */
public final class EpisodeTracker {

    /** Side of the cells counted as area covered, m (SPEC §6). */
    public static final double CELL_SIZE = io.github.conaim.agent.NoveltyReward.CELL_SIZE;

    private final LongSet cells = new LongSet();
    private final LongSet states = new LongSet();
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

    /** A set of longs by open addressing with linear probing, without boxing: only its size is read. */
    private static final class LongSet {
        private long[] keys = new long[64];
        private boolean[] full = new boolean[64];
        private int size;

        void add(long key) {
            int mask = keys.length - 1;
            int i = slot(key, mask);
            while (full[i]) {
                if (keys[i] == key) {
                    return;
                }
                i = (i + 1) & mask;
            }
            keys[i] = key;
            full[i] = true;
            if (++size * 2 > keys.length) {
                grow();
            }
        }

        int size() {
            return size;
        }

        private static int slot(long key, int mask) {
            long h = key * 0x9E3779B97F4A7C15L;
            return (int) (h ^ (h >>> 32)) & mask;
        }

        private void grow() {
            long[] oldKeys = keys;
            boolean[] oldFull = full;
            keys = new long[oldKeys.length * 2];
            full = new boolean[oldKeys.length * 2];
            int mask = keys.length - 1;
            for (int j = 0; j < oldKeys.length; j++) {
                if (oldFull[j]) {
                    int i = slot(oldKeys[j], mask);
                    while (full[i]) {
                        i = (i + 1) & mask;
                    }
                    keys[i] = oldKeys[j];
                    full[i] = true;
                }
            }
        }
    }
}

package io.github.conaim.agent;

import io.github.conaim.core.Memory;
import io.github.conaim.learning.EpisodeListener;
import io.github.conaim.learning.RewardFunction;
import io.github.conaim.robot.Pose;
import java.util.HashSet;
import java.util.Objects;
import java.util.Set;

/**
 * Beyond the thesis: a coverage term added to another reward. A step that does not collide and
 * ends in a square cell of side {@value #CELL_SIZE} m (the cells of the area metric) not yet
 * visited in this episode earns {@code bonus} more. The pose is read from the ground-truth memory
 * when the step is rewarded; the visited cells are forgotten when an episode starts. A learning
 * agent's learner is given it as its reward function (the spec's {@code novelty}); for an
 * {@link Env} the same term is the wrapper {@link NoveltyBonus}.
 */
public final class NoveltyReward implements RewardFunction, EpisodeListener {

    /** Side of the cells, m: those of the area covered (SPEC §6). */
    public static final double CELL_SIZE = 0.25;

    private final RewardFunction base;
    private final double bonus;
    private final Memory pose;
    private final Set<Long> visited = new HashSet<>();

    /**
     * @param base  the reward the term is added to
     * @param bonus the reward of entering a new cell, finite
     * @param pose  the memory holding the body's {@link Pose}
     */
    public NoveltyReward(RewardFunction base, double bonus, Memory pose) {
        this.base = Objects.requireNonNull(base, "base");
        if (!Double.isFinite(bonus)) {
            throw new IllegalArgumentException("bonus must be finite, got " + bonus);
        }
        this.bonus = bonus;
        this.pose = Objects.requireNonNull(pose, "pose");
    }

    @Override
    public double reward(Step step) {
        double r = base.reward(step);
        if (step.collided() || !(pose.getI() instanceof Pose p)) {
            return r;
        }
        return visited.add(cell(p)) ? r + bonus : r;
    }

    /**
     * @param p a pose
     * @return the key of the {@value #CELL_SIZE} m cell it is in
     */
    static long cell(Pose p) {
        long cx = (long) Math.floor(p.x() / CELL_SIZE);
        long cy = (long) Math.floor(p.y() / CELL_SIZE);
        return (cx << 32) ^ (cy & 0xffffffffL);
    }

    @Override
    public void episodeStarted(int episode) {
        visited.clear();
    }

    @Override
    public String toString() {
        return base + " + novelty " + bonus + " per new " + CELL_SIZE + " m cell";
    }
}

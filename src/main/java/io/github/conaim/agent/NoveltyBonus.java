package io.github.conaim.agent;

import java.util.HashSet;
import java.util.Objects;
import java.util.Set;

/**
 * The novelty reward of {@link NoveltyReward} as a wrapper: a step that does not terminate and
 * ends in a {@value NoveltyReward#CELL_SIZE} m cell not yet visited in this episode earns
 * {@code bonus} more. The pose is the step's {@link Environment.Info#pose()}; the visited cells
 * are forgotten at each reset. On an environment whose spec has no novelty term of its own it gives
 * exactly the rewards of the same environment with {@code novelty = bonus} in its spec.
 */
public final class NoveltyBonus extends RewardWrapper {

    private final double bonus;
    private final Set<Long> visited = new HashSet<>();

    /**
     * @param env   the environment to wrap: its body has a pose
     * @param bonus the reward of entering a new cell, finite
     * @throws IllegalArgumentException on a non-finite bonus or a body without a pose
     */
    public NoveltyBonus(Env env, double bonus) {
        super(env);
        if (!Double.isFinite(bonus)) {
            throw new IllegalArgumentException("bonus must be finite, got " + bonus);
        }
        if (!(Objects.requireNonNull(env.unwrapped().body(), "body") instanceof io.github.conaim.robot.PoseSensor)) {
            throw new IllegalArgumentException("a novelty bonus needs a body with a pose (PoseSensor)");
        }
        this.bonus = bonus;
    }

    @Override
    protected double reward(Environment.StepResult step) {
        double r = step.reward();
        if (step.terminated() || step.info().pose() == null) {
            return r;
        }
        return visited.add(NoveltyReward.cell(step.info().pose())) ? r + bonus : r;
    }

    @Override
    protected void episodeStarted() {
        visited.clear();
    }

    /** @return the bonus of a new cell */
    public double bonus() {
        return bonus;
    }
}

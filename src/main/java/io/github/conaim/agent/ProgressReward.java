package io.github.conaim.agent;

import io.github.conaim.core.Codelet;
import io.github.conaim.core.Memory;
import io.github.conaim.learning.RewardFunction;
import io.github.conaim.robot.Pose;
import java.util.Objects;

/**
 * Beyond the thesis: a progress term added to another reward. A step that does not collide earns
 * {@code perMetre} times the distance the body moved forward along its heading in it: with the
 * pose (x₀, y₀, θ₀) sensed in the cycle the action was chosen in and (x₁, y₁, θ₁) in the cycle
 * after, {@code (x₁ − x₀)·cos θ₀ + (y₁ − y₀)·sin θ₀} (negative when it backed off, 0 for a turn in
 * place). The poses come from the ground-truth memory; its {@link #tracker()} codelet, which the
 * agent runs every cycle in the learning phase before the state and the learner, remembers this
 * cycle's pose and the previous one's, so the term reads the last step's movement whoever asks
 * (the learner codelet, or {@link Environment#step}). The first cycle of a mind has no previous
 * pose and earns no term.
 */
public final class ProgressReward implements RewardFunction {

    private final RewardFunction base;
    private final double perMetre;
    private final Memory pose;
    private final Tracker tracker = new Tracker();
    private Pose previous;
    private Pose current;

    /**
     * @param base     the reward the term is added to
     * @param perMetre the reward per metre moved forward, finite
     * @param pose     the memory holding the body's {@link Pose}
     */
    public ProgressReward(RewardFunction base, double perMetre, Memory pose) {
        this.base = Objects.requireNonNull(base, "base");
        if (!Double.isFinite(perMetre)) {
            throw new IllegalArgumentException("perMetre must be finite, got " + perMetre);
        }
        this.perMetre = perMetre;
        this.pose = Objects.requireNonNull(pose, "pose");
    }

    /**
     * @param from the pose the step started from
     * @param to   the pose it ended in
     * @return the distance moved along {@code from}'s heading, m
     */
    public static double forwardDistance(Pose from, Pose to) {
        return (to.x() - from.x()) * Math.cos(from.yaw()) + (to.y() - from.y()) * Math.sin(from.yaw());
    }

    /** @return the codelet that remembers the poses; the agent's mind runs it every cycle */
    public Codelet tracker() {
        return tracker;
    }

    /** Remembers the pose now in the memory as this cycle's, the one before as the previous cycle's. */
    synchronized void track() {
        previous = current;
        current = pose.getI() instanceof Pose p ? p : null;
    }

    @Override
    public double reward(Step step) {
        double r = base.reward(step);
        Pose from;
        Pose to;
        synchronized (this) {
            from = previous;
            to = current;
        }
        if (step.collided() || from == null || to == null) {
            return r;
        }
        return r + perMetre * forwardDistance(from, to);
    }

    @Override
    public String toString() {
        return base + " + progress " + perMetre + " per metre forward";
    }

    /** Runs {@link #track()} every cycle. */
    private final class Tracker extends Codelet {

        Tracker() {
            setName("ProgressTracker");
        }

        @Override
        public void accessMemoryObjects() {
            // reads the pose memory it was given at construction
        }

        @Override
        public void calculateActivation() {
            // runs every cycle: the default activation 0 meets the default threshold 0
        }

        @Override
        public void proc() {
            track();
        }
    }
}

package io.github.conaim.learning;

/**
 * The rewards of eq. 7.3 and §7.5 (SPEC §6): move forward 1, any turn or rotation 0.5, do nothing
 * 0, by the action's {@link Action#motion() motion}, so an action of one's own is rewarded as
 * the motion it declares. The step that ends in a collision earns the collision reward instead of its action's
 * (0 by default, a parameter).
 */
public record ActionRewards(double forward, double turn, double doNothing, double collision) implements RewardFunction {

    /** SPEC §6. */
    public static final double DEFAULT_FORWARD = 1.0;
    /** SPEC §6. */
    public static final double DEFAULT_TURN = 0.5;
    /** SPEC §6. */
    public static final double DEFAULT_DO_NOTHING = 0.0;
    /** SPEC §6 [resolution]. */
    public static final double DEFAULT_COLLISION = 0.0;

    /**
     * @param forward   reward of move forward
     * @param turn      reward of any turn or rotation
     * @param doNothing reward of do nothing
     * @param collision reward of the step that ends in a collision, whatever its action
     * @throws IllegalArgumentException if a value is not finite, naming it
     */
    public ActionRewards {
        finite(forward, "forward");
        finite(turn, "turn");
        finite(doNothing, "do-nothing");
        finite(collision, "collision");
    }

    /** @return the thesis rewards: 1, 0.5, 0, collision 0 */
    public static ActionRewards thesis() {
        return new ActionRewards(DEFAULT_FORWARD, DEFAULT_TURN, DEFAULT_DO_NOTHING, DEFAULT_COLLISION);
    }

    /** @return the thesis rewards with another collision reward */
    public static ActionRewards withCollision(double collision) {
        return new ActionRewards(DEFAULT_FORWARD, DEFAULT_TURN, DEFAULT_DO_NOTHING, collision);
    }

    /** @return a copy with another collision reward */
    public ActionRewards collisionOf(double c) {
        return new ActionRewards(forward, turn, doNothing, c);
    }

    @Override
    public double reward(Step step) {
        return reward(step.action(), step.collided());
    }

    /**
     * @param action   the executed action
     * @param collided whether its step ended in a collision
     * @return the collision reward, or the reward of the action's {@link Action#motion() motion}
     */
    public double reward(Action action, boolean collided) {
        if (collided) {
            return collision;
        }
        switch (action.motion()) {
            case FORWARD:
                return forward;
            case STILL:
                return doNothing;
            default:
                return turn;
        }
    }

    private static void finite(double v, String name) {
        if (!Double.isFinite(v)) {
            throw new IllegalArgumentException(name + " reward must be finite, got " + v);
        }
    }
}

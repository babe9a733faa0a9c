package io.github.conaim.learning;

/**
 * The rewards of eq. 7.3 and §7.5 (SPEC §6): move forward 1, any turn or rotation 0.5, do nothing
 * 0. The step that ends in a collision earns the collision reward instead of its action's
 * (0 by default, a parameter).
 */
public final class ActionRewards implements RewardFunction {

    /** SPEC §6. */
    public static final double DEFAULT_FORWARD = 1.0;
    /** SPEC §6. */
    public static final double DEFAULT_TURN = 0.5;
    /** SPEC §6. */
    public static final double DEFAULT_DO_NOTHING = 0.0;
    /** SPEC §6 [resolution]. */
    public static final double DEFAULT_COLLISION = 0.0;

    private final double forward;
    private final double turn;
    private final double doNothing;
    private final double collision;

    /**
     * @param forward   reward of move forward
     * @param turn      reward of any turn or rotation
     * @param doNothing reward of do nothing
     * @param collision reward of the step that ends in a collision, whatever its action
     * @throws IllegalArgumentException if a value is not finite
     */
    public ActionRewards(double forward, double turn, double doNothing, double collision) {
        this.forward = finite(forward, "forward");
        this.turn = finite(turn, "turn");
        this.doNothing = finite(doNothing, "doNothing");
        this.collision = finite(collision, "collision");
    }

    /** @return the thesis rewards: 1, 0.5, 0, collision 0 */
    public static ActionRewards thesis() {
        return new ActionRewards(DEFAULT_FORWARD, DEFAULT_TURN, DEFAULT_DO_NOTHING, DEFAULT_COLLISION);
    }

    /** @return the thesis rewards with another collision reward */
    public static ActionRewards withCollision(double collision) {
        return new ActionRewards(DEFAULT_FORWARD, DEFAULT_TURN, DEFAULT_DO_NOTHING, collision);
    }

    @Override
    public double reward(Action action, boolean collided) {
        if (collided) {
            return collision;
        }
        if (action == Action.MOVE_FORWARD) {
            return forward;
        }
        if (action == Action.DO_NOTHING) {
            return doNothing;
        }
        return turn; // every other action is a turn or a rotation
    }

    private static double finite(double v, String name) {
        if (!Double.isFinite(v)) {
            throw new IllegalArgumentException(name + " reward must be finite, got " + v);
        }
        return v;
    }

    @Override
    public String toString() {
        return "ActionRewards[forward=" + forward + ", turn=" + turn + ", doNothing=" + doNothing
                + ", collision=" + collision + "]";
    }
}

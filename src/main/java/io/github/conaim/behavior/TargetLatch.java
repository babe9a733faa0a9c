package io.github.conaim.behavior;

/**
 * When a rotate behaviour fixes its target heading (yaw + sonarAngle(ξ), + π to face away).
 * The thesis computes the target once the action is chosen and runs the P controller "until the
 * learner sends a new action" (§7.4); Appendix A tunes it to reach a fixed angle. Recomputing the
 * target every cycle from the current yaw would chase a target that moves with the robot and never
 * meet the stop tolerance.
 */
public enum TargetLatch {
    /**
     * Default. Fixed when the learner chooses the rotation after a cycle in which it chose
     * something else (or at an episode's start), then held while the learner keeps choosing it.
     */
    ON_SELECTION,
    /** As {@link #ON_SELECTION}, and fixed again when the winner's index changes meanwhile. */
    ON_SELECTION_OR_NEW_WINNER,
    /** Recomputed every cycle (for comparison only: the robot then rotates while the winner stays). */
    EVERY_CYCLE
}

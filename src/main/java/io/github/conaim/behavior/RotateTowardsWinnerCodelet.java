package io.github.conaim.behavior;

import io.github.conaim.learning.Action;

/** Rotate towards the winner: target heading yaw + sonarAngle(ξ) (SPEC §6). */
public class RotateTowardsWinnerCodelet extends RotateBehaviorCodelet {

    /** With the thesis controller and {@link TargetLatch#ON_SELECTION}. */
    public RotateTowardsWinnerCodelet() {
        this(new HeadingController(), TargetLatch.ON_SELECTION);
    }

    /**
     * @param controller the P controller
     * @param latch      when the target heading is fixed
     */
    public RotateTowardsWinnerCodelet(HeadingController controller, TargetLatch latch) {
        super(Action.ROTATE_TOWARDS_WINNER, controller, latch);
    }
}

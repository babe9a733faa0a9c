package io.github.conaim.behavior;

import io.github.conaim.learning.Action;

/** Rotate away from the winner: target heading yaw + sonarAngle(ξ) + π (SPEC §6 [resolution]). */
public class RotateAwayFromWinnerCodelet extends RotateBehaviorCodelet {

    /** With the thesis controller and {@link TargetLatch#ON_SELECTION}. */
    public RotateAwayFromWinnerCodelet() {
        this(new HeadingController(), TargetLatch.ON_SELECTION);
    }

    /**
     * @param controller the P controller
     * @param latch      when the target heading is fixed
     */
    public RotateAwayFromWinnerCodelet(HeadingController controller, TargetLatch latch) {
        super(Action.ROTATE_AWAY_FROM_WINNER, controller, latch);
    }
}

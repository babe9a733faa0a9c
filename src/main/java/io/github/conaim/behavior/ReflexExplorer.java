package io.github.conaim.behavior;

import java.util.Objects;

/**
 * A hand-written obstacle-avoiding explorer over the 8 front sonars: the reference that a learned
 * agent's task score is measured against ({@code experiment.stats.TaskScore}). It drives straight
 * ahead while the way ahead is clear and turns in place, away from the nearer side, until it is
 * clear again:
 * <ol>
 *   <li>the front clearance is the smallest of the four middle sonars (±10°, ±30°); the left
 *       clearance the smallest of the two left sonars (90°, 50°), the right clearance likewise;</li>
 *   <li>while turning, it keeps turning the same way until the front clearance is at least
 *       {@link #clearDistance()} (the hysteresis keeps it from shimmying between left and
 *       right);</li>
 *   <li>otherwise, when the front clearance is below {@link #turnDistance()}, it starts to turn
 *       towards the side with the larger clearance (left on a tie);</li>
 *   <li>otherwise, when one side's clearance is below {@link #sideDistance()}, it turns away from
 *       that side for this cycle only;</li>
 *   <li>otherwise it drives forward.</li>
 * </ol>
 * A turn is in place: the wheels at minus and plus the forward command's mean speed. The
 * explorer is deterministic; it holds one bit of state (the direction of a turn under way), so
 * {@link Driver#reset()} it at the start of an episode.
 *
 * <p>Its distances were tuned once, on the selection seeds of the study that introduced it, and
 * are frozen as {@link #FROZEN}.
 *
 * @param turnDistance  a front clearance below this starts a turn, m, in (0, 10]
 * @param clearDistance a turn ends when the front clearance reaches this, m, at least
 *                      {@code turnDistance}
 * @param sideDistance  a side clearance below this steers away, m, in [0, 10]
 */
public record ReflexExplorer(double turnDistance, double clearDistance, double sideDistance) {

    /**
     * The frozen reference: turn below 0.4 m ahead, go on at 0.6 m, steer away below 0.2 m aside;
     * the best mean area of a 45-point grid on seeds 1–10 of the static and dynamic scenes
     * (docs/learning.md gives the grid and its results).
     */
    public static final ReflexExplorer FROZEN = new ReflexExplorer(0.4, 0.6, 0.2);

    /** What the explorer does in a cycle. */
    public enum Move {
        /** Both wheels at the forward command. */
        FORWARD,
        /** Turn left in place. */
        LEFT,
        /** Turn right in place. */
        RIGHT,
        /** Both wheels stopped (the explorer never stops; other controllers may). */
        STOP
    }

    /**
     * A controller of moves from the front sonars, run by the reference runner: the explorer's
     * {@link Driver}, or a fixed pattern to compare it with.
     */
    public interface Controller {

        /** Forgets any state: the start of an episode. */
        void reset();

        /**
         * @param sonar the 8 front sonar readings, index 0 leftmost (90°), in metres
         * @return the move of this cycle
         */
        Move decide(double[] sonar);
    }

    /** @throws IllegalArgumentException naming the distance out of range */
    public ReflexExplorer {
        if (!(turnDistance > 0 && turnDistance <= 10)) {
            throw new IllegalArgumentException("turnDistance must be in (0, 10] m, got " + turnDistance);
        }
        if (!(clearDistance >= turnDistance && clearDistance <= 10)) {
            throw new IllegalArgumentException("clearDistance must be in [turnDistance, 10] m, got " + clearDistance);
        }
        if (!(sideDistance >= 0 && sideDistance <= 10)) {
            throw new IllegalArgumentException("sideDistance must be in [0, 10] m, got " + sideDistance);
        }
    }

    /** @return a driver of this explorer, with no turn under way */
    public Driver driver() {
        return new Driver(this);
    }

    /** The explorer's state over an episode: which way a turn under way goes. */
    public static final class Driver implements Controller {

        private final ReflexExplorer p;
        private Move turning;

        private Driver(ReflexExplorer p) {
            this.p = p;
        }

        /** Forgets a turn under way: the start of an episode. */
        @Override
        public void reset() {
            turning = null;
        }

        /**
         * @param sonar the 8 front sonar readings, index 0 leftmost (90°), in metres
         * @return the move of this cycle
         * @throws IllegalArgumentException if there are not 8 readings or one is NaN
         */
        @Override
        public Move decide(double[] sonar) {
            Objects.requireNonNull(sonar, "sonar");
            if (sonar.length != 8) {
                throw new IllegalArgumentException("the reflex explorer reads 8 front sonars, got " + sonar.length);
            }
            for (int i = 0; i < 8; i++) {
                if (Double.isNaN(sonar[i])) {
                    throw new IllegalArgumentException("sonar reading " + i + " is NaN");
                }
            }
            double front = Math.min(Math.min(sonar[2], sonar[3]), Math.min(sonar[4], sonar[5]));
            double left = Math.min(sonar[0], sonar[1]);
            double right = Math.min(sonar[6], sonar[7]);
            if (turning != null) {
                if (front >= p.clearDistance) {
                    turning = null;
                } else {
                    return turning;
                }
            }
            if (front < p.turnDistance) {
                turning = right > left ? Move.RIGHT : Move.LEFT;
                return turning;
            }
            if (left < p.sideDistance && left <= right) {
                return Move.RIGHT;
            }
            if (right < p.sideDistance) {
                return Move.LEFT;
            }
            return Move.FORWARD;
        }

        /**
         * @param move    a move
         * @param forward the forward command, whose mean speed the turns use
         * @return the wheel speeds of the move
         */
        public static WheelCommand wheels(Move move, WheelCommand forward) {
            double v = (forward.left() + forward.right()) / 2.0;
            return switch (move) {
                case FORWARD -> forward;
                case LEFT -> new WheelCommand(-v, v);
                case RIGHT -> new WheelCommand(v, -v);
                case STOP -> WheelCommand.STOP;
            };
        }
    }
}

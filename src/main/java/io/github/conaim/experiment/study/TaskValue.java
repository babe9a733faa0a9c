package io.github.conaim.experiment.study;

import io.github.conaim.behavior.WheelCommand;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.sim.PioneerModel;

/**
 * The analytic task check: in the MDP a run's parameters define, is the thesis's task (explore
 * without crashing) the optimal behaviour? It compares, for a robot that drives forward towards a
 * wall and sees it in the sonars' nearest usable level, the discounted returns of four ways on:
 * <ul>
 *   <li><b>crash</b>: keep driving forward; the n-th step collides and earns the collision reward;</li>
 *   <li><b>avoid</b>: turn 90° with the fastest turning action of the set (m steps at the turn
 *       reward), then drive forward for ever (r_forward / (1 − γ));</li>
 *   <li><b>spin</b>: turn (or, for a rotation, stand rotated) for ever, r_turn / (1 − γ);</li>
 *   <li><b>still</b>: do nothing for ever, r_nothing / (1 − γ).</li>
 * </ul>
 * The task is optimal when avoid is worth strictly more than the other three.
 *
 * <p>Geometry (SPEC §3): the turn's angular speed is r·(ω_right − ω_left)/track for a fixed-wheel
 * turn and the P controller's saturated |ω| for a rotation (its wheels clamped at the wheels'
 * limit); m = ⌈(π/2) / (|ω|·cycle)⌉. A turn about a point off the axle sweeps the body's front
 * corners ahead of the front edge; that extra room is computed over the quarter turn. The robot
 * learns over sonar levels of width λ·range, so it can only start a manoeuvre at a level boundary:
 * the first boundary whose distance to the collision threshold (a sonar reading of 0.07 m) leaves
 * the room the turn needs. From there, n = ⌈that distance / forward step⌉ forward steps reach the
 * wall. The model ignores the controller's slow-down near its target and assumes a rotation turns
 * away from the wall (its direction is the winner's); it is an idealisation that says which way
 * the MDP pulls, not a simulation.
 *
 * @param forwardStep  metres driven per forward step
 * @param turnSteps    m, steps of the best turn to rotate 90°
 * @param crashSteps   n, forward steps from the decision point to the collision
 * @param crash        the return of driving on into the wall
 * @param avoid        the return of turning away and driving on
 * @param spin         the return of turning for ever
 * @param still        the return of doing nothing for ever
 */
public record TaskValue(double forwardStep, int turnSteps, int crashSteps, double crash, double avoid, double spin,
        double still) {

    /** @return whether avoiding is worth strictly more than crashing, spinning and standing still */
    public boolean taskIsOptimal() {
        return avoid > crash && avoid > spin && avoid > still;
    }

    /**
     * @param p       the run's parameters
     * @param actions the action set (it must hold MOVE_FORWARD and a turn or a rotation)
     * @return the four returns
     * @throws IllegalArgumentException if the set cannot move forward or turn
     */
    public static TaskValue of(ExperimentConfig p, ActionSet actions) {
        PioneerModel m = PioneerModel.P3DX;
        double dt = p.protocol().cyclePeriodMs() / 1000.0;
        if (!actions.contains(Action.MOVE_FORWARD)) {
            throw new IllegalArgumentException("the action set " + actions + " cannot move forward");
        }
        WheelCommand forward = p.wheels().forward();
        double vForward = m.wheelRadius() * (clamp(forward.left(), m) + clamp(forward.right(), m)) / 2.0;
        double step = vForward * dt;
        double bestOmega = 0;
        double bestRoom = 0;
        WheelCommand[] turns = {
            actions.contains(Action.TURN_LEFT) ? p.wheels().turnLeft() : null,
            actions.contains(Action.TURN_RIGHT) ? p.wheels().turnRight() : null,
        };
        for (WheelCommand w : turns) {
            if (w != null) {
                double l = clamp(w.left(), m);
                double r = clamp(w.right(), m);
                double omega = Math.abs(m.wheelRadius() * (r - l) / m.track());
                if (omega > bestOmega) {
                    bestOmega = omega;
                    bestRoom = room(m, l, r);
                }
            }
        }
        if (actions.contains(Action.ROTATE_TOWARDS_WINNER) || actions.contains(Action.ROTATE_AWAY_FROM_WINNER)) {
            double wheel = Math.min(m.maxWheelSpeed(), p.rotation().maxAngularSpeed() * (m.track() / 2.0) / m.wheelRadius());
            double omega = m.wheelRadius() * 2 * wheel / m.track();
            if (omega > bestOmega) {
                bestOmega = omega;
                bestRoom = room(m, -wheel, wheel);
            }
        }
        if (!(bestOmega > 0) || !(step > 0)) {
            throw new IllegalArgumentException("the action set " + actions + " cannot both drive forward and turn with"
                    + " these wheel speeds");
        }
        int turnSteps = (int) Math.ceil((Math.PI / 2) / (bestOmega * dt) - 1e-9);
        double level = p.learner().lambda() * m.sonarRange();
        double budget = level - m.collisionSonarRange();
        while (budget < bestRoom) {
            budget += level;
        }
        int crashSteps = Math.max(1, (int) Math.ceil(budget / step - 1e-9));
        double g = p.learner().gamma();
        double crash = geometric(p.rewards().forward(), g, crashSteps - 1)
                + Math.pow(g, crashSteps - 1) * p.rewards().collision();
        double avoid = geometric(p.rewards().turn(), g, turnSteps) + Math.pow(g, turnSteps) * forever(p.rewards().forward(), g);
        double spin = forever(p.rewards().turn(), g);
        double still = actions.contains(Action.DO_NOTHING) ? forever(p.rewards().doNothing(), g) : Double.NEGATIVE_INFINITY;
        return new TaskValue(step, turnSteps, crashSteps, crash, avoid, spin, still);
    }

    private static double clamp(double w, PioneerModel m) {
        return Math.max(-m.maxWheelSpeed(), Math.min(m.maxWheelSpeed(), w));
    }

    /** Σ_{i<k} γ^i r. */
    private static double geometric(double r, double g, int k) {
        double s = 0;
        double f = 1;
        for (int i = 0; i < k; i++) {
            s += f * r;
            f *= g;
        }
        return s;
    }

    private static double forever(double r, double g) {
        return g < 1 ? r / (1 - g) : r == 0 ? 0 : Math.copySign(Double.POSITIVE_INFINITY, r);
    }

    /**
     * How far ahead of the body's front edge its corners reach while it turns a quarter turn with
     * wheel speeds (l, r), in the frame of the start pose; infinite when (l, r) does not turn.
     */
    static double room(PioneerModel m, double l, double r) {
        double halfL = m.bodyLength() / 2;
        double halfW = m.bodyWidth() / 2;
        double v = m.wheelRadius() * (l + r) / 2;
        double w = m.wheelRadius() * (r - l) / m.track();
        if (Math.abs(w) < 1e-12) {
            return Double.POSITIVE_INFINITY;
        }
        double radius = v / w; // the centre of rotation lies at (0, radius) in the robot's frame
        double best = halfL;
        int n = 900;
        for (int k = 0; k <= n; k++) {
            double phi = Math.signum(w) * (Math.PI / 2) * k / n;
            double cx = radius * Math.sin(phi);
            for (double[] c : new double[][] {{halfL, halfW}, {halfL, -halfW}, {-halfL, halfW}, {-halfL, -halfW}}) {
                best = Math.max(best, cx + c[0] * Math.cos(phi) - c[1] * Math.sin(phi));
            }
        }
        return best - halfL;
    }
}

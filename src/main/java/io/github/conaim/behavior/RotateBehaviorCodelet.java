package io.github.conaim.behavior;

import io.github.conaim.robot.SonarHeadings;
import io.github.conaim.robot.codelets.GroundTruthCodelet;
import io.github.conaim.core.Memory;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.EpisodeListener;
import io.github.conaim.robot.Pose;
import java.util.Objects;
import java.util.OptionalInt;

/**
 * Rotate towards the attentional winner, or away from it (thesis §7.4, Fig. 7.4, Appendix A;
 * SPEC §6): the target heading is {@code yaw + sonarAngle(ξ)}, plus π to face away, where ξ is the
 * winner's index and sonarAngle its sonar's heading ({@link SonarHeadings}); a
 * {@link HeadingController} turns the robot in place until the heading error is within 0.0349066 rad.
 *
 * <p><b>Latching</b> (see {@link TargetLatch}, default {@link TargetLatch#ON_SELECTION}): the
 * target is fixed from the yaw and winner of the cycle in which the learner chooses this action,
 * and held while the learner keeps choosing it, so that the robot turns by the winner's angle and
 * stops there, as the thesis's controller does ("executed until the learner sends a new action").
 * The latch is dropped when the learner chooses another action and at each episode's start
 * (register this codelet with {@code LearnerCodelet.addEpisodeListener}, or call
 * {@link #resetLatch()}). While chosen with no winner yet, the wheels stop and the target is fixed
 * at the first winner.
 *
 * <p>When not chosen it writes (with evaluation 0) the command it would give if chosen now.
 *
 * <p>Inputs, besides the action: the winner, under the name whoever wires the codelet passes in
 * ({@link #setWinnerMemoryName}; the agent's wiring gives the attention pathway's), an Integer
 * index by default (see {@link #setWinnerReader(WinnerReader)}), and {@value GroundTruthCodelet#OUTPUT}, the robot's
 * {@link Pose}. A missing pose stops the wheels.
 */
public class RotateBehaviorCodelet extends BehaviorCodelet implements EpisodeListener {

    private final HeadingController controller;
    private final TargetLatch latch;
    private final double offset;
    private WinnerReader winnerReader = WinnerReader.INDEX;
    private double[] headings = SonarHeadings.radians();
    private String winnerName;
    private String poseName = GroundTruthCodelet.OUTPUT;
    private Memory winnerMemory;
    private Memory poseMemory;

    private boolean latched;
    private double target;
    private int latchedWinner = -1;

    /**
     * @param action     {@link Action#ROTATE_TOWARDS_WINNER} or {@link Action#ROTATE_AWAY_FROM_WINNER}
     * @param controller the P controller
     * @param latch      when the target heading is fixed
     */
    public RotateBehaviorCodelet(Action action, HeadingController controller, TargetLatch latch) {
        super(action);
        if (!action.needsWinner()) {
            throw new IllegalArgumentException("a rotate behaviour carries out a rotation, not " + action);
        }
        this.controller = Objects.requireNonNull(controller, "controller");
        this.latch = Objects.requireNonNull(latch, "latch");
        this.offset = action == Action.ROTATE_AWAY_FROM_WINNER ? Math.PI : 0.0;
    }

    /** @param reader reads the winner index from the winner memory's information */
    public synchronized void setWinnerReader(WinnerReader reader) {
        this.winnerReader = Objects.requireNonNull(reader, "reader");
    }

    /** @param radians the heading of each salience-map index in the robot frame (default: the sonars') */
    public synchronized void setHeadings(double[] radians) {
        if (radians.length == 0) {
            throw new IllegalArgumentException("at least one heading is needed");
        }
        for (double h : radians) {
            if (!Double.isFinite(h)) {
                throw new IllegalArgumentException("headings must be finite, got " + h);
            }
        }
        this.headings = radians.clone();
    }

    /** @param name the name of the winner input memory */
    public void setWinnerMemoryName(String name) {
        this.winnerName = Objects.requireNonNull(name, "name");
    }

    /** @param name the name of the ground-truth input memory */
    public void setGroundTruthMemoryName(String name) {
        this.poseName = Objects.requireNonNull(name, "name");
    }

    @Override
    protected void accessMoreMemoryObjects() {
        if (winnerName == null) {
            throw new IllegalStateException("codelet '" + getName() + "' reads the winner but was given no memory"
                    + " name for it: call setWinnerMemoryName");
        }
        winnerMemory = requireInput(winnerName);
        poseMemory = requireInput(poseName);
    }

    @Override
    protected synchronized WheelCommand command(boolean selected) {
        Pose pose = readPose();
        OptionalInt winner = readWinner();
        if (!selected) {
            latched = false;
            return pose == null || winner.isEmpty() ? WheelCommand.STOP
                    : controller.command(targetFor(pose.yaw(), winner.getAsInt()), pose.yaw());
        }
        if (pose == null) {
            return WheelCommand.STOP;
        }
        boolean refix = !latched || latch == TargetLatch.EVERY_CYCLE
                || (latch == TargetLatch.ON_SELECTION_OR_NEW_WINNER && winner.isPresent()
                        && winner.getAsInt() != latchedWinner);
        if (refix) {
            if (winner.isEmpty()) {
                latched = false;
                return WheelCommand.STOP;
            }
            target = targetFor(pose.yaw(), winner.getAsInt());
            latchedWinner = winner.getAsInt();
            latched = true;
        }
        return controller.command(target, pose.yaw());
    }

    private double targetFor(double yaw, int winner) {
        return HeadingController.wrap(yaw + headings[winner] + offset);
    }

    private Pose readPose() {
        Object info = poseMemory.getI();
        if (info == null) {
            return null;
        }
        if (!(info instanceof Pose)) {
            throw new IllegalStateException("codelet '" + getName() + "': memory '" + poseMemory.getName()
                    + "' holds a " + info.getClass().getName() + ", not a Pose");
        }
        return (Pose) info;
    }

    private OptionalInt readWinner() {
        OptionalInt w;
        try {
            w = winnerReader.winnerIndex(winnerMemory.getI());
        } catch (IllegalStateException e) {
            throw new IllegalStateException("codelet '" + getName() + "', memory '" + winnerMemory.getName() + "': "
                    + e.getMessage(), e);
        }
        if (w.isPresent() && w.getAsInt() >= headings.length) {
            throw new IllegalStateException("codelet '" + getName() + "': winner index " + w.getAsInt()
                    + " in memory '" + winnerMemory.getName() + "' is outside [0, " + headings.length + ")");
        }
        return w;
    }

    /** Drops the latched target: the next chosen cycle fixes a new one. */
    public synchronized void resetLatch() {
        latched = false;
        latchedWinner = -1;
    }

    @Override
    public void episodeStarted(int episode) {
        resetLatch();
    }

    /** @return whether a target heading is latched */
    public synchronized boolean isLatched() {
        return latched;
    }

    /** @return the latched target heading in (−π, π], rad; meaningful when {@link #isLatched()} */
    public synchronized double getTarget() {
        return target;
    }

    /** @return the latch policy */
    public TargetLatch getLatch() {
        return latch;
    }
}

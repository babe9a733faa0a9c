package io.github.conaim.behavior;

import io.github.conaim.attention.pioneer.AttentionPathway;
import io.github.conaim.robot.codelets.GroundTruthCodelet;
import io.github.conaim.robot.SonarHeadings;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.CodeletFailedException;
import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.Memory;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.ActionRewards;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.LearnerCodelet;
import io.github.conaim.learning.QLearning;
import io.github.conaim.robot.Motor;
import io.github.conaim.robot.Pose;
import java.util.List;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

/** The behaviours, the WheelsContainer and the wheels command codelet wired as in Fig. 7.3. */
class BehaviorCodeletsTest {

    private static final double W = 0.1655 / 0.0975; // wheel speed per rad/s of body rotation
    private static final double SAT = 2 * W;         // saturated wheel speed, 3.3949 rad/s

    /** A motor that remembers its speed. */
    static final class FakeMotor implements Motor {
        final String name;
        double speed = Double.NaN;

        FakeMotor(String name) {
            this.name = name;
        }

        @Override public void setSpeed(double s) {
            speed = s;
        }
        @Override public double getSpeed() {
            return speed;
        }
        @Override public String getName() {
            return name;
        }
    }

    private Mind mind;
    private MemoryObject action;
    private MemoryObject winner;
    private MemoryObject pose;
    private WheelsContainer wheels;
    private final FakeMotor left = new FakeMotor("left");
    private final FakeMotor right = new FakeMotor("right");
    private WheelsCommandCodelet motor;

    @BeforeEach
    void wire() {
        mind = Mind.stepped(100);
        action = mind.createMemoryObject(LearnerCodelet.ACTION_MEMORY);
        winner = mind.createMemoryObject(AttentionPathway.WINNER);
        pose = mind.createMemoryObject(GroundTruthCodelet.OUTPUT, new Pose(0, 0, 0));
        wheels = WheelsContainer.create(mind);
        motor = new WheelsCommandCodelet(left, right);
        motor.addInput(wheels);
        mind.insertCodelet(motor, CyclePhase.MOTOR);
    }

    private <T extends BehaviorCodelet> T add(T b) {
        b.addInput(action);
        if (b instanceof RotateBehaviorCodelet r) {
            r.setWinnerMemoryName(AttentionPathway.WINNER);
            b.addInput(winner);
            b.addInput(pose);
        }
        b.addOutput(wheels);
        mind.insertCodelet(b, CyclePhase.BEHAVIOR);
        return b;
    }

    private void addFixed() {
        add(new MoveForwardCodelet());
        add(new TurnLeftCodelet());
        add(new TurnRightCodelet());
        add(new DoNothingCodelet());
    }

    private void assertWheels(double l, double r) {
        assertEquals(l, left.getSpeed(), 1e-12, "left wheel");
        assertEquals(r, right.getSpeed(), 1e-12, "right wheel");
    }

    @Test
    void fixedBehavioursHaveTheSpecSpeeds() {
        addFixed();
        Object[][] cases = {
            {Action.MOVE_FORWARD, 4.0, 4.0},
            {Action.TURN_LEFT, 0.0, 2.0},
            {Action.TURN_RIGHT, 2.0, 0.0},
            {Action.DO_NOTHING, 0.0, 0.0},
        };
        for (Object[] k : cases) {
            action.setI(k[0]);
            mind.step();
            assertWheels((Double) k[1], (Double) k[2]);
        }
    }

    /** Every behaviour writes every cycle; only the chosen one has evaluation 1. */
    @Test
    void everyBehaviourWritesItsSlotWithEvaluationOneOnlyWhenChosen() {
        addFixed();
        action.setI(Action.TURN_RIGHT);
        mind.step();
        assertEquals(4, wheels.size());
        for (Memory m : wheels.getAllMemories()) {
            double expected = m.getName().equals("TURN_RIGHT") ? 1.0 : 0.0;
            assertEquals(expected, m.getEvaluation(), m.getName());
        }
        assertEquals(new WheelCommand(4, 4), wheels.getI("MOVE_FORWARD"));
        assertEquals(new WheelCommand(0, 2), wheels.getI("TURN_LEFT"));
        assertEquals(4, wheels.size(), "slots are reused, not appended");
        mind.step();
        assertEquals(4, wheels.size());
    }

    @Test
    void noChosenBehaviourStopsTheWheels() {
        addFixed();
        mind.step(); // the action memory is still empty: every evaluation 0
        assertWheels(0, 0);
        assertSame(WheelCommand.STOP, motor.getLastCommand());
        action.setI(Action.ROTATE_AWAY_FROM_WINNER); // nobody carries it out
        mind.step();
        assertWheels(0, 0);
    }

    @Test
    void theMotorMemoryReceivesTheAppliedCommand() {
        addFixed();
        MemoryObject motorMemory = mind.createMemoryObject(WheelsCommandCodelet.MOTOR_MEMORY);
        motor.addOutput(motorMemory);
        action.setI(Action.MOVE_FORWARD);
        mind.step();
        assertEquals(new WheelCommand(4, 4), motorMemory.getI());
    }

    /** The learner's choice reaches the motors through the container (Fig. 7.3). */
    @Test
    void theContainerPicksTheLearnersAction() {
        MemoryObject state = mind.createMemoryObject(LearnerCodelet.STATE_MEMORY, 0);
        QLearning q = new QLearning(2, 4, 1);
        q.setEpsilon(0.0);
        q.setQ(1.0, 0, ActionSet.NON_ATTENTIVE.indexOf(Action.TURN_LEFT));
        q.setQ(1.0, 1, ActionSet.NON_ATTENTIVE.indexOf(Action.TURN_RIGHT));
        LearnerCodelet learner = new LearnerCodelet(q, ActionSet.NON_ATTENTIVE, ActionRewards.thesis());
        learner.setLearning(false);
        learner.addInput(state);
        learner.addOutput(action);
        mind.insertCodelet(learner, CyclePhase.LEARNING);
        addFixed();
        mind.step();
        assertEquals(Action.TURN_LEFT, action.getI());
        assertWheels(0, 2);
        state.setI(1);
        mind.step();
        assertWheels(2, 0);
    }

    // ---------------------------------------------------------------- rotate

    /** Winner 0 is the +90° sonar: towards → e = +π/2, saturated counter-clockwise. */
    @Test
    void rotateTowardsTheWinnerTurnsToItsSonarHeading() {
        RotateBehaviorCodelet r = add(new RotateTowardsWinnerCodelet());
        action.setI(Action.ROTATE_TOWARDS_WINNER);
        winner.setI(0);
        mind.step();
        assertWheels(-SAT, SAT);
        assertEquals(Math.PI / 2, r.getTarget(), 1e-12);
        // winner 3 (+10°) from yaw 1: target 1 + 0.174533, e = 0.174533 → ω = 1.396263 unsaturated
        r.resetLatch();
        pose.setI(new Pose(0, 0, 1.0));
        winner.setI(3);
        mind.step();
        double omega = 8 * Math.toRadians(10);
        assertWheels(-omega * W, omega * W);
    }

    /** Away: target = yaw + sonarAngle + π; winner 0 (+90°) → e = −π/2, clockwise; winner 7 (−90°) → +π/2. */
    @Test
    void rotateAwayFacesTheOppositeWay() {
        RotateBehaviorCodelet r = add(new RotateAwayFromWinnerCodelet());
        action.setI(Action.ROTATE_AWAY_FROM_WINNER);
        winner.setI(0);
        mind.step();
        assertWheels(SAT, -SAT);
        assertEquals(-Math.PI / 2, r.getTarget(), 1e-12);
        r.resetLatch();
        winner.setI(7);
        mind.step();
        assertWheels(-SAT, SAT);
        // winner 3 (+10°): target 190° ≡ −170°, e = −170°: clockwise, saturated
        r.resetLatch();
        winner.setI(3);
        mind.step();
        assertWheels(SAT, -SAT);
        assertEquals(Math.toRadians(-170), r.getTarget(), 1e-12);
    }

    /** The target is fixed when chosen; the robot turns to it and stops there though the winner stays. */
    @Test
    void latchedTargetIsHeldUntilReachedAndThenTheWheelsStop() {
        RotateBehaviorCodelet r = add(new RotateTowardsWinnerCodelet());
        action.setI(Action.ROTATE_TOWARDS_WINNER);
        winner.setI(0);
        mind.step();
        assertTrue(r.isLatched());
        pose.setI(new Pose(0, 0, 1.0)); // part way: e = π/2 − 1 = 0.5708 → still saturated
        mind.step();
        assertWheels(-SAT, SAT);
        pose.setI(new Pose(0, 0, Math.PI / 2 - 0.1)); // e = 0.1 → ω = 0.8
        mind.step();
        assertWheels(-0.8 * W, 0.8 * W);
        pose.setI(new Pose(0, 0, Math.PI / 2 - 0.01)); // within 0.0349066
        mind.step();
        assertWheels(0, 0);
        winner.setI(7); // a new winner does not move the target under ON_SELECTION
        mind.step();
        assertWheels(0, 0);
        assertEquals(Math.PI / 2, r.getTarget(), 1e-12);
    }

    /** yaw 3.0, winner +10°: target 3.174533 wraps to −3.108652; crossing ±π the error stays small. */
    @Test
    void latchedTargetAcrossPlusMinusPi() {
        RotateBehaviorCodelet r = add(new RotateTowardsWinnerCodelet());
        action.setI(Action.ROTATE_TOWARDS_WINNER);
        winner.setI(3);
        pose.setI(new Pose(0, 0, 3.0));
        mind.step();
        double target = 3.0 + Math.toRadians(10) - 2 * Math.PI;
        assertEquals(target, r.getTarget(), 1e-12);
        pose.setI(new Pose(0, 0, 3.1)); // e = 0.074533 → ω = 0.596266
        mind.step();
        double e = Math.toRadians(10) - 0.1;
        assertWheels(-8 * e * W, 8 * e * W);
        pose.setI(new Pose(0, 0, -3.13)); // past ±π: e = 0.021348, within the tolerance
        mind.step();
        assertWheels(0, 0);
    }

    @Test
    void choosingAnotherActionDropsTheLatch() {
        add(new DoNothingCodelet());
        RotateBehaviorCodelet r = add(new RotateTowardsWinnerCodelet());
        action.setI(Action.ROTATE_TOWARDS_WINNER);
        winner.setI(0);
        mind.step();
        action.setI(Action.DO_NOTHING);
        pose.setI(new Pose(0, 0, 1.0));
        mind.step();
        assertWheels(0, 0);
        assertFalse(r.isLatched());
        // its slot still holds what it would do now, with evaluation 0
        assertEquals(new WheelCommand(-SAT, SAT), wheels.getI(Action.ROTATE_TOWARDS_WINNER.name()));
        assertEquals(0.0, wheels.getEvaluation(wheels.size() - 1));
        action.setI(Action.ROTATE_TOWARDS_WINNER);
        mind.step(); // fixed anew from yaw 1: target 1 + π/2
        assertEquals(1.0 + Math.PI / 2, r.getTarget(), 1e-12);
    }

    @Test
    void anEpisodeStartDropsTheLatch() {
        RotateBehaviorCodelet r = add(new RotateTowardsWinnerCodelet());
        action.setI(Action.ROTATE_TOWARDS_WINNER);
        winner.setI(0);
        mind.step();
        r.episodeStarted(1); // as told by LearnerCodelet.addEpisodeListener
        pose.setI(new Pose(0, 0, -2.0));
        mind.step();
        assertEquals(-2.0 + Math.PI / 2, r.getTarget(), 1e-12);
    }

    @Test
    void otherLatchPolicies() {
        RotateBehaviorCodelet every = add(new RotateTowardsWinnerCodelet(new HeadingController(), TargetLatch.EVERY_CYCLE));
        action.setI(Action.ROTATE_TOWARDS_WINNER);
        winner.setI(0);
        mind.step();
        pose.setI(new Pose(0, 0, Math.PI / 2 - 0.01));
        mind.step(); // recomputed from the new yaw: e = π/2 again
        assertWheels(-SAT, SAT);
        assertEquals(Math.PI - 0.01, every.getTarget(), 1e-12);

        Mind m = Mind.stepped(100);
        mind = m;
        action = m.createMemoryObject(LearnerCodelet.ACTION_MEMORY, Action.ROTATE_TOWARDS_WINNER);
        winner = m.createMemoryObject(AttentionPathway.WINNER, 0);
        pose = m.createMemoryObject(GroundTruthCodelet.OUTPUT, new Pose(0, 0, 0));
        wheels = WheelsContainer.create(m);
        RotateBehaviorCodelet onWinner = add(new RotateTowardsWinnerCodelet(new HeadingController(),
                TargetLatch.ON_SELECTION_OR_NEW_WINNER));
        m.step();
        pose.setI(new Pose(0, 0, 0.5));
        m.step();
        assertEquals(Math.PI / 2, onWinner.getTarget(), 1e-12); // same winner: held
        winner.setI(7);
        m.step(); // new winner: fixed anew from yaw 0.5
        assertEquals(0.5 - Math.PI / 2, onWinner.getTarget(), 1e-12);
    }

    @Test
    void noWinnerOrNoPoseStopsAndTheFirstWinnerFixesTheTarget() {
        RotateBehaviorCodelet r = add(new RotateTowardsWinnerCodelet());
        action.setI(Action.ROTATE_TOWARDS_WINNER);
        mind.step(); // winner memory empty
        assertWheels(0, 0);
        assertFalse(r.isLatched());
        winner.setI(-1); // a "no winner" sentinel
        mind.step();
        assertWheels(0, 0);
        winner.setI(0);
        mind.step();
        assertWheels(-SAT, SAT);
        pose.setI(null);
        mind.step();
        assertWheels(0, 0);
    }

    @Test
    void aReaderAdaptsTheAttentionWinnerType() {
        record Winner(int index, long time) { }
        RotateBehaviorCodelet r = add(new RotateTowardsWinnerCodelet());
        r.setWinnerReader(info -> info == null ? java.util.OptionalInt.empty()
                : java.util.OptionalInt.of(((Winner) info).index()));
        action.setI(Action.ROTATE_TOWARDS_WINNER);
        winner.setI(new Winner(7, 1200));
        mind.step();
        assertWheels(SAT, -SAT);
    }

    @Test
    void badWinnerValuesAreNamed() {
        add(new RotateTowardsWinnerCodelet());
        action.setI(Action.ROTATE_TOWARDS_WINNER);
        winner.setI(8);
        CodeletFailedException e = assertThrows(CodeletFailedException.class, mind::step);
        assertTrue(e.getCause().getMessage().contains("winner index 8"), e.getCause().getMessage());
        winner.setI("left");
        e = assertThrows(CodeletFailedException.class, mind::step);
        assertTrue(e.getCause().getMessage().contains("'WINNER'"), e.getCause().getMessage());
        assertThrows(IllegalArgumentException.class,
                () -> new RotateBehaviorCodelet(Action.TURN_LEFT, new HeadingController(), TargetLatch.ON_SELECTION));
    }

    @Test
    void sonarHeadingsAreThoseOfSpecSection3() {
        assertEquals(List.of(90.0, 50.0, 30.0, 10.0, -10.0, -30.0, -50.0, -90.0),
                java.util.Arrays.stream(SonarHeadings.degrees()).boxed().toList());
        assertEquals(Math.PI / 2, SonarHeadings.radians(0), 1e-15);
        assertThrows(IndexOutOfBoundsException.class, () -> SonarHeadings.radians(8));
    }

    @Test
    void missingWheelsContainerIsNamed() {
        Mind m = Mind.stepped(100);
        MoveForwardCodelet f = new MoveForwardCodelet();
        f.addInput(m.createMemoryObject(LearnerCodelet.ACTION_MEMORY));
        f.addOutput(m.createMemoryObject(WheelsContainer.NAME)); // an object, not a container
        m.insertCodelet(f, CyclePhase.BEHAVIOR);
        CodeletFailedException e = assertThrows(CodeletFailedException.class, m::step);
        assertTrue(e.getCause().getMessage().contains("memory named 'WheelsContainer' (a MemoryContainer)"), e.getCause().getMessage());
    }
}

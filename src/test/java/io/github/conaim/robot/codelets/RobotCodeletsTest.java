package io.github.conaim.robot.codelets;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.CodeletFailedException;
import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import io.github.conaim.robot.Pose;
import io.github.conaim.sim.SimOutsideCommunication;
import io.github.conaim.sim.scene.SceneLoader;
import org.junit.jupiter.api.Test;

/** Get Sonar, Get Laser, Ground Truth and Motor codelets between a stepped mind and the world. */
class RobotCodeletsTest {

    @Test
    void sensorCodeletsCopyReadingsAndTheMotorCodeletDrivesTheWheels() {
        SimOutsideCommunication body = SimOutsideCommunication.of(new SceneLoader().loadStandard("static"));
        body.reset(new Pose(0, 0, 0), 1);
        Mind mind = Mind.stepped(100);
        MemoryObject sonar = mind.createMemoryObject(GetSonarCodelet.OUTPUT);
        MemoryObject laser = mind.createMemoryObject(GetLaserCodelet.OUTPUT);
        MemoryObject pose = mind.createMemoryObject(GroundTruthCodelet.OUTPUT);
        MemoryObject wheels = mind.createMemoryObject(MotorCodelet.INPUT, new double[] {3, 3});
        GetSonarCodelet gs = new GetSonarCodelet(body);
        gs.addOutput(sonar);
        GetLaserCodelet gl = new GetLaserCodelet(body);
        gl.addOutput(laser);
        GroundTruthCodelet gt = new GroundTruthCodelet(body);
        gt.addOutput(pose);
        MotorCodelet motor = new MotorCodelet(body);
        motor.addInput(wheels);
        mind.insertCodelet(motor, CyclePhase.MOTOR);
        mind.insertCodelet(gs, CyclePhase.SENSING);
        mind.insertCodelet(gl, CyclePhase.SENSING);
        mind.insertCodelet(gt, CyclePhase.SENSING);

        mind.step();
        assertArrayEquals(body.getSonar().getData(), (double[]) sonar.getI());
        assertArrayEquals(body.getLaser().getData(), (double[]) laser.getI());
        assertEquals(new Pose(0, 0, 0), pose.getI());
        assertEquals(0L, sonar.getTimestamp(), "stamped with the mind's simulated clock");
        assertEquals(3.0, body.getLeftWheel().getSpeed());
        assertEquals(3.0, body.getRightWheel().getSpeed());

        body.step();
        wheels.setI(new double[] {-20, 1});
        mind.step();
        assertEquals(0.0975 * 3 * 0.1, ((Pose) pose.getI()).x(), 1e-9, "the pose after one cycle at 3 rad/s");
        assertEquals(100L, pose.getTimestamp());
        assertEquals(-12.0, body.getLeftWheel().getSpeed(), "motors clamp");
        assertEquals(1.0, body.getRightWheel().getSpeed());

        wheels.setI(null);
        mind.step();
        assertEquals(-12.0, body.getLeftWheel().getSpeed(), "no command: the wheels keep the last one");
    }

    @Test
    void missingOrWrongMemoriesFailWithTheCodeletsName() {
        SimOutsideCommunication body = SimOutsideCommunication.of(new SceneLoader().loadStandard("static"));
        Mind mind = Mind.stepped(100);
        mind.insertCodelet(new GetSonarCodelet(body), CyclePhase.SENSING);
        CodeletFailedException e = assertThrows(CodeletFailedException.class, mind::step);
        assertTrue(e.getMessage().contains("GetSonarCodelet"), e.getMessage());

        Mind m2 = Mind.stepped(100);
        MotorCodelet motor = new MotorCodelet(body);
        motor.addInput(m2.createMemoryObject(MotorCodelet.INPUT, "fast"));
        m2.insertCodelet(motor, CyclePhase.MOTOR);
        CodeletFailedException e2 = assertThrows(CodeletFailedException.class, m2::step);
        assertTrue(e2.getMessage().contains("MotorCodelet"), e2.getMessage());
    }
}

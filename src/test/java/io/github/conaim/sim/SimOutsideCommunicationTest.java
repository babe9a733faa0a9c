package io.github.conaim.sim;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.robot.Pose;
import io.github.conaim.sim.scene.SceneLoader;
import org.junit.jupiter.api.Test;

/** The world seen through the mind's door (thesis §6.5). */
class SimOutsideCommunicationTest {

    @Test
    void sensorsMotorsAndTime() {
        SimOutsideCommunication body = SimOutsideCommunication.of(new SceneLoader().loadStandard("static"));
        SimOutsideCommunication door = body;
        door.reset(new Pose(0, 0, 0), 9);
        assertEquals("sonar", door.getSonar().getName());
        assertEquals("laser", door.getLaser().getName());
        assertEquals("groundTruth", door.getGroundTruth().getName());
        assertEquals("leftWheel", door.getLeftWheel().getName());
        assertEquals(1.0, door.getSonarRange());
        assertEquals(10.0, door.getLaserRange());
        assertEquals(8, door.getSonar().getData().length);
        assertEquals(180, door.getLaser().getData().length);
        assertEquals(new Pose(0, 0, 0), door.getGroundTruth().getData());

        double[] first = door.getLaser().getData();
        first[0] = -1;
        assertArrayEquals(door.getLaser().getData(), door.getLaser().getData(), "reads within a cycle agree");
        assertTrue(door.getLaser().getData()[0] > 0, "callers get copies");

        door.getLeftWheel().setSpeed(15);
        door.getRightWheel().setSpeed(-20);
        assertEquals(12.0, door.getLeftWheel().getSpeed());
        assertEquals(-12.0, door.getRightWheel().getSpeed());
        door.getLeftWheel().setSpeed(1);
        door.getRightWheel().setSpeed(1);
        assertTrue(door.step());
        assertEquals(100, door.getTimeMs());
        assertEquals(0.0975 * 1 * 0.1, door.getGroundTruth().getData().x(), 1e-9);
        assertFalse(door.isCollided());

        door.reset(new Pose(0.5, 0.5, 1), 9);
        assertEquals(0, door.getTimeMs());
        assertEquals(0.0, door.getLeftWheel().getSpeed(), "a reset stops the wheels");
    }

    @Test
    void aFixedRobotIgnoresWheelCommands() {
        SimOutsideCommunication body = SimOutsideCommunication.of(new SceneLoader().loadStandard("validation"));
        Pose start = body.getGroundTruth().getData();
        assertEquals(new Pose(0, 0, Math.PI / 2), start);
        body.getLeftWheel().setSpeed(5);
        body.getRightWheel().setSpeed(-5);
        for (int i = 0; i < 20; i++) {
            body.step();
        }
        assertEquals(start, body.getGroundTruth().getData());
    }
}

package io.github.conaim.coppelia;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.robot.Pose;
import io.github.conaim.sim.PioneerWorld;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneLoader;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;

/** The CoppeliaSim body through the fake CoppeliaSim. */
class CoppeliaSimBodyTest {

    static final Scene STATIC = new SceneLoader().loadStandard("static");

    static CoppeliaSettings settings(FakeCoppeliaSim fake) {
        return CoppeliaSettings.DEFAULT.withEndpoint(fake.endpoint()).withTimeouts(RemoteApiTest.FAST);
    }

    @Test
    void buildsTheJsonSceneAndInstallsTheShippedScript() {
        try (FakeCoppeliaSim fake = new FakeCoppeliaSim();
                CoppeliaSimBody body = CoppeliaSimBody.open(STATIC, settings(fake))) {
            assertEquals("4.6.0", body.coppeliaVersion());
            // 4 walls and the boxes as cuboids, the cylinders, the wedge as a prism mesh
            assertEquals(4 + 3, fake.count("cuboid"));
            assertEquals(3, fake.count("cylinder"));
            assertEquals(1, fake.count("mesh"));
            assertEquals(1, fake.count("robot"));
            Map<String, Object> create = fake.requests("sim.createScript").get(0);
            assertEquals(CoppeliaSimBody.scriptText(), ((List<?>) create.get("args")).get(1));
            assertTrue(CoppeliaSimBody.scriptText().contains("function conaim_sense()"));
            // the time step is one cycle (100 ms) over one step per cycle, set while stopped
            assertEquals(List.of(1, 0.1), fake.requests("sim.setFloatParam").get(0).get("args"));
        }
    }

    @Test
    void buildingTwiceReplacesThePreviousBuild() {
        try (FakeCoppeliaSim fake = new FakeCoppeliaSim()) {
            CoppeliaSimBody.open(STATIC, settings(fake)).close();
            CoppeliaSimBody.open(STATIC, settings(fake)).close();
            assertEquals(7, fake.count("cuboid"));
            assertEquals(1, fake.count("robot"));
            assertEquals(1, fake.count("script"));
        }
    }

    @Test
    void readsEveryReadingAfterAResetAtThePose() {
        try (FakeCoppeliaSim fake = new FakeCoppeliaSim();
                CoppeliaSimBody body = CoppeliaSimBody.open(STATIC, settings(fake))) {
                        body.reset(new Pose(0, 0, 0), 1);
            assertEquals(8, body.getSonar().getData().length);
            assertEquals(180, body.getLaser().getData().length);
            assertArrayEquals(new double[] {0, 0, 0}, body.getGroundTruth().getData().toArray(), 1e-12);
            double[] sonar = body.getSonar().getData();
            for (double v : sonar) {
                assertEquals(1.0, v, 1e-12, "nothing within 1 m of the centre");
            }
            double[] laser = body.getLaser().getData();
            // ray 89 points at +0.5°: the orange cylinder (centre 2.3, 0.1, radius 0.15)
            double th = Math.toRadians(0.5);
            double along = 2.3 * Math.cos(th) + 0.1 * Math.sin(th);
            double off = -2.3 * Math.sin(th) + 0.1 * Math.cos(th);
            assertEquals(along - Math.sqrt(0.15 * 0.15 - off * off), laser[89], 1e-9);
            // ray 0 points at +89.5°: the wall y = 3, whose inner face is half its thickness nearer
            assertEquals((3 - CoppeliaSceneBuilder.WALL_THICKNESS / 2) / Math.sin(Math.toRadians(89.5)), laser[0], 1e-9);
            assertFalse(body.isCollided());
            assertEquals(0, body.getTimeMs());
        }
    }

    @Test
    void stepsMoveTheRobotAsItsWheelsSayAndTheCycleCostsAtMostThreeRoundTrips() {
        try (FakeCoppeliaSim fake = new FakeCoppeliaSim();
                CoppeliaSimBody body = CoppeliaSimBody.open(STATIC, settings(fake))) {
            body.reset(new Pose(0, 0, 0), 1);
            body.getLeftWheel().setSpeed(2.0);
            body.getRightWheel().setSpeed(2.0);
            long before = body.remoteApi().roundTrips();
            int cycles = 10;
            for (int i = 0; i < cycles; i++) {
                assertTrue(body.step());
            }
            long trips = body.remoteApi().roundTrips() - before;
            // the drive once (the speeds do not change after it), then a step and a reading each cycle
            assertEquals(1 + 2 * cycles, trips);
            assertTrue(trips / (double) cycles <= 3);
            // 10 cycles of 0.1 s at 2 rad/s × 0.0975 m = 0.195 m/s
            assertEquals(10 * 0.1 * 2.0 * 0.0975, body.getGroundTruth().getData().x(), 1e-9);
            assertEquals(1000, body.getTimeMs());
            assertEquals(1.0, body.simulationTime(), 1e-9);
            // changing the wheels every cycle: drive, step, sense
            before = body.remoteApi().roundTrips();
            for (int i = 0; i < cycles; i++) {
                body.getLeftWheel().setSpeed(i % 2 == 0 ? 1 : -1);
                body.step();
            }
            assertEquals(3 * cycles, body.remoteApi().roundTrips() - before);
        }
    }

    @Test
    void stepsPerCycleAreWholeSimulationSteps() {
        try (FakeCoppeliaSim fake = new FakeCoppeliaSim();
                CoppeliaSimBody body = CoppeliaSimBody.open(STATIC, settings(fake).withStepsPerCycle(4))) {
            assertEquals(List.of(1, 0.025), fake.requests("sim.setFloatParam").get(0).get("args"));
            body.reset(new Pose(0, 0, 0), 1);
            body.step();
            body.step();
            assertEquals(8, fake.steps());
            assertEquals(0.2, body.simulationTime(), 1e-9);
        }
    }

    @Test
    void aSonarReadingBelowTheThresholdIsACollision() {
        try (FakeCoppeliaSim fake = new FakeCoppeliaSim();
                CoppeliaSimBody body = CoppeliaSimBody.open(STATIC, settings(fake))) {
            body.reset(new Pose(2.3, 2.5, Math.PI / 2), 1); // 0.475 m from the wall y = 3 - 0.025
            assertFalse(body.isCollided());
            body.getLeftWheel().setSpeed(5);
            body.getRightWheel().setSpeed(5);
            int n = 0;
            while (!body.isCollided() && n < 100) {
                body.step();
                n++;
            }
            assertTrue(body.isCollided(), "drove into the wall");
            double front = body.getSonar().getData()[3];
            assertTrue(front < io.github.conaim.sim.PioneerModel.P3DX.collisionSonarRange(), "front sonar " + front);
            body.reset(new Pose(0, 0, 0), 2);
            assertFalse(body.isCollided(), "a reset clears it");
        }
    }

    @Test
    void randomStartsAreTheOnesOurOwnWorldDraws() {
        try (FakeCoppeliaSim fake = new FakeCoppeliaSim();
                CoppeliaSimBody body = CoppeliaSimBody.open(STATIC, settings(fake))) {
            Pose ours = new PioneerWorld(STATIC).resetRandom(42);
            Pose there = body.resetRandom(42);
            assertArrayEquals(ours.toArray(), there.toArray(), 1e-12);
            assertArrayEquals(ours.toArray(), fake.robotPose(), 1e-12);
            assertEquals(1, fake.steppingLevel());
            body.resetRandom(43);
            assertEquals(1, fake.steppingLevel(), "stopping clears the level, each episode sets it once");
            assertEquals(2, fake.requests("sim.startSimulation").size());
            assertEquals(1, fake.requests("sim.stopSimulation").size(), "the second reset stops the first episode");
        }
    }

    @Test
    void aWrongRobotNameSaysWhichAndHowToNameIt() {
        try (FakeCoppeliaSim fake = new FakeCoppeliaSim()) {
            fake.robotAlias = "Pioneer";
            // the built scene aliases the model as the settings say: a user's scene with another name
            CoppeliaException e = assertThrows(CoppeliaException.class, () -> CoppeliaSimBody.open(STATIC,
                    settings(fake).withUserScene("/home/me/thesis.ttt")));
            assertEquals("the CoppeliaSim scene has no robot /PioneerP3DX (sim.getObject: object does not exist (in"
                    + " function 'sim.getObject')); name the Pioneer model's path with --coppelia-robot", e.getMessage());
            try (CoppeliaSimBody body = CoppeliaSimBody.open(STATIC, settings(fake).withUserScene("/home/me/thesis.ttt")
                    .withRobot("/Pioneer"))) {
                assertEquals(List.of("/home/me/thesis.ttt"), fake.requests("sim.loadScene").get(1).get("args"));
                body.reset(new Pose(0, 0, 0), 1);
                assertEquals(8, body.getSonar().getData().length);
            }
        }
    }

    @Test
    void anOldCoppeliaSimIsRefused() {
        try (FakeCoppeliaSim fake = new FakeCoppeliaSim()) {
            fake.version = 40501;
            CoppeliaException e = assertThrows(CoppeliaException.class, () -> CoppeliaSimBody.open(STATIC, settings(fake)));
            assertEquals("CoppeliaSim 4.5.1 at " + fake.endpoint() + " is older than 4.6.0, the first to speak the"
                    + " remote API's protocol 2", e.getMessage());
        }
    }

    @Test
    void stepsBeforeAResetAreRefused() {
        try (FakeCoppeliaSim fake = new FakeCoppeliaSim();
                CoppeliaSimBody body = CoppeliaSimBody.open(STATIC, settings(fake))) {
            assertThrows(IllegalStateException.class, body::step);
        }
    }
}

package io.github.conaim.coppelia;

import java.util.Objects;
import java.util.Optional;

/**
 * How the CoppeliaSim body connects and what it runs.
 *
 * @param endpoint      the remote API's endpoint, {@code tcp://HOST:PORT}
 * @param robot         the robot model's object path in the scene, e.g. {@code /PioneerP3DX}
 * @param stepsPerCycle simulation steps per mind cycle: the simulation's time step is the cycle
 *                      period divided by it
 * @param timeouts      how long replies are awaited
 * @param userScene     a {@code .ttt} scene file on CoppeliaSim's machine to load instead of building
 *                      the JSON scene; empty to build it
 * @param modelFile     the Pioneer model file on CoppeliaSim's machine, used when building the scene;
 *                      empty for the bundled {@value #BUNDLED_MODEL} under CoppeliaSim's resources folder
 */
public record CoppeliaSettings(String endpoint, String robot, int stepsPerCycle, RemoteApi.Timeouts timeouts,
        Optional<String> userScene, Optional<String> modelFile) {

    /** The Pioneer P3-DX model bundled with CoppeliaSim, relative to its resources folder. */
    public static final String BUNDLED_MODEL = "models/robots/mobile/pioneer p3dx.ttm";
    /** The bundled model's alias. */
    public static final String DEFAULT_ROBOT = "/PioneerP3DX";
    /** The default endpoint, one step per cycle, the bundled model, the JSON scene. */
    public static final CoppeliaSettings DEFAULT = new CoppeliaSettings(RemoteApi.DEFAULT_ENDPOINT, DEFAULT_ROBOT, 1,
            RemoteApi.Timeouts.DEFAULT, Optional.empty(), Optional.empty());

    /** @throws IllegalArgumentException naming the field and value */
    public CoppeliaSettings {
        RemoteApi.requireEndpoint(endpoint);
        Objects.requireNonNull(robot, "robot");
        if (!robot.matches("/[^/\\s][^\\s]*")) {
            throw new IllegalArgumentException("a robot is an object path such as " + DEFAULT_ROBOT + ", got '" + robot + "'");
        }
        if (stepsPerCycle < 1 || stepsPerCycle > 1000) {
            throw new IllegalArgumentException("steps per cycle must be in 1..1000, got " + stepsPerCycle);
        }
        Objects.requireNonNull(timeouts, "timeouts");
        Objects.requireNonNull(userScene, "userScene");
        Objects.requireNonNull(modelFile, "modelFile");
    }

    /** @return these settings with another endpoint */
    public CoppeliaSettings withEndpoint(String e) {
        return new CoppeliaSettings(e, robot, stepsPerCycle, timeouts, userScene, modelFile);
    }

    /** @return these settings with another robot path */
    public CoppeliaSettings withRobot(String r) {
        return new CoppeliaSettings(endpoint, r, stepsPerCycle, timeouts, userScene, modelFile);
    }

    /** @return these settings with another number of steps per cycle */
    public CoppeliaSettings withStepsPerCycle(int n) {
        return new CoppeliaSettings(endpoint, robot, n, timeouts, userScene, modelFile);
    }

    /** @return these settings with other timeouts */
    public CoppeliaSettings withTimeouts(RemoteApi.Timeouts t) {
        return new CoppeliaSettings(endpoint, robot, stepsPerCycle, t, userScene, modelFile);
    }

    /** @return these settings loading a user's {@code .ttt} scene (null: build the JSON scene) */
    public CoppeliaSettings withUserScene(String file) {
        return new CoppeliaSettings(endpoint, robot, stepsPerCycle, timeouts, Optional.ofNullable(file), modelFile);
    }

    /** @return these settings with another model file (null: the bundled one) */
    public CoppeliaSettings withModelFile(String file) {
        return new CoppeliaSettings(endpoint, robot, stepsPerCycle, timeouts, userScene, Optional.ofNullable(file));
    }
}

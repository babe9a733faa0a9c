package io.github.conaim.app.cli;

import io.github.conaim.coppelia.CoppeliaException;
import io.github.conaim.coppelia.CoppeliaSettings;
import io.github.conaim.coppelia.CoppeliaSimBody;
import io.github.conaim.coppelia.RemoteApi;
import io.github.conaim.experiment.study.Reproduction;
import io.github.conaim.sim.scene.Scene;
import java.time.Duration;
import picocli.CommandLine.Option;

/**
 * Which body a command drives: our own dyn4j world (the default) or the Pioneer in CoppeliaSim
 * ({@code --body coppelia}, see docs/coppeliasim.md), with the CoppeliaSim options.
 */
final class BodyOptions {

    /** The body names {@code --body} takes. */
    static final String WORLD = "world";
    static final String COPPELIA = "coppelia";

    @Option(names = "--body", paramLabel = "BODY", defaultValue = WORLD,
            description = "The robot's body: world (our own dyn4j world, the default) or coppelia (the Pioneer P3-DX"
                    + " in CoppeliaSim 4.6+ over its ZMQ remote API; see docs/coppeliasim.md). A CoppeliaSim run"
                    + " records its body: its scene is named SCENE@coppelia.")
    String body;

    @Option(names = "--coppelia", paramLabel = "tcp://HOST:PORT",
            description = "CoppeliaSim's ZMQ remote API (default " + RemoteApi.DEFAULT_ENDPOINT + "); with --body coppelia.")
    String endpoint;

    @Option(names = "--coppelia-scene", paramLabel = "FILE",
            description = "Load this .ttt scene file (a path on CoppeliaSim's machine) instead of building the experiment's"
                    + " scene from remote calls; with --body coppelia.")
    String scene;

    @Option(names = "--coppelia-robot", paramLabel = "PATH",
            description = "The Pioneer model's object path in the scene (default " + CoppeliaSettings.DEFAULT_ROBOT
                    + "); with --body coppelia.")
    String robot;

    @Option(names = "--coppelia-steps", paramLabel = "N",
            description = "Simulation steps per mind cycle (default 1: the time step is the cycle period); with --body"
                    + " coppelia.")
    Integer steps;

    @Option(names = "--coppelia-timeout", paramLabel = "S",
            description = "How long a remote call may take before the connection counts as lost (default 30;"
                    + " connecting waits 3 s, or this when shorter); with --body coppelia.")
    Double timeout;

    /** @return whether the body is CoppeliaSim's Pioneer */
    boolean coppelia() {
        check();
        return body.equals(COPPELIA);
    }

    /** @throws InputException for an unknown body, or a CoppeliaSim option without {@code --body coppelia} */
    void check() {
        if (!body.equals(WORLD) && !body.equals(COPPELIA)) {
            throw new InputException("--body: expected world or coppelia, got '" + body + "'");
        }
        if (body.equals(WORLD)) {
            String given = endpoint != null ? "--coppelia" : scene != null ? "--coppelia-scene" : robot != null
                    ? "--coppelia-robot" : steps != null ? "--coppelia-steps" : timeout != null ? "--coppelia-timeout" : null;
            if (given != null) {
                throw new InputException(given + ": only with --body coppelia");
            }
        }
    }

    /** @return the CoppeliaSim settings of these options */
    CoppeliaSettings settings() {
        CoppeliaSettings s = CoppeliaSettings.DEFAULT;
        try {
            if (endpoint != null) {
                s = s.withEndpoint(endpoint);
            }
            if (robot != null) {
                s = s.withRobot(robot);
            }
            if (steps != null) {
                s = s.withStepsPerCycle(steps);
            }
        } catch (IllegalArgumentException e) {
            String option = endpoint != null && e.getMessage().contains("endpoint") ? "--coppelia"
                    : robot != null && e.getMessage().contains("robot") ? "--coppelia-robot" : "--coppelia-steps";
            throw new InputException(option + ": " + e.getMessage(), e);
        }
        if (timeout != null) {
            if (!(timeout > 0) || timeout > 3600) {
                throw new InputException("--coppelia-timeout: must be in (0, 3600] seconds, got " + timeout);
            }
            Duration call = Duration.ofMillis(Math.max(1, Math.round(timeout * 1000)));
            Duration connect = RemoteApi.Timeouts.DEFAULT.connect();
            s = s.withTimeouts(new RemoteApi.Timeouts(call.compareTo(connect) < 0 ? call : connect, call));
        }
        return s.withUserScene(scene);
    }

    /** @return a body of {@code s} in CoppeliaSim */
    CoppeliaSimBody open(Scene s) {
        return CoppeliaSimBody.open(s, settings());
    }

    /**
     * Makes {@code r} run on CoppeliaSim when asked; the bodies it opens are closed by the returned
     * handle (one at a time: opening the next closes the last).
     */
    Opened apply(Reproduction r) {
        Opened opened = new Opened();
        if (coppelia()) {
            CoppeliaSettings s = settings();
            r.withBody(COPPELIA, scene -> opened.open(scene, s));
        }
        return opened;
    }

    /** The CoppeliaSim body a reproduction opened last, closed with it. */
    static final class Opened implements AutoCloseable {
        private CoppeliaSimBody current;

        synchronized CoppeliaSimBody open(Scene scene, CoppeliaSettings s) {
            close();
            current = CoppeliaSimBody.open(scene, s);
            return current;
        }

        @Override
        public synchronized void close() {
            if (current != null) {
                current.close();
                current = null;
            }
        }
    }

    /**
     * @return {@code e} with where the run stands: a run that lost CoppeliaSim continues from its
     *         last checkpoint with {@code --resume}
     */
    static CoppeliaException lost(CoppeliaException.Lost e) {
        return new CoppeliaException(e.getMessage() + "; the run's last checkpoint is kept: run the same command with"
                + " --resume to continue from it", e);
    }
}

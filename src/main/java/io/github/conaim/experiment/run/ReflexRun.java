package io.github.conaim.experiment.run;

import io.github.conaim.behavior.ReflexExplorer;
import io.github.conaim.behavior.WheelCommand;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.Seeds;
import io.github.conaim.robot.Pose;
import io.github.conaim.sim.SimOutsideCommunication;
import io.github.conaim.sim.scene.Scene;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * The test phase of a run driven by the {@link ReflexExplorer} instead of a learned table: the
 * same body, the same start poses ({@code Seeds.derive(seed, "test", k)}) and the same test length
 * ({@code testMaxActions}) as {@link ExperimentRun}'s test runs, so that its area is the upper
 * reference of a seed's task score. One cycle per action: the explorer reads the sonars the body
 * sensed at its last step, sets the wheels, and the body steps; a collision ends the run.
 *
 * <p>The metrics' action counts are in the order of {@link #ACTION_NAMES}.
 */
public final class ReflexRun {

    /** The explorer's moves, the order of its action counts. */
    public static final List<String> ACTION_NAMES = List.of("FORWARD", "TURN_LEFT_IN_PLACE", "TURN_RIGHT_IN_PLACE",
            "STOP");

    private ReflexRun() {
    }

    /**
     * @param explorer the explorer
     * @param params   the run's parameters: the protocol's test runs, test length and scene
     *                 settings, and the forward wheel command
     * @param scene    the scene as loaded (the protocol's settings applied here)
     * @param seed     the run's seed
     * @return one metrics row per test run, phase {@link EpisodeMetrics#TEST}
     */
    public static List<EpisodeMetrics> test(ReflexExplorer explorer, ExperimentConfig params, Scene scene, long seed) {
        return test(explorer.driver(), params, scene, seed);
    }

    /**
     * The same test phase driven by any controller of moves: the explorer's driver, or a fixed
     * pattern (standing still, spinning) to compare it with.
     *
     * @param driver the controller, reset at the start of each test run
     * @param params the run's parameters
     * @param scene  the scene as loaded
     * @param seed   the run's seed
     * @return one metrics row per test run, action counts in the order of {@link #ACTION_NAMES}
     */
    public static List<EpisodeMetrics> test(ReflexExplorer.Controller driver, ExperimentConfig params, Scene scene,
            long seed) {
        Objects.requireNonNull(driver, "driver");
        SimOutsideCommunication body = SimOutsideCommunication.of(params.protocol().runScene(scene));
        WheelCommand forward = params.wheels().forward();
        List<EpisodeMetrics> out = new ArrayList<>();
        for (int k = 0; k < params.testRuns(); k++) {
            Pose start = body.resetRandom(Seeds.derive(seed, "test", k));
            driver.reset();
            EpisodeTracker tracker = new EpisodeTracker(false);
            tracker.pose(start);
            int[] counts = new int[ACTION_NAMES.size()];
            int steps = 0;
            boolean collided = false;
            while (steps < params.protocol().testMaxActions()) {
                ReflexExplorer.Move m = driver.decide(body.getSonar().getData());
                counts[m.ordinal()]++;
                WheelCommand w = ReflexExplorer.Driver.wheels(m, forward);
                body.getLeftWheel().setSpeed(w.left());
                body.getRightWheel().setSpeed(w.right());
                body.step();
                steps++;
                tracker.pose(body.getGroundTruth().getData());
                if (body.isCollided()) {
                    collided = true;
                    break;
                }
            }
            out.add(new EpisodeMetrics(EpisodeMetrics.TEST, k, 0.0, steps, collided, tracker.distance(),
                    tracker.areaCells(), 0, counts));
        }
        return out;
    }
}

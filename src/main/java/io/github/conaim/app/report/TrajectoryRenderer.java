package io.github.conaim.app.report;

import io.github.conaim.experiment.*;

import io.github.conaim.experiment.TimedPose;
import java.nio.file.Path;
import java.util.List;

/**
 * Draws test trajectories as a PNG. The report calls it once per configuration with the test runs
 * of one seed. A renderer that knows the scenes (walls, objects) draws the runs over the scene; the
 * built-in {@link XChartTrajectoryRenderer} draws them over plain axes.

 */
@FunctionalInterface
public interface TrajectoryRenderer {

    /**
     * Writes {@code png}.
     *
     * @param sceneName the scene's name under {@code scenes/} ({@code static}, {@code dynamic})
     * @param runs      the poses of each test run, in order
     * @param png       the image to write (atomically)
     */
    void render(String sceneName, List<List<TimedPose>> runs, Path png);

    /** @return the renderer the reports use: the scene drawn under the paths */
    static TrajectoryRenderer discover() {
        return new SceneTrajectoryRenderer();
    }
}

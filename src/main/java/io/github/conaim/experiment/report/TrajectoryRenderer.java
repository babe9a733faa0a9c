package io.github.conaim.experiment.report;

import io.github.conaim.experiment.TimedPose;
import java.nio.file.Path;
import java.util.List;

/**
 * Draws test trajectories as a PNG. The report calls it once per configuration with the test runs
 * of one seed. A renderer that knows the scenes (walls, objects) draws the runs over the scene; the
 * built-in {@link XChartTrajectoryRenderer} draws them over plain axes.
 *
 * <p>Implementations may be registered with {@link java.util.ServiceLoader} (a file
 * {@code META-INF/services/io.github.conaim.experiment.report.TrajectoryRenderer} naming the
 * class, which needs a public no-argument constructor); {@link #discover()} prefers them.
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

    /** @return the first renderer registered with {@link java.util.ServiceLoader}, else the XChart one */
    static TrajectoryRenderer discover() {
        for (TrajectoryRenderer r : java.util.ServiceLoader.load(TrajectoryRenderer.class)) {
            return r;
        }
        return new XChartTrajectoryRenderer();
    }
}

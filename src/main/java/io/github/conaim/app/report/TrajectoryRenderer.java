package io.github.conaim.app.report;

import io.github.conaim.experiment.results.RunResult;
import java.nio.file.Path;

/**
 * Draws the test trajectories of one run as a PNG and, beside it, an SVG. The report calls it once
 * per configuration with the run of its lowest seed. The reports use
 * {@link SceneTrajectoryRenderer}, which draws the runs over the scene they ran in; the built-in
 * {@link XChartTrajectoryRenderer} draws them over plain axes. Both draw on metre axes with equal
 * scales, mark each run's start, end and collision, and name the configuration and seed.
 */
@FunctionalInterface
public interface TrajectoryRenderer {

    /**
     * Writes {@code png} and its SVG ({@link Figures#svgOf}), each atomically.
     *
     * @param run the run whose test trajectories to draw (its configuration, seed, test runs and
     *            their poses)
     * @param png the image to write
     */
    void render(RunResult run, Path png);

    /** @return the renderer the reports use: the scene drawn under the paths */
    static TrajectoryRenderer discover() {
        return new SceneTrajectoryRenderer();
    }
}

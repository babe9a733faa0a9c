package io.github.conaim.app.report;

import io.github.conaim.experiment.results.RunResult;
import java.nio.file.Path;

/**
 * Draws test trajectories over the scene they ran in: its walls and objects in their colours and
 * any other robot at its start pose, under each run's path ({@link XChartTrajectoryRenderer} with the
 * scene loaded by name from {@code scenes/}).
 */
public final class SceneTrajectoryRenderer implements TrajectoryRenderer {

    /** Creates the renderer. */
    public SceneTrajectoryRenderer() {
        // stateless
    }

    @Override
    public void render(RunResult run, Path png) {
        XChartTrajectoryRenderer.draw(run, run.configuration().experiment().loadScene(), png);
    }
}

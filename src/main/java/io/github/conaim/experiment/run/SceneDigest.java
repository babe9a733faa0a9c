package io.github.conaim.experiment.run;

import io.github.conaim.core.io.Digests;
import io.github.conaim.sim.scene.Obstacle;
import io.github.conaim.sim.scene.Scene;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * The SHA-256 of what a scene simulates: its name, world settings, walls, obstacles, robots, start
 * regions and stimuli, but not where it was loaded from, so the same scene read from a file or the
 * class path has one digest and any change to its content another.
 */
public final class SceneDigest {

    private SceneDigest() {
    }

    /** @return the lower-case hex SHA-256 of the scene's content */
    public static String of(Scene scene) {
        List<String> obstacles = new ArrayList<>();
        for (Obstacle o : scene.obstacles()) {
            obstacles.add(o instanceof Obstacle.Polygon p ? "Polygon[name=" + p.name() + ", x=" + p.x() + ", y=" + p.y()
                    + ", yaw=" + p.yaw() + ", vertices=" + Arrays.deepToString(p.vertices()) + ", rgb=" + p.rgb() + "]"
                    : o.toString());
        }
        String text = "name=" + scene.name() + "\nworld=" + scene.world() + "\nwalls=" + scene.walls()
                + "\nobstacles=" + obstacles + "\nrobots=" + scene.robots() + "\nstartRegions=" + scene.startRegions()
                + "\nstimuli=" + scene.stimuli() + "\n";
        return Digests.sha256(text);
    }
}

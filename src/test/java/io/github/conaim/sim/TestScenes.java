package io.github.conaim.sim;

import io.github.conaim.robot.Pose;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneLoader;

/** Small hand-made scenes for geometry tests. */
final class TestScenes {

    private TestScenes() {
    }

    /** @return a scene from JSON text */
    static Scene parse(String json) {
        return new SceneLoader().parse(json, "test.json");
    }

    /**
     * @return a scene with the given walls and obstacles JSON arrays and the attentive robot at pose
     */
    static Scene with(String walls, String obstacles, Pose pose) {
        return parse("""
                {"name": "test", "walls": %s, "obstacles": %s,
                 "robots": [{"name": "a", "controller": "attentive", "pose": [%s, %s, %s]}]}
                """.formatted(walls, obstacles, pose.x(), pose.y(), pose.yaw()));
    }

    /** @return a world of {@code scene} on the cached path */
    static PioneerWorld world(Scene scene) {
        return new PioneerWorld(scene, PioneerModel.P3DX, SensingMode.CACHED, 0L);
    }

    /** @return a vertical wall x = d from y = -50 to 50 */
    static String wallAtX(double d) {
        return "[{\"from\": [" + d + ", -50], \"to\": [" + d + ", 50]}]";
    }
}

package io.github.conaim.sim.scene;

import io.github.conaim.robot.Pose;
import java.util.Optional;

/**
 * A robot of a scene.
 *
 * @param name  unique name
 * @param role  who drives it
 * @param pose  the start pose, or empty to draw one from the scene's start regions at each reset
 * @param fixed true to bolt the robot to the floor (infinite mass, wheel commands ignored)
 * @param rgb   body colour, 0xRRGGBB
 */
public record RobotSpec(String name, RobotRole role, Optional<Pose> pose, boolean fixed, int rgb) {
}

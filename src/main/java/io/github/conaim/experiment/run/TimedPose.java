package io.github.conaim.experiment.run;

import io.github.conaim.robot.Pose;
import java.util.Objects;

/**
 * A pose of the robot at a simulated time: one point of a test trajectory.
 *
 * @param tMs  simulated time, ms
 * @param pose ground-truth pose at that time
 */
public record TimedPose(long tMs, Pose pose) {

    /** @throws NullPointerException if {@code pose} is null */
    public TimedPose {
        Objects.requireNonNull(pose, "pose");
    }

    /** @return a timed pose at {@code tMs} of (x, y, yaw) */
    public static TimedPose of(long tMs, double x, double y, double yaw) {
        return new TimedPose(tMs, new Pose(x, y, yaw));
    }
}

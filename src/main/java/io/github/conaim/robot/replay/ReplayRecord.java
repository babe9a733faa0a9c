package io.github.conaim.robot.replay;

import io.github.conaim.robot.Pose;

/**
 * One validated line of a sensor log.
 *
 * @param timeMs the line's time, ms
 * @param sonar  the sonar readings, m (owned by the record: do not modify)
 * @param laser  the laser readings, m (owned by the record: do not modify)
 * @param pose   the ground-truth pose when the line has one, else null
 */
public record ReplayRecord(long timeMs, double[] sonar, double[] laser, Pose pose) {
}

package io.github.conaim.robot;

/** A body's capability: its own pose (in simulation the ground truth, on a robot its odometry). */
public interface PoseSensor {

    /** @return the body's pose */
    Sensor<Pose> getGroundTruth();
}

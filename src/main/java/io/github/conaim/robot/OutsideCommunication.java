package io.github.conaim.robot;

/**
 * The only door between a mind and a body (thesis §6.5): the attentive Pioneer's sensors and
 * motors. The dyn4j world is the default implementation; a recorded-log replay, CoppeliaSim or
 * ROS plug in behind the same interface.
 */
public interface OutsideCommunication {

    /** @return the 8 front sonars, index 0 leftmost (+90°), readings in metres */
    Sensor<double[]> getSonar();

    /** @return the 180-ray laser, index 0 leftmost, readings in metres */
    Sensor<double[]> getLaser();

    /** @return the attentive robot's ground-truth pose */
    Sensor<Pose> getGroundTruth();

    /** @return the left wheel, angular speed in rad/s */
    Motor getLeftWheel();

    /** @return the right wheel, angular speed in rad/s */
    Motor getRightWheel();

    /** @return the sonar's maximum range in metres, used to normalise readings (SPEC §3: 1 m) */
    default double getSonarRange() {
        return 1.0;
    }

    /** @return the laser's maximum range in metres (SPEC §3: 10 m) */
    default double getLaserRange() {
        return 10.0;
    }
}

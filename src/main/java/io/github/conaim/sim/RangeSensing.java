package io.github.conaim.sim;

/**
 * Casts a robot's sonar and laser rays in a {@link PioneerWorld} and turns them into noise-free
 * readings: per ray the nearest hit within range, else the range; per sonar the nearest of its
 * cone's rays (SPEC §3). The robot's own body is never seen.
 */
public interface RangeSensing {

    /**
     * Senses from the robot's current pose.
     *
     * @param robot    the sensing robot
     * @param sonarOut receives one reading per sonar, m; may be null to skip the sonars
     * @param laserOut receives one reading per laser ray, m; may be null to skip the laser
     */
    void sense(Pioneer robot, double[] sonarOut, double[] laserOut);
}

package io.github.conaim.robot;

/**
 * The attentive Pioneer's door between a mind and a body (thesis §6.5): every capability the
 * thesis's robot has, its sonars, laser, pose and wheels, in SPEC §3's geometry. The dyn4j world
 * is the default implementation; a recorded-log replay, CoppeliaSim or ROS plug in behind the
 * same interface.
 *
 * <p>A body that has less implements only the capabilities it has ({@link SonarArray},
 * {@link LaserScanner}, {@link PoseSensor}, {@link DifferentialDrive}, {@link Bumpers}, {@link Microphones});
 * the agent builder asks for what a configuration needs and names what is missing.
 */
public interface OutsideCommunication extends SonarArray, LaserScanner, PoseSensor, DifferentialDrive {
}

/**
 * The door between a mind and a body (thesis §6.5):
 * {@link io.github.conaim.robot.OutsideCommunication} (the Pioneer's sonar, laser, ground truth and
 * wheels as {@link io.github.conaim.robot.Sensor}s and {@link io.github.conaim.robot.Motor}s),
 * {@link io.github.conaim.robot.SimulatedBody} and {@link io.github.conaim.robot.Steppable} for
 * bodies that are stepped on simulated time, {@link io.github.conaim.robot.TouchAndHearing} for the
 * optional bumper ring and microphones, and the shared value types
 * ({@link io.github.conaim.robot.Pose}, {@link io.github.conaim.robot.SonarHeadings}).
 *
 * <p>Start with {@link io.github.conaim.robot.OutsideCommunication}. Implementations: the dyn4j world
 * ({@code io.github.conaim.sim.SimOutsideCommunication}) and a sensor-log replay
 * ({@code io.github.conaim.robot.replay.ReplayOutsideCommunication}); the codelets that read and
 * drive a body are in {@code io.github.conaim.robot.codelets}.
 */
package io.github.conaim.robot;

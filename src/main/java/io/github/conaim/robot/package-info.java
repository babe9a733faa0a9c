/**
 * The door between a mind and a body (thesis §6.5), as capabilities a body implements as it has
 * them: {@link io.github.conaim.robot.SonarArray} (range sensors of any count and bearings),
 * {@link io.github.conaim.robot.LaserScanner}, {@link io.github.conaim.robot.PoseSensor},
 * {@link io.github.conaim.robot.DifferentialDrive}, {@link io.github.conaim.robot.Bumpers} and
 * {@link io.github.conaim.robot.Microphones} (the optional bumper ring and microphones) and
 * {@link io.github.conaim.robot.WorldView} (a picture of the body's world, for people), each made of {@link io.github.conaim.robot.Sensor}s
 * and {@link io.github.conaim.robot.Motor}s. {@link io.github.conaim.robot.OutsideCommunication} is
 * the attentive Pioneer's full set in SPEC §3's geometry; {@link io.github.conaim.robot.SimulatedBody}
 * and {@link io.github.conaim.robot.Steppable} are for bodies stepped on simulated time; and the
 * shared value types ({@link io.github.conaim.robot.Pose}, {@link io.github.conaim.robot.SonarHeadings}).
 *
 * <p>Start with {@link io.github.conaim.robot.OutsideCommunication}. Implementations: the dyn4j world
 * ({@code io.github.conaim.sim.SimOutsideCommunication}) and a sensor-log replay
 * ({@code io.github.conaim.robot.replay.ReplayOutsideCommunication}); the codelets that read and
 * drive a body are in {@code io.github.conaim.robot.codelets}.
 */
package io.github.conaim.robot;

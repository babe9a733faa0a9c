/**
 * The thesis's body codelets (§6.5, §7.2, §7.4): Get Sonar, Get Laser and Ground Truth copy a
 * sensor's reading into a memory in the {@code SENSING} phase
 * ({@link io.github.conaim.robot.codelets.SensorCodelet} and its subclasses,
 * {@link io.github.conaim.robot.codelets.GetSensorCodelet} for any other sensor), and the Motor
 * codelet applies the wheel command of its input memory
 * ({@link io.github.conaim.robot.codelets.MotorCodelet}). Start with
 * {@link io.github.conaim.robot.codelets.SensorCodelet}.
 */
package io.github.conaim.robot.codelets;

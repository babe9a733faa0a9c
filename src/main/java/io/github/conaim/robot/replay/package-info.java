/**
 * A body that replays a recorded sensor log (JSON Lines, one cycle per line), so the attentional
 * pathway runs without a simulator: {@link io.github.conaim.robot.replay.ReplayOutsideCommunication}
 * (start here), its validated lines ({@link io.github.conaim.robot.replay.ReplayRecord}) and the
 * error that names a bad line ({@link io.github.conaim.robot.replay.ReplayFormatException}). The
 * format is described in {@code docs/attention.md}; {@code conaim attention} is its command line.
 */
package io.github.conaim.robot.replay;

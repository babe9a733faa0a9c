/**
 * A deterministic top-down dyn4j world for the Pioneer P3-DX (SPEC §3): the world and its robots
 * ({@link io.github.conaim.sim.PioneerWorld}, {@link io.github.conaim.sim.Pioneer},
 * {@link io.github.conaim.sim.PioneerModel}), range sensing with a fast cached path checked against
 * dyn4j's own ray casts ({@link io.github.conaim.sim.RangeSensing},
 * {@link io.github.conaim.sim.CachedRaycastSensing}, {@link io.github.conaim.sim.Dyn4jRaycastSensing}),
 * the Braitenberg second robot, the bumper ring and microphone pair, the world benchmark, and
 * top-down pictures of a world with Java2D ({@link io.github.conaim.sim.WorldRenderer}: {@code render}
 * then {@code writePng} for files, {@code paint} for a window; what it overlays, rays, the winner and
 * the salience strip, is an {@link io.github.conaim.sim.Overlay}).
 *
 * <p>Start with {@link io.github.conaim.sim.SimOutsideCommunication}: {@code
 * SimOutsideCommunication.of(new SceneLoader().loadStandard("static"))} gives a body to hand to a
 * mind. Scenes are in {@code io.github.conaim.sim.scene}, live windows in
 * {@code io.github.conaim.sim.view}.
 */
package io.github.conaim.sim;

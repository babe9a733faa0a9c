/**
 * A deterministic top-down dyn4j world for the Pioneer P3-DX (SPEC §3): the world and its robots
 * ({@link io.github.conaim.sim.PioneerWorld}, {@link io.github.conaim.sim.Pioneer},
 * {@link io.github.conaim.sim.PioneerModel}), range sensing with a fast cached path checked against
 * dyn4j's own ray casts ({@link io.github.conaim.sim.RangeSensing},
 * {@link io.github.conaim.sim.CachedRaycastSensing}, {@link io.github.conaim.sim.Dyn4jRaycastSensing}),
 * the Braitenberg second robot, the bumper ring and microphone pair, and the world benchmark.
 *
 * <p>Start with {@link io.github.conaim.sim.SimOutsideCommunication}: {@code
 * SimOutsideCommunication.of(new SceneLoader().loadStandard("static"))} gives a body to hand to a
 * mind. Scenes are in {@code io.github.conaim.sim.scene}, PNG rendering in
 * {@code io.github.conaim.sim.render}, live windows in {@code io.github.conaim.sim.view}.
 */
package io.github.conaim.sim;

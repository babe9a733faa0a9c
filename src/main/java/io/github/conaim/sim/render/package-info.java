/**
 * Top-down pictures of a world with Java2D: {@link io.github.conaim.sim.render.WorldRenderer}
 * (start here; {@code render} then {@code writePng} for files, {@code paint} for a window) draws walls, obstacles,
 * robots, rays, the winner and the salience strip chosen by an
 * {@link io.github.conaim.sim.render.Overlay}.
 */
package io.github.conaim.sim.render;

/**
 * Scenes as data: walls, obstacles, robots, start regions, world settings and the optional
 * stimuli (moving objects, touch and sound sources), read from JSON and validated.
 *
 * <p>Start with {@link io.github.conaim.sim.scene.SceneLoader}: {@code loadStandard("static")},
 * {@code "dynamic"} or {@code "validation"} load the scenes bundled in the jar, {@code load(path)}
 * a file, and every problem is a {@link io.github.conaim.sim.scene.SceneException} naming the file
 * and the JSON path. The result is an immutable {@link io.github.conaim.sim.scene.Scene}; the file
 * format is in {@code docs/scenes.md}.
 */
package io.github.conaim.sim.scene;

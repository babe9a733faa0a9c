package io.github.conaim.sim.scene;

/**
 * A sound source of a scene (Table 5.2): a fixed point that beeps on a {@link Schedule}.
 * It is not a body: range sensors do not see it and nothing collides with it. While on, it is heard
 * by the attentive robot's microphones with intensity {@code level / max(d, floor)²} at distance d
 * (see {@code docs/scenes.md}).
 *
 * @param name     name (may be empty)
 * @param x        position x, m
 * @param y        position y, m
 * @param level    intensity at 1 m, &gt; 0 (arbitrary units; 1 = the hearing map's reference)
 * @param schedule when it beeps
 */
public record SoundSource(String name, double x, double y, double level, Schedule schedule) {
}

package io.github.conaim.robot;

import java.util.OptionalInt;

/**
 * The simulation-control side of a simulated body: reset to a pose, step, and collision. It
 * drives at least two wheels; its senses are the other capabilities it implements.
 */
public interface SimulatedBody extends DifferentialDrive, Steppable {

    /**
     * Puts the attentive robot at {@code start}, stops its wheels, resets the other bodies of the
     * scene and reseeds every random choice (sensor noise, other robots) with {@code seed}.
     */
    void reset(Pose start, long seed);

    /**
     * Puts the attentive robot at a start of the body's own choosing, drawn with {@code seed}
     * (for the simulated world: a random clear pose of its scene), and resets as {@link #reset}.
     *
     * @return the start pose
     */
    Pose resetRandom(long seed);

    /** @return true once the attentive robot has collided since the last reset (SPEC §3) */
    boolean isCollided();

    /**
     * The simulated time one {@link #step()} advances: one cognitive cycle of the mind that drives
     * the body. An agent built on a body that reports it must have the same cycle period.
     *
     * @return the period in ms, or empty when the body does not fix it (the default)
     */
    default OptionalInt cyclePeriodMs() {
        return OptionalInt.empty();
    }
}

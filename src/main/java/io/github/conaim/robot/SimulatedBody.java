package io.github.conaim.robot;

/** The simulation-control side of a simulated body: reset to a pose, step, and collision. */
public interface SimulatedBody extends OutsideCommunication, Steppable {

    /**
     * Puts the attentive robot at {@code start}, stops its wheels, resets the other bodies of the
     * scene and reseeds every random choice (sensor noise, other robots) with {@code seed}.
     */
    void reset(Pose start, long seed);

    /** @return true once the attentive robot has collided since the last reset (SPEC §3) */
    boolean isCollided();
}

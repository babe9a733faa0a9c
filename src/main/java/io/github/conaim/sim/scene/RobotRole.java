package io.github.conaim.sim.scene;

/** Who drives a robot of a scene. */
public enum RobotRole {
    /** The attentive robot: driven by the mind through {@code OutsideCommunication}; exactly one per scene. */
    ATTENTIVE,
    /** A second Pioneer running the Braitenberg controller on its own sonars (SPEC §3). */
    BRAITENBERG;

    /** @return the name used in scene files */
    public String jsonName() {
        return name().toLowerCase(java.util.Locale.ROOT);
    }
}

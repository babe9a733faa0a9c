package io.github.conaim.core;

/**
 * Where a codelet runs within one stepped cognitive cycle (SPEC §2). Codelets run phase by
 * phase, in insertion order within a phase; codelets inserted without a phase run last.
 */
public enum CyclePhase {
    /** Reading the body's sensors into memories. */
    SENSING,
    /** Sensor buffers and feature maps. */
    PERCEPTION,
    /** Combined map, salience, decision making, attentional map. */
    ATTENTION,
    /** The learner. */
    LEARNING,
    /** Behaviours writing into the wheels container. */
    BEHAVIOR,
    /** Applying the chosen command to the body. */
    MOTOR,
    /** No declared phase: after all the others, in insertion order. */
    UNSPECIFIED
}

package io.github.conaim.piaget.design;

/** The two kinds of CST memory a course declares and a {@link MindGraph} finds. */
public enum MemoryKind {
    /** A {@link io.github.conaim.core.MemoryObject}: one information, timestamp and evaluation. */
    OBJECT,
    /** A {@link io.github.conaim.core.MemoryContainer}: several writers, one chosen by its policy. */
    CONTAINER
}

package io.github.conaim.piaget.design;

import java.util.Objects;

/**
 * A memory of a temporal course: its name, kind, the CONAIM module it belongs to, and whether it
 * is <em>given</em> (set when the mind is deployed and never written by a codelet, such as the
 * feature-map weights) rather than written during the cycle.
 *
 * @param name   the memory's name, unique in the course
 * @param kind   memory object or container
 * @param module the CONAIM module it belongs to
 * @param given  true if no codelet writes it
 */
public record DeclaredMemory(String name, MemoryKind kind, ConaimModule module, boolean given) {

    /** Checks that the parts are given. */
    public DeclaredMemory {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(kind, "kind");
        Objects.requireNonNull(module, "module");
        if (name.isBlank()) {
            throw new IllegalArgumentException("a memory needs a name");
        }
    }
}

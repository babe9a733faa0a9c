package io.github.conaim.core;

/**
 * A codelet whose memories are bound when it is constructed and that always acts: the two CST
 * hooks it does not need, {@link #accessMemoryObjects()} and {@link #calculateActivation()}, do
 * nothing here, and a subclass writes only its constructor and {@link #proc()}. CST's
 * {@link Codelet} contract is unchanged: a codelet that looks its memories up by name, or
 * computes an activation, extends {@link Codelet} itself.
 */
public abstract class BoundCodelet extends Codelet {

    /** Does nothing: the memories were bound at construction. */
    @Override
    public final void accessMemoryObjects() {
        // bound at construction
    }

    /** Does nothing: the codelet always acts, its activation stays as set. */
    @Override
    public final void calculateActivation() {
        // always acts
    }
}

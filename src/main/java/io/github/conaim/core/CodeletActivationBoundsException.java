package io.github.conaim.core;

/** Thrown when a codelet's activation is set outside [0, 1]; the value is clamped first (CST). */
public class CodeletActivationBoundsException extends Exception {

    private static final long serialVersionUID = 1L;

    /** @param message what was out of bounds */
    public CodeletActivationBoundsException(String message) {
        super(message);
    }
}

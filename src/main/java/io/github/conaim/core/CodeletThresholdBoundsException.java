package io.github.conaim.core;

/** Thrown when a codelet's threshold is set outside [0, 1]; the value is clamped first (CST). */
public class CodeletThresholdBoundsException extends Exception {

    private static final long serialVersionUID = 1L;

    /** @param message what was out of bounds */
    public CodeletThresholdBoundsException(String message) {
        super(message);
    }
}

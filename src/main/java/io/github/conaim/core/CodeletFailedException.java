package io.github.conaim.core;

/** A codelet threw during a stepped cognitive cycle; the cycle is failed and names the codelet. */
public class CodeletFailedException extends RuntimeException {

    private static final long serialVersionUID = 1L;

    private final String codeletName;
    private final long cycle;

    /**
     * @param codeletName the failing codelet
     * @param cycle       the 1-based cycle number
     * @param timeMs      the mind's time of the cycle
     * @param cause       what the codelet threw
     */
    public CodeletFailedException(String codeletName, long cycle, long timeMs, Throwable cause) {
        super("codelet '" + codeletName + "' failed in cycle " + cycle + " at t=" + timeMs + " ms: " + cause, cause);
        this.codeletName = codeletName;
        this.cycle = cycle;
    }

    /** @return the failing codelet's name */
    public String getCodeletName() {
        return codeletName;
    }

    /** @return the 1-based cycle number */
    public long getCycle() {
        return cycle;
    }
}

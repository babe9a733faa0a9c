package io.github.conaim.app.cli;

/** Bad input given on the command line or in a file it names; exits with code 2. */
public class InputException extends RuntimeException {

    private static final long serialVersionUID = 1L;

    /** @param message what is wrong, naming the file, field and value */
    public InputException(String message) {
        super(message);
    }

    /**
     * @param message what is wrong, naming the file, field and value
     * @param cause   the underlying error
     */
    public InputException(String message, Throwable cause) {
        super(message, cause);
    }
}

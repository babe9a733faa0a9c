package io.github.conaim.piaget.design;

import java.util.List;

/**
 * An experiment design that is inconsistent: a catalog link that names no row, a course that reads
 * a memory nobody writes, a deployment whose codelet graph differs from the declared course, and so
 * on. The message names the design, the step and the offending value; {@link #problems()} lists
 * every problem found, not just the first.
 */
public class DesignException extends IllegalArgumentException {

    private static final long serialVersionUID = 1L;

    private final transient List<String> problems;

    /**
     * @param context  what was being checked, e.g. "design EXP02"
     * @param problems what is wrong, one entry per problem, at least one
     */
    public DesignException(String context, List<String> problems) {
        super(message(context, problems));
        this.problems = List.copyOf(problems);
    }

    /** @param message one problem */
    public DesignException(String message) {
        super(message);
        this.problems = List.of(message);
    }

    /** @return every problem, one line each */
    public List<String> problems() {
        return problems;
    }

    private static String message(String context, List<String> problems) {
        if (problems.isEmpty()) {
            throw new IllegalArgumentException("a DesignException needs at least one problem");
        }
        if (problems.size() == 1) {
            return context + ": " + problems.get(0);
        }
        return context + ": " + problems.size() + " problems:\n  - " + String.join("\n  - ", problems);
    }
}

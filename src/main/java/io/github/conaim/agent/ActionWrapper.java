package io.github.conaim.agent;

import java.util.Objects;
import java.util.function.IntUnaryOperator;

/**
 * A wrapper that changes the actions, Gymnasium's {@code ActionWrapper}: an index of the declared
 * {@link ActionSpace} becomes an index of the wrapped one by a function. The declaration is
 * checked when the wrapper is built: every declared index must map into the wrapped space, or the
 * constructor refuses, naming the first that does not.
 */
public class ActionWrapper extends EnvWrapper {

    private final ActionSpace space;
    private final IntUnaryOperator f;

    /**
     * @param env   the environment to wrap
     * @param space the actions the wrapper takes
     * @param f     a declared index to a wrapped index
     * @throws IllegalArgumentException if an index of {@code space} maps outside the wrapped space
     */
    public ActionWrapper(Env env, ActionSpace space, IntUnaryOperator f) {
        super(env);
        this.space = Objects.requireNonNull(space, "space");
        this.f = Objects.requireNonNull(f, "f");
        for (int a = 0; a < space.size(); a++) {
            int inner = f.applyAsInt(a);
            if (!env.actionSpace().contains(inner)) {
                throw new IllegalArgumentException("the wrapper's action " + a + " (" + space.names().get(a)
                        + ") maps to " + inner + ", outside the wrapped actions 0 … " + (env.actionSpace().size() - 1));
            }
        }
    }

    /** @return the wrapped index of declared index {@code action} */
    public int action(int action) {
        return f.applyAsInt(action);
    }

    @Override
    public ActionSpace actionSpace() {
        return space;
    }

    /** @throws IllegalArgumentException if the index is not in {@link #actionSpace()} */
    @Override
    public Environment.StepResult step(int action) {
        if (!space.contains(action)) {
            throw new IllegalArgumentException("action index " + action + " is outside 0 … " + (space.size() - 1)
                    + " " + space.names());
        }
        return env.step(f.applyAsInt(action));
    }
}

package io.github.conaim.agent;

import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.IntFunction;

/** Builds a {@link VectorEnvironment}'s environments and checks them, closing what it built when it fails. */
final class VectorBuild {

    private VectorBuild() {
    }

    /**
     * @return environments 0 … count − 1 of the factory, built on the calling thread in order
     * @throws IllegalArgumentException as {@link VectorEnvironment#of(int, int, AutoReset, IntFunction)}
     */
    static List<Env> build(int count, IntFunction<? extends Env> factory) {
        List<Env> envs = new ArrayList<>(count);
        Map<Object, Integer> seen = new IdentityHashMap<>();
        Env current = null;
        try {
            for (int i = 0; i < count; i++) {
                current = null;
                Env e = factory.apply(i);
                if (e == null) {
                    throw new IllegalArgumentException("the factory returned null for environment " + i);
                }
                if (e.isClosed()) {
                    throw new IllegalArgumentException("the factory returned a closed environment for environment " + i);
                }
                Integer same = seen.put(e, i);
                if (same != null) {
                    throw new IllegalArgumentException("the factory returned one environment for " + same + " and " + i);
                }
                current = e;
                Integer shared = seen.put(e.unwrapped().body(), i);
                if (shared != null) {
                    throw new IllegalArgumentException("environments " + shared + " and " + i + " share one body: each"
                            + " environment needs its own");
                }
                if (i > 0) {
                    Env first = envs.get(0);
                    if (!e.actionSpace().equals(first.actionSpace())) {
                        throw new IllegalArgumentException("environment " + i + "'s actions " + e.actionSpace().names()
                                + " differ from environment 0's " + first.actionSpace().names());
                    }
                    if (!e.observationSpace().equals(first.observationSpace())) {
                        throw new IllegalArgumentException("environment " + i + "'s observation space "
                                + e.observationSpace() + " differs from environment 0's " + first.observationSpace());
                    }
                }
                envs.add(e);
                current = null;
            }
        } catch (RuntimeException | Error failure) {
            if (current != null) {
                closeQuietly(current, failure);
            }
            for (Env e : envs) {
                closeQuietly(e, failure);
            }
            throw failure;
        }
        return envs;
    }

    private static void closeQuietly(Env e, Throwable failure) {
        try {
            e.close();
        } catch (RuntimeException closing) {
            failure.addSuppressed(closing);
        }
    }
}

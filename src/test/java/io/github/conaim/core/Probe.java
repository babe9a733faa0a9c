package io.github.conaim.core;

import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * A test codelet that counts its calls and runs a given action in proc(); its activation is a
 * fixed value set through {@link #activationToSet}.
 */
class Probe extends Codelet {

    final AtomicInteger accessCount = new AtomicInteger();
    final AtomicInteger activationCount = new AtomicInteger();
    final AtomicInteger procCount = new AtomicInteger();
    volatile double activationToSet = 0.0;
    private final Runnable action;
    private final List<String> trace;

    Probe(String name) {
        this(name, null, () -> { });
    }

    Probe(String name, Runnable action) {
        this(name, null, action);
    }

    /** @param trace when not null, the name is appended to it at every proc() */
    Probe(String name, List<String> trace, Runnable action) {
        setName(name);
        this.trace = trace;
        this.action = action;
    }

    @Override
    public void accessMemoryObjects() {
        accessCount.incrementAndGet();
    }

    @Override
    public void calculateActivation() {
        activationCount.incrementAndGet();
        try {
            setActivation(activationToSet);
        } catch (CodeletActivationBoundsException e) {
            throw new IllegalStateException(e);
        }
    }

    @Override
    public void proc() {
        procCount.incrementAndGet();
        if (trace != null) {
            trace.add(getName());
        }
        action.run();
    }
}

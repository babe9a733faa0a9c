package io.github.conaim.core;

/** Told when a memory it observes changes; codelets use it for publish-subscribe (CST name). */
@FunctionalInterface
public interface MemoryObserver {

    /** Called after an observed memory's information was set. */
    void notifyCodelet();
}

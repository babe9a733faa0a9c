package io.github.conaim.core;

/**
 * The time source of a mind: memory timestamps, IOR courses and winner firing times read it.
 * A {@link SimulatedClock} in deterministic stepped mode, {@link SystemClock} in threaded mode.
 */
@FunctionalInterface
public interface MindClock {

    /** @return the current time in milliseconds */
    long millis();
}

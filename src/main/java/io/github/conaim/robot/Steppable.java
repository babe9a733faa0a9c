package io.github.conaim.robot;

/** A body that advances in simulated time, one cognitive cycle per {@link #step()}. */
public interface Steppable {

    /**
     * Advances one cognitive cycle and refreshes the sensors.
     *
     * @return false when there is nothing more to advance to (e.g. the end of a replayed log)
     */
    boolean step();

    /** @return the body's simulated time in milliseconds */
    long getTimeMs();
}

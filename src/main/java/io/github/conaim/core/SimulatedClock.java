package io.github.conaim.core;

/**
 * A clock that only moves when told to: the clock of deterministic runs (SPEC §1).
 * Thread-safe, so a stepped mind's memories may be read from another thread (e.g. a viewer).
 */
public final class SimulatedClock implements MindClock {

    private volatile long now;

    /** A clock at time 0. */
    public SimulatedClock() {
        this(0L);
    }

    /** @param start the initial time in milliseconds */
    public SimulatedClock(long start) {
        this.now = start;
    }

    @Override
    public long millis() {
        return now;
    }

    /**
     * Moves the clock to {@code t}.
     *
     * @param t the new time; must not be earlier than the current time
     * @throws IllegalArgumentException if {@code t} would move the clock backwards
     */
    public synchronized void set(long t) {
        if (t < now) {
            throw new IllegalArgumentException("simulated time cannot go backwards: " + t + " < " + now);
        }
        now = t;
    }

    /**
     * Advances the clock.
     *
     * @param ms milliseconds to add, non-negative
     * @throws IllegalArgumentException if {@code ms} is negative
     */
    public synchronized void advance(long ms) {
        if (ms < 0) {
            throw new IllegalArgumentException("cannot advance by a negative duration: " + ms);
        }
        if (ms > Long.MAX_VALUE - now) {
            throw new IllegalArgumentException("advancing the simulated time " + now + " ms by " + ms
                    + " ms would overflow a long; use a shorter period");
        }
        now += ms;
    }

    /** Puts the clock back to {@code t}, at any time; for restarting an episode or a run. */
    public synchronized void reset(long t) {
        now = t;
    }
}

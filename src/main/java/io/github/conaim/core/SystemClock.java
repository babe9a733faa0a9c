package io.github.conaim.core;

/** Wall-clock time, as CST uses: for threaded minds that drive real robots. */
public final class SystemClock implements MindClock {

    /** The single instance. */
    public static final SystemClock INSTANCE = new SystemClock();

    private SystemClock() {
    }

    @Override
    public long millis() {
        return System.currentTimeMillis();
    }
}

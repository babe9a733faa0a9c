package io.github.conaim.learning;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.random.RandomGenerator;

/**
 * A generator whose draws are scripted: each {@code nextDouble()} must find a Double next in the
 * script and each {@code nextInt(bound)} an Integer below the bound, so a test states exactly
 * which draws the code under test makes, in which order.
 */
final class ScriptedRandom implements RandomGenerator {

    private final Deque<Object> script = new ArrayDeque<>();

    ScriptedRandom(Object... draws) {
        add(draws);
    }

    ScriptedRandom add(Object... draws) {
        for (Object d : draws) {
            if (!(d instanceof Double || d instanceof Integer)) {
                throw new IllegalArgumentException("scripted draws are Doubles and Integers, got " + d);
            }
            script.add(d);
        }
        return this;
    }

    int remaining() {
        return script.size();
    }

    @Override
    public double nextDouble() {
        Object d = script.poll();
        if (!(d instanceof Double)) {
            throw new AssertionError("unexpected nextDouble(); script had " + d);
        }
        return (Double) d;
    }

    @Override
    public int nextInt(int bound) {
        Object d = script.poll();
        if (!(d instanceof Integer)) {
            throw new AssertionError("unexpected nextInt(" + bound + "); script had " + d);
        }
        int v = (Integer) d;
        if (v < 0 || v >= bound) {
            throw new AssertionError("scripted int " + v + " outside [0, " + bound + ")");
        }
        return v;
    }

    @Override
    public long nextLong() {
        throw new AssertionError("unexpected nextLong()");
    }
}

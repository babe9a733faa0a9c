package io.github.conaim.agent;

import java.util.Arrays;
import java.util.List;

/**
 * A {@link VectorEnvironment}'s environments and what it remembers of each (whether its episode
 * ended, its last observation and information), with one environment's part of a step as the
 * {@link AutoReset} mode says. Each index is touched by one pool thread at a time.
 */
final class VectorSlots {

    private final List<Env> envs;
    private final AutoReset mode;
    private final boolean[] ended;
    private final Environment.Observation[] lastObs;
    private final Environment.Info[] lastInfo;

    VectorSlots(List<Env> envs, AutoReset mode) {
        this.envs = envs;
        this.mode = mode;
        int n = envs.size();
        this.ended = new boolean[n];
        this.lastObs = new Environment.Observation[n];
        this.lastInfo = new Environment.Info[n];
    }

    boolean ended(int i) {
        return ended[i];
    }

    void started(int i, Environment.Reset r) {
        lastObs[i] = r.observation();
        lastInfo[i] = r.info();
        ended[i] = false;
    }

    /** @return every environment's last observation (read from an environment whose step wrote only numbers) */
    List<Environment.Observation> observations() {
        for (int i = 0; i < lastObs.length; i++) {
            fill(i);
        }
        return Arrays.asList(lastObs.clone());
    }

    /** @return every environment's last information */
    List<Environment.Info> infos() {
        for (int i = 0; i < lastObs.length; i++) {
            fill(i);
        }
        return Arrays.asList(lastInfo.clone());
    }

    private void fill(int i) {
        if (lastObs[i] == null && envs.get(i) instanceof Environment e && !e.isClosed()) {
            Environment.Reset now = e.current();
            lastObs[i] = now.observation();
            lastInfo[i] = now.info();
        }
    }

    /**
     * Environment i's step, or its next-step reset, and its same-step reset.
     *
     * @return the step's own result (a next-step reset's: reward 0, nothing ended)
     */
    Environment.StepResult step(int i, int action) {
        Env e = envs.get(i);
        if (ended[i] && mode == AutoReset.NEXT_STEP) {
            Environment.Reset next = e.reset();
            started(i, next);
            return new Environment.StepResult(next.observation(), 0.0, false, false, next.info());
        }
        Environment.StepResult r = e.step(action);
        if (r.done() && mode == AutoReset.SAME_STEP) {
            started(i, e.reset());
        } else {
            lastObs[i] = r.observation();
            lastInfo[i] = r.info();
            ended[i] = r.done();
        }
        return r;
    }

    /**
     * {@link #step} written into row i of {@code b}; an unwrapped {@link Environment} writes its
     * observation straight into the row, with no result objects (the same numbers).
     */
    void stepInto(int i, int action, ObservationSpace space, VectorBatch b) {
        if (!(envs.get(i) instanceof Environment e) || (ended[i] && mode == AutoReset.NEXT_STEP)) {
            Environment.StepResult r = step(i, action);
            b.rewards[i] = r.reward();
            b.terminated[i] = r.terminated();
            b.truncated[i] = r.truncated();
            b.hasFinal[i] = r.done() && mode == AutoReset.SAME_STEP;
            if (b.hasFinal[i]) {
                space.flatten(r.observation(), b.finalObservations[i], 0);
            }
            space.flatten(lastObs[i], b.observations[i], 0);
            return;
        }
        b.rewards[i] = e.stepFlat(action, b.observations[i]);
        CycleDriver.End end = e.lastEnd();
        b.terminated[i] = end == CycleDriver.End.TERMINATED;
        b.truncated[i] = end == CycleDriver.End.TRUNCATED;
        b.hasFinal[i] = end.over() && mode == AutoReset.SAME_STEP;
        if (b.hasFinal[i]) {
            System.arraycopy(b.observations[i], 0, b.finalObservations[i], 0, b.observations[i].length);
            Environment.Reset next = e.reset();
            started(i, next);
            space.flatten(next.observation(), b.observations[i], 0);
        } else {
            lastObs[i] = null; // read from the environment when asked for
            lastInfo[i] = null;
            ended[i] = end.over();
        }
    }
}

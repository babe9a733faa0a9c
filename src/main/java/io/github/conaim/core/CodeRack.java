package io.github.conaim.core;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.concurrent.CopyOnWriteArrayList;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/** CST's code rack: every codelet of a mind, and the threaded mode's start and stop. */
public class CodeRack {

    private static final Logger LOG = LoggerFactory.getLogger(CodeRack.class);

    /** How long {@link #shutDown()} waits for all codelet threads together, ms. */
    public static final long SHUTDOWN_WAIT_MS = 1000L;

    private final CopyOnWriteArrayList<Codelet> codelets = new CopyOnWriteArrayList<>();
    // Bumped on every change of membership, so a stepped Mind sees codelets added here directly.
    private volatile int version;

    /** @return a snapshot of every codelet, in insertion order */
    public List<Codelet> getAllCodelets() {
        return new ArrayList<>(codelets);
    }

    /** @param list replaces every codelet */
    public synchronized void setAllCodelets(List<Codelet> list) {
        codelets.clear();
        codelets.addAllAbsent(list);
        version++;
    }

    /** @return a number that changes whenever the set of codelets changes */
    int version() {
        return version;
    }

    /**
     * @param codelet added to the rack
     * @return the same codelet
     */
    public synchronized Codelet insertCodelet(Codelet codelet) {
        if (codelets.addIfAbsent(Objects.requireNonNull(codelet, "codelet"))) {
            version++;
        }
        return codelet;
    }

    /** @param codelet added to the rack (CST's other name for {@link #insertCodelet}) */
    public void addCodelet(Codelet codelet) {
        insertCodelet(codelet);
    }

    /**
     * Wires a codelet and adds it, as CST's {@code createCodelet}.
     *
     * @return the same codelet
     */
    public Codelet createCodelet(double activation, List<Memory> broadcast, List<Memory> inputs,
            List<Memory> outputs, Codelet codelet) {
        try {
            codelet.setActivation(activation);
        } catch (CodeletActivationBoundsException e) {
            LOG.warn("{}", e.getMessage());
        }
        codelet.setBroadcast(broadcast);
        codelet.setInputs(inputs);
        codelet.setOutputs(outputs);
        return insertCodelet(codelet);
    }

    /** Stops a codelet and removes it. */
    public synchronized void destroyCodelet(Codelet codelet) {
        codelet.stop();
        if (codelets.remove(codelet)) {
            version++;
        }
    }

    /** Starts every codelet's thread. */
    public void start() {
        for (Codelet c : codelets) {
            c.start();
        }
    }

    /** Asks every codelet's thread to stop, without waiting. */
    public void stop() {
        for (Codelet c : codelets) {
            c.stop();
        }
    }

    /**
     * Stops every codelet and waits, at most {@link #SHUTDOWN_WAIT_MS} in all, for their threads.
     *
     * @return true if every thread ended in time
     */
    public boolean shutDown() {
        stop();
        long deadline = System.nanoTime() + SHUTDOWN_WAIT_MS * 1_000_000L;
        boolean all = true;
        for (Codelet c : codelets) {
            long left = (deadline - System.nanoTime()) / 1_000_000L;
            try {
                if (!c.join(Math.max(1, left))) {
                    all = false;
                    LOG.warn("codelet '{}' did not stop within {} ms", c.getName(), SHUTDOWN_WAIT_MS);
                }
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return false;
            }
        }
        return all;
    }
}

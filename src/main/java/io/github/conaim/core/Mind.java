package io.github.conaim.core;

import java.util.ArrayList;
import java.util.Collections;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * CST's mind: a {@link CodeRack} of codelets and a {@link RawMemory} of memories, with codelet
 * and memory groups, run in one of two ways.
 *
 * <ul>
 *   <li><b>Threaded</b>, as CST: {@link #start()} gives every codelet its own loop;
 *       {@link #shutDown()} stops them all within a second. For real robots.</li>
 *   <li><b>Deterministic stepped</b>: {@link #step()} runs one cognitive cycle, every enabled
 *       codelet once, phase by phase ({@link CyclePhase}), on a {@link SimulatedClock}. No threads.
 *       Experiments use this mode.</li>
 * </ul>
 *
 * <pre>{@code
 * Mind mind = Mind.stepped(Mind.DEFAULT_CYCLE_PERIOD_MS); // 100 ms of simulated time per cycle
 * MemoryObject seen = mind.createMemoryObject("SEEN", 0);
 * mind.insertCodelet(new MyPerception(seen), CyclePhase.PERCEPTION);
 * for (int i = 0; i < 10; i++) mind.step();
 * }</pre>
 */
public class Mind {

    /** SPEC §1: one cognitive cycle is 100 ms of simulated time. */
    public static final int DEFAULT_CYCLE_PERIOD_MS = 100;

    private final MindClock clock;
    private final long cyclePeriodMs;
    /** The mind's codelets (CST's protected field). */
    protected CodeRack codeRack = new CodeRack();
    /** The mind's memories (CST's protected field), on the mind's clock. */
    protected RawMemory rawMemory;
    private final Map<String, List<Codelet>> codeletGroups = new LinkedHashMap<>();
    private final Map<String, List<Memory>> memoryGroups = new LinkedHashMap<>();
    private final Map<Codelet, CyclePhase> phases = new HashMap<>();
    private volatile Codelet[] order = new Codelet[0];
    private volatile int orderVersion = -1;
    private volatile boolean threadedRunning;
    /** Whether the threaded mode was ever started: only then can a codelet thread outlive a shutdown. */
    private volatile boolean everStarted;
    private volatile boolean strict;
    private long cycles;
    private int openAt = -1;
    private long openCycle;

    private static final Logger LOG = LoggerFactory.getLogger(Mind.class);

    /** A mind on the system clock, as CST's {@code new Mind()}; run it with {@link #start()}. */
    public Mind() {
        this(SystemClock.INSTANCE, DEFAULT_CYCLE_PERIOD_MS);
    }

    /**
     * @param clock         the mind's clock
     * @param cyclePeriodMs simulated milliseconds a {@link #step()} advances a {@link SimulatedClock}
     */
    public Mind(MindClock clock, long cyclePeriodMs) {
        this.clock = Objects.requireNonNull(clock, "clock");
        if (cyclePeriodMs < 0) {
            throw new IllegalArgumentException("cyclePeriodMs must be non-negative, got " + cyclePeriodMs);
        }
        this.cyclePeriodMs = cyclePeriodMs;
        this.rawMemory = new RawMemory(clock);
    }

    /**
     * A deterministic mind on a simulated clock starting at 0.
     *
     * @param cyclePeriodMs simulated milliseconds per cognitive cycle
     * @return the mind
     */
    public static Mind stepped(long cyclePeriodMs) {
        return new Mind(new SimulatedClock(), cyclePeriodMs);
    }

    // ---------------------------------------------------------------- memories

    /** @return a new memory object named {@code name} holding {@code info}, timestamped now */
    public MemoryObject createMemoryObject(String name, Object info) {
        return rawMemory.createMemoryObject(name, info);
    }

    /** @return a new memory object named {@code name} holding null */
    public MemoryObject createMemoryObject(String name) {
        return rawMemory.createMemoryObject(name, null);
    }

    /** @return a new memory container named {@code name} */
    public MemoryContainer createMemoryContainer(String name) {
        return rawMemory.createMemoryContainer(name);
    }

    // ---------------------------------------------------------------- codelets

    /**
     * Inserts a codelet with no declared phase: it runs after the phased ones, in insertion order.
     * A codelet already in this mind keeps its phase.
     *
     * @param codelet the codelet
     * @return the same codelet
     */
    public synchronized Codelet insertCodelet(Codelet codelet) {
        return insertCodelet(codelet, phases.getOrDefault(codelet, CyclePhase.UNSPECIFIED));
    }

    /**
     * Inserts a codelet and declares where it runs in a stepped cycle.
     *
     * @return the same codelet
     */
    public synchronized Codelet insertCodelet(Codelet codelet, CyclePhase phase) {
        Objects.requireNonNull(codelet, "codelet");
        Objects.requireNonNull(phase, "phase");
        codelet.setMindClock(clock);
        phases.put(codelet, phase);
        codeRack.insertCodelet(codelet);
        rebuildOrder();
        if (threadedRunning) {
            codelet.start();
        }
        return codelet;
    }

    /**
     * Inserts a codelet and registers it in a codelet group (created when absent).
     *
     * @return the same codelet
     */
    public synchronized Codelet insertCodelet(Codelet codelet, String groupName) {
        insertCodelet(codelet);
        registerCodelet(codelet, groupName);
        return codelet;
    }

    /**
     * Inserts a codelet, declares its phase and registers it in a codelet group.
     *
     * @param codelet   the codelet
     * @param phase     where it runs in a stepped cycle
     * @param groupName the group, created when absent
     * @return the same codelet
     */
    public synchronized Codelet insertCodelet(Codelet codelet, CyclePhase phase, String groupName) {
        insertCodelet(codelet, phase);
        registerCodelet(codelet, groupName);
        return codelet;
    }

    /** Removes a codelet from the mind, stopping its thread if it has one. */
    public synchronized void removeCodelet(Codelet codelet) {
        codeRack.destroyCodelet(codelet);
        phases.remove(codelet);
        for (List<Codelet> g : codeletGroups.values()) {
            g.remove(codelet);
        }
        rebuildOrder();
    }

    /**
     * The stepped order: the code rack's codelets in insertion order, stably sorted by phase.
     * Codelets put into the code rack directly (CST style) run in {@link CyclePhase#UNSPECIFIED}
     * on the mind's clock.
     */
    private synchronized void rebuildOrder() {
        int version = codeRack.version();
        List<Codelet> sorted = codeRack.getAllCodelets();
        phases.keySet().retainAll(sorted);
        for (Codelet c : sorted) {
            if (!phases.containsKey(c)) {
                c.setMindClock(clock);
                phases.put(c, CyclePhase.UNSPECIFIED);
            }
        }
        sorted.sort((a, b) -> phases.get(a).compareTo(phases.get(b))); // List.sort is stable
        order = sorted.toArray(new Codelet[0]);
        orderVersion = version;
    }

    /** @return the codelets in the order a stepped cycle runs them */
    public List<Codelet> getSteppedOrder() {
        if (orderVersion != codeRack.version()) {
            rebuildOrder();
        }
        return List.of(order);
    }

    /**
     * @param codelet a codelet of this mind
     * @return the phase it runs in, or null if it is not in this mind
     */
    public synchronized CyclePhase getPhase(Codelet codelet) {
        if (orderVersion != codeRack.version()) {
            rebuildOrder();
        }
        return phases.get(codelet);
    }

    // ---------------------------------------------------------------- groups

    /** Creates an empty codelet group; no effect if it exists. */
    public synchronized void createCodeletGroup(String groupName) {
        codeletGroups.computeIfAbsent(groupName, g -> new ArrayList<>());
    }

    /** Creates an empty memory group; no effect if it exists. */
    public synchronized void createMemoryGroup(String groupName) {
        memoryGroups.computeIfAbsent(groupName, g -> new ArrayList<>());
    }

    /** Adds an inserted codelet to a group, creating the group when absent. */
    public synchronized void registerCodelet(Codelet codelet, String groupName) {
        List<Codelet> g = codeletGroups.computeIfAbsent(groupName, n -> new ArrayList<>());
        if (!g.contains(codelet)) {
            g.add(codelet);
        }
    }

    /** Adds a memory to a group, creating the group when absent. */
    public synchronized void registerMemory(Memory memory, String groupName) {
        List<Memory> g = memoryGroups.computeIfAbsent(groupName, n -> new ArrayList<>());
        if (!g.contains(memory)) {
            g.add(memory);
        }
    }

    /**
     * Adds the raw memory's memories named {@code memoryName} to a group. A name no memory has
     * registers nothing, as in CST (logged at WARN), or throws when {@link #setStrict(boolean) strict}.
     *
     * @throws IllegalArgumentException if strict and the mind has no memory of that name
     */
    public synchronized void registerMemory(String memoryName, String groupName) {
        List<Memory> found = rawMemory.getAllOfType(memoryName);
        if (found.isEmpty()) {
            String msg = "the mind has no memory named '" + memoryName + "'";
            if (strict) {
                throw new IllegalArgumentException(msg);
            }
            LOG.warn("{}: group '{}' is left as it is, as in CST (setStrict(true) makes it throw)", msg, groupName);
            return;
        }
        for (Memory m : found) {
            registerMemory(m, groupName);
        }
    }

    /**
     * @param groupName the group
     * @return a copy of the group's codelets (empty if there is no such group)
     */
    public synchronized ArrayList<Codelet> getCodeletGroupList(String groupName) {
        return new ArrayList<>(codeletGroups.getOrDefault(groupName, List.of()));
    }

    /**
     * @param groupName the group
     * @return a copy of the group's memories (empty if there is no such group)
     */
    public synchronized ArrayList<Memory> getMemoryGroupList(String groupName) {
        return new ArrayList<>(memoryGroups.getOrDefault(groupName, List.of()));
    }

    /** @return every codelet group by name */
    public synchronized Map<String, List<Codelet>> getCodeletGroups() {
        Map<String, List<Codelet>> copy = new LinkedHashMap<>();
        codeletGroups.forEach((k, v) -> copy.put(k, List.copyOf(v)));
        return Collections.unmodifiableMap(copy);
    }

    /** @return every memory group by name */
    public synchronized Map<String, List<Memory>> getMemoryGroups() {
        Map<String, List<Memory>> copy = new LinkedHashMap<>();
        memoryGroups.forEach((k, v) -> copy.put(k, List.copyOf(v)));
        return Collections.unmodifiableMap(copy);
    }

    /** @return the number of codelet groups */
    public synchronized int getCodeletGroupsNumber() {
        return codeletGroups.size();
    }

    /** @return the number of memory groups */
    public synchronized int getMemoryGroupsNumber() {
        return memoryGroups.size();
    }

    // ---------------------------------------------------------------- stepped mode

    /**
     * Runs one cognitive cycle at the current time, then advances a simulated clock by the cycle
     * period (a system clock is left alone).
     *
     * @throws CodeletFailedException naming the codelet that threw; the clock is not advanced
     * @throws IllegalStateException  while the threaded mode is running
     */
    public void step() {
        runCycle();
        if (clock instanceof SimulatedClock) {
            ((SimulatedClock) clock).advance(cyclePeriodMs);
        }
    }

    /**
     * Sets the simulated clock to {@code timeMs}, then runs one cognitive cycle without advancing
     * it: for replaying logs that carry their own times.
     *
     * @throws IllegalStateException if the mind's clock is not a {@link SimulatedClock}
     */
    public void stepAt(long timeMs) {
        if (!(clock instanceof SimulatedClock)) {
            throw new IllegalStateException("stepAt needs a mind on a SimulatedClock, this one runs on " + clock);
        }
        ((SimulatedClock) clock).set(timeMs);
        runCycle();
    }

    private void runCycle() {
        if (openAt >= 0) {
            throw new IllegalStateException("a split cycle is open: finish it with finishStep() before stepping");
        }
        long cycle = beginCycle();
        runCodelets(0, order.length, cycle);
    }

    private long beginCycle() {
        if (threadedRunning) {
            throw new IllegalStateException("the mind is running threaded; shut it down before stepping");
        }
        Codelet lingering = lingering();
        if (lingering != null) {
            throw new IllegalStateException("codelet '" + lingering.getName() + "' of the threaded mode is still running"
                    + " after shutDown(); wait for it to end (isRunning() is false then) before stepping");
        }
        if (orderVersion != codeRack.version()) {
            rebuildOrder();
        }
        synchronized (this) {
            return ++cycles;
        }
    }

    private void runCodelets(int from, int to, long cycle) {
        Codelet[] o = order;
        for (int i = from; i < to; i++) {
            Codelet c = o[i];
            if (!c.dueInStep()) {
                continue;
            }
            try {
                c.runStepped();
            } catch (VirtualMachineError e) {
                throw e;
            } catch (Throwable e) { // also checked exceptions thrown sneakily
                throw new CodeletFailedException(c.getName(), cycle, clock.millis(), e);
            }
        }
    }

    /**
     * Runs the first part of a cognitive cycle: the codelets of the phases before {@code phase}
     * (for an environment stepped from outside: sensing to state, then an action decided by the
     * caller, then {@link #finishStep()}). Together the two calls run exactly what
     * {@link #step()} runs, in the same order, and advance the clock once.
     *
     * @param phase the first phase left for {@link #finishStep()}
     * @throws IllegalStateException    while a split cycle is open or the threaded mode runs
     * @throws CodeletFailedException naming the codelet that threw; the cycle stays closed
     */
    public void stepUntil(CyclePhase phase) {
        Objects.requireNonNull(phase, "phase");
        if (openAt >= 0) {
            throw new IllegalStateException("a split cycle is already open: finish it with finishStep()");
        }
        long cycle = beginCycle();
        Codelet[] o = order;
        int split = 0;
        synchronized (this) {
            while (split < o.length && phases.get(o[split]).compareTo(phase) < 0) {
                split++;
            }
        }
        runCodelets(0, split, cycle);
        openAt = split;
        openCycle = cycle;
    }

    /**
     * Runs the rest of the cycle {@link #stepUntil} opened, then advances a simulated clock by
     * the cycle period.
     *
     * @throws IllegalStateException  if no split cycle is open, or the codelets changed since
     * @throws CodeletFailedException naming the codelet that threw; the cycle is closed, the clock
     *                                not advanced
     */
    public void finishStep() {
        if (openAt < 0) {
            throw new IllegalStateException("no split cycle is open: call stepUntil(phase) first");
        }
        int from = openAt;
        openAt = -1;
        if (orderVersion != codeRack.version()) {
            throw new IllegalStateException("codelets were inserted or removed in the middle of a split cycle");
        }
        runCodelets(from, order.length, openCycle);
        if (clock instanceof SimulatedClock) {
            ((SimulatedClock) clock).advance(cyclePeriodMs);
        }
    }

    /** @return whether {@link #stepUntil} has opened a cycle that {@link #finishStep()} has not closed */
    public boolean isCycleOpen() {
        return openAt >= 0;
    }

    /** @return how many stepped cycles have started */
    public synchronized long getCycleCount() {
        return cycles;
    }

    // ---------------------------------------------------------------- threaded mode

    /**
     * Starts every codelet on its own thread (CST's threaded mode).
     *
     * @throws IllegalStateException while a codelet's thread of an earlier start is still in its run
     *                               ({@link #shutDown()} returned false): its {@code proc()} would
     *                               run twice at once
     */
    public synchronized void start() {
        Codelet lingering = lingering();
        if (lingering != null) {
            throw new IllegalStateException("codelet '" + lingering.getName() + "' of the threaded mode is still running"
                    + " after shutDown(); wait for it to end (isRunning() is false then) before starting again");
        }
        threadedRunning = true;
        everStarted = true;
        codeRack.start();
    }

    /**
     * Stops every codelet, waiting at most one second in all for their threads. Unlike CST, the
     * memories are kept so that results can be read after the run.
     *
     * @return true if every codelet thread ended in time
     */
    public synchronized boolean shutDown() {
        boolean ok = codeRack.shutDown();
        threadedRunning = false;
        if (ok) {
            everStarted = false; // no thread outlived it
        }
        return ok;
    }

    /**
     * @return whether the threaded mode is running: started and not shut down, or shut down while
     *         a codelet's thread is still in its run ({@link #shutDown()} returned false)
     */
    public boolean isRunning() {
        return threadedRunning || lingering() != null;
    }

    /** @return a codelet whose thread of the threaded mode has not ended, or null */
    private Codelet lingering() {
        if (!everStarted) {
            return null;
        }
        for (Codelet c : codeRack.getAllCodelets()) {
            if (c.threadAlive()) {
                return c;
            }
        }
        return null;
    }

    /** @return the total number of exceptions codelets threw in threaded mode */
    public long getFailureCount() {
        long n = 0;
        for (Codelet c : codeRack.getAllCodelets()) {
            n += c.getFailureCount();
        }
        return n;
    }

    // ---------------------------------------------------------------- accessors

    /**
     * Chooses how {@link #registerMemory(String, String)} treats a name no memory has: ignored
     * and logged at WARN as in CST (the default), or rejected with an exception.
     *
     * @param strict true to reject
     */
    public void setStrict(boolean strict) {
        this.strict = strict;
    }

    /** @return whether {@link #registerMemory(String, String)} rejects unknown names */
    public boolean isStrict() {
        return strict;
    }

    /** @return the mind's clock */
    public MindClock getClock() {
        return clock;
    }

    /** @return simulated milliseconds per stepped cycle */
    public long getCyclePeriodMs() {
        return cyclePeriodMs;
    }

    /** @return the code rack */
    public CodeRack getCodeRack() {
        return codeRack;
    }

    /** @return the raw memory */
    public RawMemory getRawMemory() {
        return rawMemory;
    }
}

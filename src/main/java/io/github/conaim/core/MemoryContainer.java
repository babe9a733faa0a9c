package io.github.conaim.core;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.BinaryOperator;
import java.util.function.Predicate;
import java.util.random.RandomGenerator;

/**
 * CST's Memory Container, the element of dynamic subsumption (thesis §3.2.2, Fig. 3.5): several
 * memories of one kind, written by different codelets with different evaluations; {@link #getI()}
 * returns the information chosen by the {@link Policy}.
 *
 * <p>All methods are thread-safe. The random policies draw from a seedable generator (seed 0 by
 * default) so that a stepped mind stays deterministic.
 */
public class MemoryContainer implements Memory {

    /** How {@link MemoryContainer#getI()} chooses among the internal memories. */
    public enum Policy {
        /** The greatest evaluation; ties drawn uniformly at random. */
        MAX,
        /** The smallest evaluation; ties drawn uniformly at random. */
        MIN,
        /** Uniformly at random at every call. */
        RANDOM_FLAT,
        /**
         * Uniformly at random; the choice is kept until the set of memories or one of their
         * evaluations changes (a new information alone keeps it).
         */
        RANDOM_FLAT_STABLE,
        /** At random with probability proportional to the (non-negative) evaluation. */
        RANDOM_PROPORTIONAL,
        /** As {@link #RANDOM_PROPORTIONAL}, kept as {@link #RANDOM_FLAT_STABLE} keeps its choice. */
        RANDOM_PROPORTIONAL_STABLE,
        /** Each memory in turn, round robin in index order. */
        ITERATE
    }

    /** Seed of the default generator of the random policies. */
    public static final long DEFAULT_SEED = 0L;

    private final ArrayList<Memory> memories = new ArrayList<>();
    private final CopyOnWriteArrayList<MemoryObserver> observers = new CopyOnWriteArrayList<>();
    private volatile String name;
    private volatile Long id;
    private volatile Policy policy = Policy.MAX;
    private volatile MindClock clock;
    private RandomGenerator random = new java.util.Random(DEFAULT_SEED);
    private Memory last;
    private int nextIterate;
    // What the stable policies chose, and the members and evaluations they saw when they drew it.
    private Memory stableChoice;
    private Memory[] stableMembers;
    private double[] stableEvaluations;

    /** An unnamed container on the system clock. */
    public MemoryContainer() {
        this(null);
    }

    /** @param name the container's name (CST's "type") */
    public MemoryContainer(String name) {
        this(name, SystemClock.INSTANCE);
    }

    /**
     * @param name  the container's name
     * @param clock the clock of the memory objects this container creates
     */
    public MemoryContainer(String name, MindClock clock) {
        this.name = name;
        this.clock = Objects.requireNonNull(clock, "clock");
    }

    /** @param random the generator of the random policies; pass a seeded one */
    public synchronized void setRandom(RandomGenerator random) {
        this.random = Objects.requireNonNull(random, "random");
    }

    /** @param seed reseeds the generator of the random policies */
    public synchronized void setSeed(long seed) {
        this.random = new java.util.Random(seed);
    }

    /**
     * Sets the clock of the memory objects this container creates, and of those it holds.
     *
     * @param clock the clock that timestamps later writes
     */
    public synchronized void setClock(MindClock clock) {
        this.clock = Objects.requireNonNull(clock, "clock");
        for (Memory m : memories) {
            if (m instanceof MemoryObject) {
                ((MemoryObject) m).setClock(clock);
            } else if (m instanceof MemoryContainer) {
                ((MemoryContainer) m).setClock(clock);
            }
        }
    }

    /** @return the clock of the memory objects this container creates */
    public MindClock getClock() {
        return clock;
    }

    /** @param policy the new choice policy */
    public synchronized void setPolicy(Policy policy) {
        this.policy = Objects.requireNonNull(policy, "policy");
        stableChoice = null;
        stableMembers = null;
    }

    /** @return the choice policy, {@link Policy#MAX} by default */
    public Policy getPolicy() {
        return policy;
    }

    /**
     * The information of the memory chosen by the policy; the chosen memory becomes {@link #getLast()}.
     *
     * @return the chosen information, or null when the container is empty
     */
    @Override
    public synchronized Object getI() {
        Memory chosen = choose();
        if (chosen == null) {
            return null;
        }
        last = chosen;
        return chosen.getI();
    }

    private Memory choose() {
        int n = memories.size();
        if (n == 0) {
            return null;
        }
        switch (policy) {
            case MAX:
                return extreme(true);
            case MIN:
                return extreme(false);
            case RANDOM_FLAT:
                return memories.get(random.nextInt(n));
            case RANDOM_PROPORTIONAL:
                return proportional();
            case RANDOM_FLAT_STABLE:
            case RANDOM_PROPORTIONAL_STABLE:
                return stable();
            case ITERATE: {
                if (nextIterate >= n) {
                    nextIterate = 0;
                }
                Memory m = memories.get(nextIterate);
                // as CST, wrap as soon as the end is reached: a member added later starts a new round
                nextIterate = nextIterate + 1 >= n ? 0 : nextIterate + 1;
                return m;
            }
            default:
                throw new IllegalStateException("unknown policy " + policy);
        }
    }

    /** The greatest (or smallest) evaluation, ties drawn uniformly; NaN evaluations never win. */
    private Memory extreme(boolean max) {
        int n = memories.size();
        int first = -1;
        double best = 0;
        int ties = 0;
        for (int i = 0; i < n; i++) {
            double e = eval(memories.get(i));
            if (Double.isNaN(e)) {
                continue;
            }
            if (first < 0 || (max ? e > best : e < best)) {
                best = e;
                first = i;
                ties = 1;
            } else if (e == best) {
                ties++;
            }
        }
        if (first < 0) { // every evaluation is NaN: nothing to prefer
            return memories.get(random.nextInt(n));
        }
        if (ties == 1) {
            return memories.get(first);
        }
        int pick = random.nextInt(ties);
        for (int i = first; i < n; i++) {
            if (eval(memories.get(i)) == best && pick-- == 0) {
                return memories.get(i);
            }
        }
        throw new IllegalStateException("tie count out of step");
    }

    private Memory proportional() {
        double total = 0;
        for (Memory m : memories) {
            total += Math.max(0.0, eval(m));
        }
        if (!(total > 0)) {
            return memories.get(random.nextInt(memories.size()));
        }
        double wheel = random.nextDouble() * total;
        double acc = 0;
        Memory lastPositive = null;
        for (Memory m : memories) {
            double w = Math.max(0.0, eval(m));
            if (w > 0) {
                acc += w;
                lastPositive = m;
                if (wheel < acc) {
                    return m;
                }
            }
        }
        return lastPositive; // rounding put the wheel on the end of the last interval
    }

    private Memory stable() {
        int n = memories.size();
        boolean unchanged = stableChoice != null && stableMembers != null && stableMembers.length == n;
        for (int i = 0; unchanged && i < n; i++) {
            Memory m = memories.get(i);
            // compare bits so that a NaN evaluation counts as unchanged
            unchanged = stableMembers[i] == m
                    && Double.doubleToLongBits(stableEvaluations[i]) == Double.doubleToLongBits(eval(m));
        }
        if (unchanged) {
            return stableChoice;
        }
        Memory pick = policy == Policy.RANDOM_FLAT_STABLE ? memories.get(random.nextInt(n)) : proportional();
        stableMembers = memories.toArray(new Memory[0]);
        stableEvaluations = new double[n];
        for (int i = 0; i < n; i++) {
            stableEvaluations[i] = eval(memories.get(i));
        }
        stableChoice = pick;
        return pick;
    }

    private static double eval(Memory m) {
        Double e = m.getEvaluation();
        return e == null ? 0.0 : e;
    }

    /** @return the information of the memory last chosen by {@link #getI()} or written, or null */
    public synchronized Object getLastI() {
        return last == null ? null : last.getI();
    }

    /** @return the memory last chosen by {@link #getI()} or written, or null */
    public synchronized Memory getLast() {
        return last;
    }

    /**
     * @param index the memory's index
     * @return its information, or null if there is no such index
     */
    public synchronized Object getI(int index) {
        return index >= 0 && index < memories.size() ? memories.get(index).getI() : null;
    }

    /**
     * @param memoryName the memory's name
     * @return the information of the first memory with that name, or null
     */
    public synchronized Object getI(String memoryName) {
        Memory m = getInternalMemory(memoryName);
        return m == null ? null : m.getI();
    }

    /**
     * @param predicate a filter over the memories
     * @return the information of the first memory it accepts, or null
     */
    public synchronized Object getI(Predicate<Memory> predicate) {
        return memories.stream().filter(predicate).findFirst().map(Memory::getI).orElse(null);
    }

    /**
     * @param accumulator reduces the memories to one
     * @return the information of that memory, or null when empty
     */
    public synchronized Object getI(BinaryOperator<Memory> accumulator) {
        Optional<Memory> m = memories.stream().reduce(accumulator);
        return m.map(Memory::getI).orElse(null);
    }

    /**
     * Adds a new memory object holding {@code info}, with evaluation 0.
     *
     * @return the new memory's index
     */
    @Override
    public synchronized int setI(Object info) {
        return setI(info, 0.0);
    }

    /**
     * Adds a new memory object holding {@code info} with {@code evaluation}.
     *
     * @return the new memory's index
     */
    public synchronized int setI(Object info, Double evaluation) {
        MemoryObject mo = newMemoryObject("");
        mo.setEvaluation(evaluation);
        int index = add(mo);
        mo.setI(info);
        return index;
    }

    /**
     * Sets the information of the memory at {@code index}. When that memory is itself a
     * container, the same index is used inside it, as CST does.
     *
     * @param info  the new information
     * @param index the memory's index
     * @throws IndexOutOfBoundsException if there is no such index
     */
    public synchronized void setI(Object info, int index) {
        Memory m = at(index);
        last = m;
        if (m instanceof MemoryContainer) {
            ((MemoryContainer) m).setI(info, index);
        } else {
            m.setI(info);
        }
    }

    /**
     * Sets the information and evaluation of the memory at {@code index}; a nested container is
     * written at the same index, as CST does.
     *
     * @param info       the new information
     * @param evaluation the new evaluation
     * @param index      the memory's index
     * @throws IndexOutOfBoundsException if there is no such index
     */
    public synchronized void setI(Object info, Double evaluation, int index) {
        Memory m = at(index);
        last = m;
        if (m instanceof MemoryContainer) {
            ((MemoryContainer) m).setI(info, evaluation, index);
        } else {
            m.setEvaluation(evaluation);
            m.setI(info);
        }
    }

    /**
     * Sets the information and evaluation of the memory named {@code type} (case-insensitive),
     * creating it when absent: the way each codelet keeps its own slot in a container.
     *
     * @return the memory's index
     */
    public synchronized int setI(Object info, double evaluation, String type) {
        for (int i = 0; i < memories.size(); i++) {
            Memory m = memories.get(i);
            if (m instanceof MemoryObject && type.equalsIgnoreCase(m.getName())) {
                last = m;
                m.setEvaluation(evaluation);
                m.setI(info);
                return i;
            }
        }
        MemoryObject mo = newMemoryObject(type);
        mo.setEvaluation(evaluation);
        int index = add(mo);
        mo.setI(info);
        return index;
    }

    private MemoryObject newMemoryObject(String memoryName) {
        MemoryObject mo = new MemoryObject(memoryName, clock);
        last = mo;
        return mo;
    }

    private Memory at(int index) {
        if (index < 0 || index >= memories.size()) {
            throw new IndexOutOfBoundsException("container '" + name + "' has " + memories.size()
                    + " memories, no index " + index);
        }
        return memories.get(index);
    }

    /** @return the evaluation of the memory last chosen or written, or null */
    @Override
    public synchronized Double getEvaluation() {
        return last == null ? null : last.getEvaluation();
    }

    /** @return the evaluation of the memory at {@code index}, or null if there is no such index */
    public synchronized Double getEvaluation(int index) {
        return index >= 0 && index < memories.size() ? memories.get(index).getEvaluation() : null;
    }

    /** Sets the evaluation of the memory last chosen or written; no effect when there is none. */
    @Override
    public synchronized void setEvaluation(Double evaluation) {
        if (last != null) {
            last.setEvaluation(evaluation);
        }
    }

    /**
     * Sets the evaluation of the memory at {@code index}; a nested container is set at the same
     * index, as CST does.
     *
     * @param evaluation the new evaluation
     * @param index      the memory's index
     * @throws IndexOutOfBoundsException if there is no such index
     */
    public synchronized void setEvaluation(Double evaluation, int index) {
        Memory m = at(index);
        if (m instanceof MemoryContainer) {
            ((MemoryContainer) m).setEvaluation(evaluation, index);
        } else {
            m.setEvaluation(evaluation);
        }
    }

    /**
     * Adds a memory; the container's observers observe it too.
     *
     * @return its index, or -1 for null
     */
    public synchronized int add(Memory memory) {
        if (memory == null) {
            return -1;
        }
        memories.add(memory);
        for (MemoryObserver o : observers) {
            memory.addMemoryObserver(o);
        }
        return memories.size() - 1;
    }

    /** @return a snapshot of the internal memories, in index order */
    public synchronized ArrayList<Memory> getAllMemories() {
        return new ArrayList<>(memories);
    }

    /** @return the memory at {@code index}, or null */
    public synchronized Memory get(int index) {
        return index >= 0 && index < memories.size() ? memories.get(index) : null;
    }

    /** @return the number of internal memories */
    public synchronized int size() {
        return memories.size();
    }

    /** @return the first internal memory named {@code memoryName}, or null */
    public synchronized Memory getInternalMemory(String memoryName) {
        for (Memory m : memories) {
            if (Objects.equals(m.getName(), memoryName)) {
                return m;
            }
        }
        return null;
    }

    /** @return the timestamp of the memory last chosen or written, or null */
    @Override
    public synchronized Long getTimestamp() {
        return last == null ? null : last.getTimestamp();
    }

    /** @return the timestamp of the memory at {@code index}, or null */
    public synchronized Long getTimestamp(int index) {
        return index >= 0 && index < memories.size() ? memories.get(index).getTimestamp() : null;
    }

    @Override
    public String getName() {
        return name;
    }

    @Override
    public void setName(String name) {
        this.name = name;
    }

    @Override
    public Long getId() {
        return id;
    }

    @Override
    public void setId(Long id) {
        this.id = id;
    }

    /** Observes every internal memory, present and future. */
    @Override
    public synchronized void addMemoryObserver(MemoryObserver observer) {
        if (observers.addIfAbsent(Objects.requireNonNull(observer, "observer"))) {
            for (Memory m : memories) {
                m.addMemoryObserver(observer);
            }
        }
    }

    @Override
    public synchronized void removeMemoryObserver(MemoryObserver observer) {
        observers.remove(observer);
        for (Memory m : memories) {
            m.removeMemoryObserver(observer);
        }
    }

    @Override
    public synchronized String toString() {
        List<String> names = new ArrayList<>();
        for (Memory m : memories) {
            names.add(m.getName() + "(E=" + m.getEvaluation() + ")");
        }
        return "MemoryContainer [name=" + name + ", policy=" + policy + ", memories=" + names + "]";
    }
}

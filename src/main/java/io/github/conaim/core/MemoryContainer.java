/*
 * size-limit exemption: this class mirrors CST 1.6's MemoryContainer API one to one (every
 * overload of its indexed and evaluated setters and getters, and all seven policies, with CST's
 * names), so that CST code ports by changing imports.
 */
package io.github.conaim.core;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.BinaryOperator;
import java.util.function.Predicate;
import java.util.random.RandomGenerator;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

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
        /**
         * The greatest evaluation. A tie is drawn uniformly at random once, and that choice is kept
         * until the next write through the container (as CST).
         */
        MAX,
        /** The smallest evaluation; ties drawn and kept as for {@link #MAX}. */
        MIN,
        /** Uniformly at random at every call. */
        RANDOM_FLAT,
        /**
         * Uniformly at random; the choice is kept until the next write through the container (any
         * {@code setI}, {@code setEvaluation} or {@code add}, or a policy change), as CST.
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

    private static final Logger LOG = LoggerFactory.getLogger(MemoryContainer.class);

    private final ArrayList<Memory> memories = new ArrayList<>();
    // the same memories as an array, for the selection's hot loops (both change only in add)
    private Memory[] slots = new Memory[8];
    private int count;
    private final CopyOnWriteArrayList<MemoryObserver> observers = new CopyOnWriteArrayList<>();
    private volatile String name;
    private volatile Long id;
    private volatile Policy policy = Policy.MAX;
    private volatile MindClock clock;
    private volatile boolean strict;
    private boolean warnedIndex;
    private RandomGenerator random = new java.util.Random(DEFAULT_SEED);
    private Memory last;
    private int nextIterate;
    // The choice a tie of MAX/MIN or a stable policy drew; forgotten at every write (CST's randchoice).
    private Memory kept;
    // Scratch of one selection, under the lock: the weights read once, the indices of a tie.
    private double[] evals = new double[8];
    private int[] ties = new int[8];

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

    /**
     * Chooses how an indexed write past the last memory is handled. By default, as CST, it is
     * ignored (and logged at WARN); strict, it throws {@link IndexOutOfBoundsException}. A negative
     * index throws in both modes, as in CST.
     *
     * @param strict true to fail on an index past the end
     */
    public void setStrict(boolean strict) {
        this.strict = strict;
    }

    /** @return whether an indexed write past the end throws (see {@link #setStrict(boolean)}) */
    public boolean isStrict() {
        return strict;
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

    /** @param policy the new choice policy; a kept random choice is forgotten */
    public synchronized void setPolicy(Policy policy) {
        this.policy = Objects.requireNonNull(policy, "policy");
        kept = null;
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
        int n = count;
        if (n == 0) {
            return null;
        }
        switch (policy) {
            case MAX:
                return extreme(n, true);
            case MIN:
                return extreme(n, false);
            case RANDOM_FLAT:
                return slots[random.nextInt(n)];
            case RANDOM_PROPORTIONAL:
                return proportional(n);
            case RANDOM_FLAT_STABLE:
                if (kept == null) {
                    kept = slots[random.nextInt(n)];
                }
                return kept;
            case RANDOM_PROPORTIONAL_STABLE:
                if (kept == null) {
                    kept = proportional(n);
                }
                return kept;
            case ITERATE: {
                if (nextIterate >= n) {
                    nextIterate = 0;
                }
                Memory m = slots[nextIterate];
                // as CST, wrap as soon as the end is reached: a member added later starts a new round
                nextIterate = nextIterate + 1 >= n ? 0 : nextIterate + 1;
                return m;
            }
            default:
                throw new IllegalStateException("unknown policy " + policy);
        }
    }

    /** A member's evaluation, read once; null counts as 0. */
    private static double evalOf(Memory m) {
        Double v = m.getEvaluation();
        return v == null ? 0.0 : v;
    }

    /**
     * The greatest (or smallest) evaluation; NaN evaluations never win. Each member's evaluation
     * is read once (members' setters do not take this container's lock), and the indices of the
     * tied ones are collected in the same pass. A tie is drawn uniformly and the drawn memory kept
     * while it stays among the tied ones and no write comes through the container.
     */
    private Memory extreme(int n, boolean max) {
        Memory[] s = slots;
        int[] tied = ties;
        if (tied.length < n) {
            tied = new int[Math.max(n, 2 * tied.length)];
            ties = tied;
        }
        int nTied = 0;
        double best = 0;
        if (max) {
            for (int i = 0; i < n; i++) {
                double v = evalOf(s[i]);
                if (nTied == 0 ? v == v : v > best) { // v == v: not NaN
                    best = v;
                    tied[0] = i;
                    nTied = 1;
                } else if (v == best && nTied > 0) {
                    tied[nTied++] = i;
                }
            }
        } else {
            for (int i = 0; i < n; i++) {
                double v = evalOf(s[i]);
                if (nTied == 0 ? v == v : v < best) {
                    best = v;
                    tied[0] = i;
                    nTied = 1;
                } else if (v == best && nTied > 0) {
                    tied[nTied++] = i;
                }
            }
        }
        if (nTied == 1) {
            return s[tied[0]];
        }
        Memory k = kept;
        if (nTied == 0) { // every evaluation is NaN: nothing to prefer, draw among all
            if (k == null || !memories.contains(k)) {
                k = s[random.nextInt(n)];
                kept = k;
            }
            return k;
        }
        if (k != null) {
            for (int j = 0; j < nTied; j++) {
                if (s[tied[j]] == k) {
                    return k;
                }
            }
        }
        k = s[tied[random.nextInt(nTied)]];
        kept = k;
        return k;
    }

    private Memory proportional(int n) {
        Memory[] s = slots;
        double[] e = evals;
        if (e.length < n) {
            e = new double[Math.max(n, 2 * e.length)];
            evals = e;
        }
        double total = 0;
        for (int i = 0; i < n; i++) {
            double w = Math.max(0.0, evalOf(s[i])); // read once; negative evaluations weigh nothing
            e[i] = w;
            total += w;
        }
        if (!(total > 0)) {
            return s[random.nextInt(n)];
        }
        double wheel = random.nextDouble() * total;
        double acc = 0;
        int lastPositive = -1;
        for (int i = 0; i < n; i++) {
            double w = e[i];
            if (w > 0) {
                acc += w;
                lastPositive = i;
                if (wheel < acc) {
                    return slots[i];
                }
            }
        }
        return slots[lastPositive]; // rounding put the wheel on the end of the last interval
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
    public int setI(Object info) {
        return setI(info, 0.0);
    }

    /**
     * Adds a new memory object holding {@code info} with {@code evaluation}.
     *
     * @return the new memory's index
     */
    public int setI(Object info, Double evaluation) {
        MemoryObject mo = new MemoryObject("", clock);
        mo.setEvaluation(evaluation);
        mo.setI(info); // before it is published: no reader ever sees it empty, and it has no observer yet
        int index;
        synchronized (this) {
            index = addLocked(mo); // forgets a kept choice and makes mo the last
        }
        tellObservers(); // outside the container's monitor
        return index;
    }

    /**
     * Under the container's monitor: forgets a kept random choice and picks the memory at
     * {@code index} as the last one written.
     *
     * @return the memory, or null for an index past the end (not strict)
     */
    private synchronized Memory target(int index) {
        kept = null;
        Memory m = at(index);
        if (m != null) {
            last = m;
        }
        return m;
    }

    /**
     * Sets the information of the memory at {@code index}. When that memory is itself a
     * container, the same index is used inside it, as CST does. A kept random choice is forgotten.
     * An index past the end is ignored as in CST (logged at WARN), or throws when
     * {@link #setStrict(boolean) strict}.
     *
     * @param info  the new information
     * @param index the memory's index
     * @throws IndexOutOfBoundsException if {@code index} is negative, or past the end when strict
     */
    public void setI(Object info, int index) {
        Memory m = target(index);
        if (m == null) {
            return;
        }
        // observers are told outside the container's monitor
        if (m instanceof MemoryContainer) {
            ((MemoryContainer) m).setI(info, index);
        } else {
            m.setI(info);
        }
    }

    /**
     * Sets the information and evaluation of the memory at {@code index}; a nested container is
     * written at the same index, as CST does. Out-of-range indices as {@link #setI(Object, int)}.
     *
     * @param info       the new information
     * @param evaluation the new evaluation
     * @param index      the memory's index
     * @throws IndexOutOfBoundsException if {@code index} is negative, or past the end when strict
     */
    public void setI(Object info, Double evaluation, int index) {
        Memory m = target(index);
        if (m == null) {
            return;
        }
        // observers are told outside the container's monitor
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
    public int setI(Object info, double evaluation, String type) {
        Memory m = null;
        int index = -1;
        boolean added = false;
        synchronized (this) {
            kept = null;
            for (int i = 0; i < memories.size() && m == null; i++) {
                Memory c = memories.get(i);
                if (c instanceof MemoryObject && type.equalsIgnoreCase(c.getName())) {
                    last = c;
                    m = c;
                    index = i;
                }
            }
            if (m == null) {
                // a new memory holds its information before it is published, so that no reader
                // ever sees it empty; it has no observer until it is added
                MemoryObject mo = new MemoryObject(type, clock);
                mo.setEvaluation(evaluation);
                mo.setI(info);
                index = addLocked(mo);
                m = mo;
                added = true;
            } else {
                m.setEvaluation(evaluation);
            }
        }
        if (added) {
            tellObservers(); // outside the container's monitor
        } else {
            m.setI(info); // observers are told outside the container's monitor
        }
        return index;
    }

    /** Tells the container's observers of a write, as a memory's own write tells its observers. */
    private void tellObservers() {
        for (MemoryObserver o : observers) {
            o.notifyCodelet();
        }
    }

    /** @return the memory at {@code index}, or null for an index past the end (lenient mode) */
    private Memory at(int index) {
        int n = count;
        if (index >= 0 && index < n) {
            return slots[index];
        }
        String msg = "container '" + name + "' has " + n + " memories, no index " + index;
        if (index < 0 || strict) {
            throw new IndexOutOfBoundsException(msg);
        }
        if (!warnedIndex) {
            warnedIndex = true;
            LOG.warn("{}: the write is ignored, as in CST (setStrict(true) makes it throw)", msg);
        } else {
            LOG.debug("{}: write ignored", msg);
        }
        return null;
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
        kept = null;
        if (last != null) {
            last.setEvaluation(evaluation);
        }
    }

    /**
     * Sets the evaluation of the memory at {@code index}; a nested container is set at the same
     * index, as CST does. Out-of-range indices as {@link #setI(Object, int)}.
     *
     * @param evaluation the new evaluation
     * @param index      the memory's index
     * @throws IndexOutOfBoundsException if {@code index} is negative, or past the end when strict
     */
    public synchronized void setEvaluation(Double evaluation, int index) {
        kept = null;
        Memory m = at(index);
        if (m == null) {
            return;
        }
        if (m instanceof MemoryContainer) {
            ((MemoryContainer) m).setEvaluation(evaluation, index);
        } else {
            m.setEvaluation(evaluation);
        }
    }

    /**
     * Adds a memory, which becomes {@link #getLast()} as in CST; the container's observers observe
     * it too.
     *
     * @return its index, or -1 for null
     */
    public int add(Memory memory) {
        if (memory == null) {
            return -1;
        }
        requireNotInside(memory);
        synchronized (this) {
            return addLocked(memory);
        }
    }

    /**
     * A container cannot contain itself, directly or through containers inside it: reading it
     * would never end.
     *
     * @throws IllegalArgumentException naming both containers
     */
    private void requireNotInside(Memory memory) {
        if (!(memory instanceof MemoryContainer)) {
            return;
        }
        java.util.Set<Memory> seen = java.util.Collections.newSetFromMap(new java.util.IdentityHashMap<>());
        java.util.ArrayDeque<MemoryContainer> todo = new java.util.ArrayDeque<>();
        todo.add((MemoryContainer) memory);
        while (!todo.isEmpty()) {
            MemoryContainer c = todo.poll();
            if (c == this) {
                throw new IllegalArgumentException("container '" + getName() + "' cannot contain "
                        + (memory == this ? "itself" : "container '" + memory.getName() + "', which contains it"));
            }
            if (seen.add(c)) {
                for (Memory m : c.getAllMemories()) {
                    if (m instanceof MemoryContainer mc) {
                        todo.add(mc);
                    }
                }
            }
        }
    }

    private int addLocked(Memory memory) {
        kept = null;
        last = memory;
        memories.add(memory);
        if (count == slots.length) {
            slots = Arrays.copyOf(slots, Math.max(8, 2 * count));
        }
        slots[count++] = memory;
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

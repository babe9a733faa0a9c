/*
 * size-limit exemption: this class mirrors CST 1.6's Codelet API one to one (its fields, accessors,
 * thresholds, timing and the threaded loop, with CST's names), so that CST code ports by changing
 * imports; split over classes it would no longer read as CST's.
 */
package io.github.conaim.core;

import java.util.AbstractList;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import java.util.Objects;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.locks.Condition;
import java.util.concurrent.locks.Lock;
import java.util.concurrent.locks.ReentrantLock;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * CST's codelet: a small, specialised process that reads its input memories, computes an
 * activation and, when the activation reaches its threshold, acts ({@link #proc()}), writing its
 * output memories.
 *
 * <p>It runs in one of two ways. Threaded, as CST: {@link #start()} gives it its own thread that
 * runs it every {@link #getTimeStep()} ms (or, for a publish-subscribe codelet, whenever an input
 * changes). Stepped: a {@link Mind} runs it once per cognitive cycle, with no thread at all.
 */
public abstract class Codelet implements Runnable, MemoryObserver {

    private static final Logger LOG = LoggerFactory.getLogger(Codelet.class);

    /** CST's default period of the threaded loop, ms. */
    public static final long DEFAULT_TIME_STEP = 300L;

    // CST's protected fields: CST subclasses read and write them directly. The lists start as
    // this codelet's own thread-safe live lists; setInputs and its twins store the caller's list
    // itself, as CST does (see setStrict for the copying alternative).
    /** The activation, in [0, 1] when set through {@link #setActivation(double)}. */
    protected volatile double activation;
    /** The threshold; the codelet acts when activation ≥ threshold. */
    protected volatile double threshold;
    /** The input memories (CST's field; may be null after {@code setInputs(null)}). */
    protected volatile List<Memory> inputs = new MemoryListView(Kind.INPUT);
    /** The output memories (CST's field; may be null after {@code setOutputs(null)}). */
    protected volatile List<Memory> outputs = new MemoryListView(Kind.OUTPUT);
    /** The broadcast memories (CST's field; may be null after {@code setBroadcast(null)}). */
    protected volatile List<Memory> broadcast = new MemoryListView(Kind.BROADCAST);
    /** Whether the codelet runs repeatedly (true) or once. */
    protected volatile boolean loop = true;
    /** Whether the codelet runs on changes of its inputs only (publish-subscribe). */
    protected volatile boolean isMemoryObserver;
    /** The period of the threaded loop, ms. */
    protected volatile long timeStep = DEFAULT_TIME_STEP;
    /** The codelet's name. */
    protected volatile String name = defaultName(getClass());
    /** CST's lock for {@link #impendingAccess(Codelet)}; not used by the core itself. */
    public volatile Lock lock = new ReentrantLock();

    private volatile boolean enabled = true;
    private volatile MindClock mindClock = SystemClock.INSTANCE;
    private volatile boolean strict;
    private volatile boolean profiling;
    // loop was cleared by stop() (as CST); start() gives it back so that a restart loops again
    private volatile boolean loopClearedByStop;

    // writes to observed memories not yet served: the threaded loop serves them one run each, in
    // order (CST: every write runs the observer); a stepped cycle serves them all with one run
    private final AtomicLong triggers = new AtomicLong();
    private final AtomicLong failures = new AtomicLong();
    private volatile Throwable lastFailure;
    private final FailureLog failureLog = new FailureLog();
    private boolean accessed;
    private boolean ranOnce;
    // CST's enable_count: (type, index) lookups that missed since the last run; a run that finds
    // it non-zero after accessMemoryObjects() does not go on to calculateActivation() and proc().
    private final AtomicInteger enableCount = new AtomicInteger();
    // enabled was cleared by a missed lookup (CST), not by setEnabled(false): the codelet keeps
    // being run so that the lookup is retried, and a later hit enables it again.
    private volatile boolean missDisabled;
    private boolean missWarned;
    private boolean nullWarned;

    private final ReentrantLock runnerLock = new ReentrantLock();
    private final Condition wake = runnerLock.newCondition();
    private volatile boolean running;
    private volatile Thread thread;

    /** Binds the input and output memories this codelet needs; called before its first run. */
    public abstract void accessMemoryObjects();

    /** Computes the activation from the inputs; call {@link #setActivation(double)}. */
    public abstract void calculateActivation();

    /** The codelet's action; runs when activation ≥ threshold. */
    public abstract void proc();

    // ---------------------------------------------------------------- running

    /**
     * One run as a stepped mind makes it: {@link #accessMemoryObjects()} on first use, then
     * {@link #calculateActivation()}, then {@link #proc()} when activation ≥ threshold. If a
     * {@link #getInput(String, int)} or {@link #getOutput(String, int)} lookup missed while
     * accessing, the run stops there and the access is retried at the next run (as CST).
     */
    final void runStepped() {
        if (!accessed) {
            enableCount.set(0);
            accessMemoryObjects();
            if (!accessOk()) {
                return;
            }
            accessed = true;
        } else if (enableCount.get() != 0) { // read first: a volatile write per run would cost the cycle
            enableCount.set(0); // a miss outside the first access does not skip a stepped run
        }
        calculateActivation();
        if (activation >= threshold) {
            proc();
        }
        ranOnce = true;
    }

    /**
     * One run of the threaded loop: as CST, memories are re-accessed every time, and a lookup
     * that missed since the last run (in accessMemoryObjects() or elsewhere) skips this one.
     */
    private boolean runThreaded() {
        accessMemoryObjects();
        if (!accessOk()) {
            return false;
        }
        accessed = true;
        calculateActivation();
        if (activation >= threshold) {
            proc();
        }
        ranOnce = true;
        return true;
    }

    /** @return false when a required memory was not found; the run must not go on */
    private boolean accessOk() {
        int missed = enableCount.getAndSet(0);
        if (missed == 0) {
            return true;
        }
        if (!missWarned) {
            missWarned = true;
            LOG.warn("codelet '{}' could not find {} memory(ies) it needs; it will not act until they exist",
                    name, missed);
        } else {
            LOG.debug("codelet '{}' still misses {} memory(ies)", name, missed);
        }
        return false;
    }

    /** CST: a (type, index) lookup enables the codelet when it finds, disables it when it misses. */
    private void noteLookup(boolean found) {
        if (found) {
            if (missDisabled) {
                missDisabled = false;
                enabled = true;
            }
        } else {
            enabled = false;
            missDisabled = true;
            enableCount.incrementAndGet();
        }
    }

    /** @return whether the loop would run: enabled, or disabled only by a missed lookup */
    private boolean runnable() {
        return enabled || missDisabled;
    }

    /** @return whether a stepped mind should run this codelet in the current cycle */
    final boolean dueInStep() {
        if (!runnable() || (!loop && !loopClearedByStop && ranOnce)) {
            return false;
        }
        return !isMemoryObserver || triggers.getAndSet(0) > 0;
    }

    /**
     * Starts this codelet's own thread (threaded mode); no effect if it is running. After a
     * {@link #stop()}, a new thread is started; the old one ends after its current run.
     */
    public synchronized void start() {
        if (loopClearedByStop) {
            loopClearedByStop = false;
            loop = true;
        }
        if (running) {
            return;
        }
        running = true;
        Thread t = new Thread(this::threadLoop, "codelet-" + name);
        t.setDaemon(true);
        thread = t;
        t.start();
    }

    /**
     * Same as {@link #start()}: CST's codelet is a {@code Runnable} whose {@code run()} starts its
     * timed loop. A thread made with {@code new Thread(codelet)} thus starts the codelet's own
     * thread and ends.
     */
    @Override
    public void run() {
        start();
    }

    /**
     * Asks this codelet's thread to stop and wakes it; returns at once. As in CST the loop flag
     * is cleared ({@link #isLoop()} answers false); a later {@link #start()} sets it again.
     */
    public synchronized void stop() {
        if (loop) {
            loop = false;
            loopClearedByStop = true;
        }
        running = false;
        signal();
        Thread t = thread;
        if (t != null) {
            t.interrupt();
        }
    }

    /**
     * Waits for this codelet's thread to end after {@link #stop()}.
     *
     * @param millis the longest wait
     * @return true if the thread has ended
     */
    public boolean join(long millis) throws InterruptedException {
        Thread t = thread;
        if (t == null) {
            return true;
        }
        t.join(Math.max(1, millis));
        return !t.isAlive();
    }

    /** @return whether the thread of the threaded mode is running */
    public boolean isRunning() {
        Thread t = thread;
        return running && t != null && t.isAlive();
    }

    /** @return whether a thread of the threaded mode is still alive: after a stop, until its run ends */
    boolean threadAlive() {
        Thread t = thread;
        return t != null && t.isAlive();
    }

    /** @return whether the calling thread is this codelet's current, running thread */
    private boolean active() {
        return running && thread == Thread.currentThread();
    }

    private void threadLoop() {
        while (active()) {
            boolean missed = false;
            if (runnable() && (!isMemoryObserver || takeTrigger())) {
                boolean ran;
                try {
                    ran = runThreaded();
                } catch (VirtualMachineError e) {
                    throw e;
                } catch (Throwable e) { // a failing codelet must not kill the mind
                    recordFailure(e);
                    ran = true;
                }
                missed = !ran;
                if (ran && !loop) {
                    break;
                }
            }
            if (!awaitNext(!runnable() || missed)) {
                break;
            }
        }
        failureLog.flush(name);
        synchronized (this) {
            if (thread == Thread.currentThread()) { // a restart may already own the flag
                running = false;
            }
        }
    }

    /**
     * Waits for the next period, or, for a publish-subscribe codelet, for the next notification.
     * A disabled publish-subscribe codelet, or one still missing a memory, waits a period instead,
     * so that a pending notification cannot make it spin.
     *
     * @param periodic wait one period even if this is a publish-subscribe codelet
     * @return false when the codelet was stopped meanwhile
     */
    private boolean awaitNext(boolean periodic) {
        runnerLock.lock();
        try {
            if (isMemoryObserver && !periodic) {
                while (active() && isMemoryObserver && triggers.get() == 0) {
                    wake.await();
                }
            } else if (timeStep == 0) {
                Thread.yield(); // CST: a time step of 0 runs the codelet continuously
            } else {
                long nanos = TimeUnit.MILLISECONDS.toNanos(timeStep);
                while (active() && nanos > 0) {
                    nanos = wake.awaitNanos(nanos);
                }
            }
            return active();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return false;
        } finally {
            runnerLock.unlock();
        }
    }

    private void signal() {
        runnerLock.lock();
        try {
            wake.signalAll();
        } finally {
            runnerLock.unlock();
        }
    }

    /** Counts a failure of the threaded loop and reports it, rate-limited (see {@link FailureLog}). */
    void recordFailure(Throwable e) {
        long n = failures.incrementAndGet();
        lastFailure = e;
        failureLog.failed(name, n, e);
    }

    /** @return the reporter of this codelet's failures (package-private, for tests) */
    FailureLog failureLog() {
        return failureLog;
    }

    /** @return true if a write was waiting for its run, which is now taken */
    private boolean takeTrigger() {
        long n;
        do {
            n = triggers.get();
            if (n == 0) {
                return false;
            }
        } while (!triggers.compareAndSet(n, n - 1));
        return true;
    }

    /**
     * Called by observed inputs: schedules a publish-subscribe run. In threaded mode every call
     * is one run, on this codelet's thread, as CST runs its observer once per write (calls made
     * before {@link #start()} are served when it starts); a stepped cycle serves all the calls
     * since the codelet's last run with one run.
     */
    @Override
    public void notifyCodelet() {
        triggers.incrementAndGet();
        if (running) {
            signal();
        }
    }

    /** @return how many times this codelet threw in threaded mode */
    public long getFailureCount() {
        return failures.get();
    }

    /** @return the last exception thrown in threaded mode, or null */
    public Throwable getLastFailure() {
        return lastFailure;
    }

    // ---------------------------------------------------------------- publish-subscribe

    /**
     * Publish-subscribe: when true, the codelet runs only after one of its input or broadcast
     * memories changed, instead of every period (threaded) or every cycle (stepped). Threaded, as
     * in CST, each write to an observed memory runs it once (on its own thread, in the order of
     * the writes, none merged). A stepped mind runs it once in the cycle in which the change
     * happened if it comes later in the cycle's order than the writer, else in the next cycle,
     * however many writes there were.
     *
     * @param observe true to run on changes only
     */
    public synchronized void setIsMemoryObserver(boolean observe) {
        if (observe == isMemoryObserver) {
            return;
        }
        isMemoryObserver = observe;
        for (Memory m : each(inputs)) {
            observe(m, observe);
        }
        for (Memory m : each(broadcast)) {
            observe(m, observe);
        }
        if (!observe) {
            triggers.set(0);
        }
        signal(); // a running thread re-evaluates how it waits
    }

    /**
     * Same as {@link #setIsMemoryObserver(boolean)} (CST's newer name).
     *
     * @param observe true to run on changes only
     */
    public void setPublishSubscribe(boolean observe) {
        setIsMemoryObserver(observe);
    }

    /** @return whether the codelet runs on input changes */
    public boolean getIsMemoryObserver() {
        return isMemoryObserver;
    }

    /** @return whether the codelet runs on input changes (CST's newer name) */
    public boolean isPublishSubscribe() {
        return isMemoryObserver;
    }

    private void observe(Memory m, boolean on) {
        if (m == null) {
            return;
        }
        if (on) {
            m.addMemoryObserver(this);
        } else {
            m.removeMemoryObserver(this);
        }
    }

    // ---------------------------------------------------------------- inputs, outputs, broadcast

    /**
     * The input memories: the {@link #inputs} list itself, live as in CST. The codelet's own list
     * (used until {@code setInputs} gives another) keeps publish-subscribe registration in step
     * with changes made through it, and its iterators walk a snapshot, so iterating while another
     * thread changes the inputs is safe.
     *
     * @return the live list of inputs (null after {@code setInputs(null)}, as CST)
     */
    public List<Memory> getInputs() {
        return inputs;
    }

    /**
     * Replaces the inputs. As in CST the list itself is stored, so later changes to it are
     * changes to the inputs, and null is accepted (an empty input list; logged at WARN). When
     * {@link #setStrict(boolean) strict}, null is rejected and the list is copied into a list of
     * this codelet's own.
     *
     * @param memories the new inputs
     * @throws NullPointerException if strict and {@code memories} is null
     */
    public synchronized void setInputs(List<Memory> memories) {
        List<Memory> old = inputs;
        inputs = adopt(memories, Kind.INPUT);
        reobserve(old);
    }

    /** @param memory a new input; observed if this is a publish-subscribe codelet */
    public synchronized void addInput(Memory memory) {
        Objects.requireNonNull(memory, "memory");
        List<Memory> l = inputs;
        if (l == null) {
            inputs = l = new MemoryListView(Kind.INPUT);
        }
        l.add(memory);
        if (isMemoryObserver) {
            memory.addMemoryObserver(this);
        }
    }

    /** @param memories new inputs */
    public synchronized void addInputs(List<Memory> memories) {
        for (Memory m : memories) {
            addInput(m);
        }
    }

    /** @param memory the input to remove (its first occurrence) */
    public synchronized void removesInput(Memory memory) {
        List<Memory> l = inputs;
        if (l != null && l.remove(memory)) {
            unobserveIfUnused(memory);
        }
    }

    /** @param memories the inputs to remove (every occurrence of each) */
    public synchronized void removeFromInput(List<Memory> memories) {
        List<Memory> gone = new ArrayList<>(memories);
        List<Memory> l = inputs;
        if (l != null && l.removeAll(gone)) {
            for (Memory m : gone) {
                unobserveIfUnused(m);
            }
        }
    }

    private void unobserveIfUnused(Memory memory) {
        if (isMemoryObserver && memory != null && !contains(inputs, memory) && !contains(broadcast, memory)) {
            memory.removeMemoryObserver(this);
        }
    }

    /** After the inputs or broadcast list was replaced: observe what is new, forget what is gone. */
    private void reobserve(List<Memory> old) {
        if (!isMemoryObserver) {
            return;
        }
        for (Memory m : each(old)) {
            unobserveIfUnused(m);
        }
        for (Memory m : each(inputs)) {
            observe(m, true);
        }
        for (Memory m : each(broadcast)) {
            observe(m, true);
        }
    }

    private static boolean contains(List<Memory> list, Memory m) {
        return list != null && list.contains(m);
    }

    private static List<Memory> each(List<Memory> list) {
        return list == null ? List.of() : list;
    }

    /** The list a setter stores: the caller's (CST) or, strict, a copy of our own. */
    private List<Memory> adopt(List<Memory> given, Kind kind) {
        String what = kind.name().toLowerCase(java.util.Locale.ROOT);
        if (given == null) {
            if (strict) {
                throw new NullPointerException("codelet '" + name + "': the " + what + " list must not be null");
            }
            if (!nullWarned) {
                nullWarned = true;
                LOG.warn("codelet '{}': a null {} list, taken as empty as in CST (setStrict(true) rejects it)",
                        name, what);
            }
            return null;
        }
        if (!strict) {
            return given;
        }
        MemoryListView own = new MemoryListView(kind);
        for (Memory m : given) {
            own.list.add(Objects.requireNonNull(m, "memory"));
        }
        return own;
    }

    /**
     * Chooses how the list setters treat their argument. By default, as CST, {@code setInputs},
     * {@code setOutputs} and {@code setBroadcast} store the given list itself and accept null
     * (logged at WARN). Strict, they reject null and copy the list into one of the codelet's own
     * (thread-safe, with publish-subscribe registration kept in step).
     *
     * @param strict true for the stricter behaviour
     */
    public void setStrict(boolean strict) {
        this.strict = strict;
    }

    /** @return whether the list setters are strict (see {@link #setStrict(boolean)}) */
    public boolean isStrict() {
        return strict;
    }

    /** @return the live list of outputs (see {@link #getInputs()}) */
    public List<Memory> getOutputs() {
        return outputs;
    }

    /**
     * Replaces the outputs, as {@link #setInputs(List)}: the list itself is stored, null accepted.
     *
     * @param memories the new outputs
     * @throws NullPointerException if strict and {@code memories} is null
     */
    public synchronized void setOutputs(List<Memory> memories) {
        outputs = adopt(memories, Kind.OUTPUT);
    }

    /** @param memory a new output */
    public synchronized void addOutput(Memory memory) {
        Objects.requireNonNull(memory, "memory");
        List<Memory> l = outputs;
        if (l == null) {
            outputs = l = new MemoryListView(Kind.OUTPUT);
        }
        l.add(memory);
    }

    /** @param memories new outputs */
    public synchronized void addOutputs(List<Memory> memories) {
        for (Memory m : memories) {
            addOutput(m);
        }
    }

    /** @param memory the output to remove (its first occurrence) */
    public synchronized void removesOutput(Memory memory) {
        List<Memory> l = outputs;
        if (l != null) {
            l.remove(memory);
        }
    }

    /** @param memories the outputs to remove (every occurrence of each) */
    public synchronized void removeFromOutput(List<Memory> memories) {
        List<Memory> l = outputs;
        if (l != null) {
            l.removeAll(new ArrayList<>(memories));
        }
    }

    /** @return the live list of broadcast memories (see {@link #getInputs()}) */
    public List<Memory> getBroadcast() {
        return broadcast;
    }

    /**
     * Replaces the broadcast list, as {@link #setInputs(List)}: the list itself is stored, null
     * accepted.
     *
     * @param memories the new broadcast memories
     * @throws NullPointerException if strict and {@code memories} is null
     */
    public synchronized void setBroadcast(List<Memory> memories) {
        List<Memory> old = broadcast;
        broadcast = adopt(memories, Kind.BROADCAST);
        reobserve(old);
    }

    /** @param memory a new broadcast memory; observed if this is a publish-subscribe codelet */
    public synchronized void addBroadcast(Memory memory) {
        Objects.requireNonNull(memory, "memory");
        List<Memory> l = broadcast;
        if (l == null) {
            broadcast = l = new MemoryListView(Kind.BROADCAST);
        }
        l.add(memory);
        if (isMemoryObserver) {
            memory.addMemoryObserver(this);
        }
    }

    /** @param memories new broadcast memories */
    public synchronized void addBroadcasts(List<Memory> memories) {
        for (Memory m : memories) {
            addBroadcast(m);
        }
    }

    /** @param memory the broadcast memory to remove (its first occurrence) */
    public synchronized void removesBroadcast(Memory memory) {
        List<Memory> l = broadcast;
        if (l != null && l.remove(memory)) {
            unobserveIfUnused(memory);
        }
    }

    /** @param memories the broadcast memories to remove (every occurrence of each) */
    public synchronized void removeFromBroadcast(List<Memory> memories) {
        List<Memory> gone = new ArrayList<>(memories);
        List<Memory> l = broadcast;
        if (l != null && l.removeAll(gone)) {
            for (Memory m : gone) {
                unobserveIfUnused(m);
            }
        }
    }

    /**
     * @param name a memory name, compared ignoring case (as CST)
     * @return the first input with that name, or null
     */
    public Memory getInput(String name) {
        return byName(inputs, name, 0);
    }

    /**
     * The {@code index}-th input named {@code type}. As in CST, a miss disables the codelet
     * ({@link #getEnabled()} answers false) and the next run does not go on from
     * {@link #accessMemoryObjects()} to {@link #calculateActivation()} and {@link #proc()}; the
     * codelet is still run so that the lookup is retried, and a later hit enables it again.
     *
     * @param type  the memories' name, compared ignoring case
     * @param index which of the inputs of that name, 0-based
     * @return that input, or null
     */
    public Memory getInput(String type, int index) {
        Memory m = byName(inputs, type, index);
        noteLookup(m != null);
        return m;
    }

    /**
     * The first input named {@code name}, for a codelet that cannot run without it. Unlike
     * {@link #getInput(String, int)}, a miss does not disable the codelet: it is an error of the
     * wiring, reported at once in the one message every library codelet uses.
     *
     * @param name the memory's name, compared ignoring case
     * @return that input
     * @throws IllegalStateException "codelet 'C' needs an input memory named 'N'" if there is none
     */
    protected Memory requireInput(String name) {
        return require(getInput(name), "input", name, Memory.class);
    }

    /**
     * As {@link #requireInput(String)}, for an input that must be of a given kind (e.g. a
     * {@link MemoryContainer}).
     *
     * @param name the memory's name, compared ignoring case
     * @param type the kind of memory it must be
     * @param <M>  that kind
     * @return that input
     * @throws IllegalStateException if there is none, or it is of another kind
     */
    protected <M extends Memory> M requireInput(String name, Class<M> type) {
        return require(getInput(name), "input", name, type);
    }

    /**
     * The first output named {@code name}, for a codelet that cannot run without it (see
     * {@link #requireInput(String)}).
     *
     * @param name the memory's name, compared ignoring case
     * @return that output
     * @throws IllegalStateException "codelet 'C' needs an output memory named 'N'" if there is none
     */
    protected Memory requireOutput(String name) {
        return require(getOutput(name), "output", name, Memory.class);
    }

    /**
     * As {@link #requireOutput(String)}, for an output that must be of a given kind.
     *
     * @param name the memory's name, compared ignoring case
     * @param type the kind of memory it must be
     * @param <M>  that kind
     * @return that output
     * @throws IllegalStateException if there is none, or it is of another kind
     */
    protected <M extends Memory> M requireOutput(String name, Class<M> type) {
        return require(getOutput(name), "output", name, type);
    }

    private <M extends Memory> M require(Memory m, String kind, String memoryName, Class<M> type) {
        if (m == null || !type.isInstance(m)) {
            String what = type == Memory.class ? "" : " (a " + type.getSimpleName() + ")";
            throw new IllegalStateException("codelet '" + name + "' needs an " + kind + " memory named '" + memoryName
                    + "'" + what + (m == null ? "" : ", got a " + m.getClass().getSimpleName()));
        }
        return type.cast(m);
    }

    /**
     * @param type a memory name, compared ignoring case
     * @return every input with that name, in order
     */
    public ArrayList<Memory> getInputsOfType(String type) {
        return ofType(inputs, type);
    }

    /**
     * @param name a memory name, compared ignoring case
     * @return the first output with that name, or null
     */
    public Memory getOutput(String name) {
        return byName(outputs, name, 0);
    }

    /**
     * The {@code index}-th output named {@code type}; a miss disables the codelet and skips its
     * next run, as for {@link #getInput(String, int)}.
     *
     * @param type  the memories' name, compared ignoring case
     * @param index which of the outputs of that name, 0-based
     * @return that output, or null
     */
    public Memory getOutput(String type, int index) {
        Memory m = byName(outputs, type, index);
        noteLookup(m != null);
        return m;
    }

    /**
     * @param type a memory name, compared ignoring case
     * @return every output with that name, in order
     */
    public ArrayList<Memory> getOutputsOfType(String type) {
        return ofType(outputs, type);
    }

    /**
     * @param name a memory name, compared ignoring case
     * @return the first broadcast memory with that name, or null
     */
    public Memory getBroadcast(String name) {
        return byName(broadcast, name, 0);
    }

    /**
     * @param type  a memory name, compared ignoring case
     * @param index which of the broadcast memories of that name, 0-based
     * @return that broadcast memory, or null
     */
    public Memory getBroadcast(String type, int index) {
        return byName(broadcast, type, index);
    }

    private static boolean named(Memory m, String name) {
        if (m == null) {
            return false;
        }
        String n = m.getName();
        return n != null && n.equalsIgnoreCase(name);
    }

    private static Memory byName(List<Memory> list, String name, int index) {
        if (list == null || name == null || index < 0) {
            return null;
        }
        int seen = 0;
        for (Memory m : list) {
            if (named(m, name) && seen++ == index) {
                return m;
            }
        }
        return null;
    }

    private static ArrayList<Memory> ofType(List<Memory> list, String type) {
        ArrayList<Memory> out = new ArrayList<>();
        if (list == null || type == null) {
            return out;
        }
        for (Memory m : list) {
            if (named(m, type)) {
                out.add(m);
            }
        }
        return out;
    }

    /** Which list a {@link MemoryListView} shows. */
    private enum Kind { INPUT, OUTPUT, BROADCAST }

    /**
     * CST hands out its lists themselves; this view gives the same freedom (add, remove, set)
     * while keeping the observer registration right and the storage thread-safe.
     */
    private final class MemoryListView extends AbstractList<Memory> {

        private final Kind kind;
        final CopyOnWriteArrayList<Memory> list = new CopyOnWriteArrayList<>();

        MemoryListView(Kind kind) {
            this.kind = kind;
        }

        @Override
        public Memory get(int index) {
            return list.get(index);
        }

        @Override
        public int size() {
            return list.size();
        }

        @Override
        public void add(int index, Memory m) {
            Objects.requireNonNull(m, "memory");
            synchronized (Codelet.this) {
                list.add(index, m);
                if (kind != Kind.OUTPUT && isMemoryObserver) {
                    m.addMemoryObserver(Codelet.this);
                }
            }
        }

        @Override
        public Memory set(int index, Memory m) {
            Objects.requireNonNull(m, "memory");
            synchronized (Codelet.this) {
                Memory old = list.set(index, m);
                if (kind != Kind.OUTPUT) {
                    if (isMemoryObserver) {
                        m.addMemoryObserver(Codelet.this);
                    }
                    unobserveIfUnused(old);
                }
                return old;
            }
        }

        @Override
        public boolean remove(Object o) {
            synchronized (Codelet.this) {
                boolean removed = list.remove(o);
                if (removed && kind != Kind.OUTPUT) {
                    unobserveIfUnused((Memory) o);
                }
                return removed;
            }
        }

        @Override
        public Memory remove(int index) {
            synchronized (Codelet.this) {
                Memory old = list.remove(index);
                if (kind != Kind.OUTPUT) {
                    unobserveIfUnused(old);
                }
                return old;
            }
        }

        @Override
        public Iterator<Memory> iterator() {
            Iterator<Memory> snapshot = list.iterator();
            return new Iterator<>() {
                private Memory lastReturned;

                @Override
                public boolean hasNext() {
                    return snapshot.hasNext();
                }

                @Override
                public Memory next() {
                    lastReturned = snapshot.next();
                    return lastReturned;
                }

                @Override
                public void remove() {
                    if (lastReturned == null) {
                        throw new IllegalStateException("next() has not been called");
                    }
                    MemoryListView.this.remove(lastReturned);
                    lastReturned = null;
                }
            };
        }
    }

    // ---------------------------------------------------------------- properties

    /** @return the activation, in [0, 1] */
    public double getActivation() {
        return activation;
    }

    /**
     * Sets the activation; a value outside [0, 1] is clamped to the nearest bound (NaN to 0),
     * then reported. The message starts as CST's ("Codelet activation set to value &gt; 1.0").
     *
     * @param value the new activation
     * @throws CodeletActivationBoundsException if {@code value} was outside [0, 1]
     */
    public void setActivation(double value) throws CodeletActivationBoundsException {
        if (value >= 0.0 && value <= 1.0) {
            activation = value;
            return;
        }
        String bound = value > 1.0 ? "> 1.0" : "< 0.0";
        activation = value > 1.0 ? 1.0 : 0.0;
        throw new CodeletActivationBoundsException("Codelet activation set to value " + bound + " (codelet '"
                + name + "' got " + value + ", clamped to " + activation + ")");
    }

    /** @return the threshold, in [0, 1]; the codelet acts when activation ≥ threshold */
    public double getThreshold() {
        return threshold;
    }

    /**
     * Sets the threshold; a value outside [0, 1] is clamped to the nearest bound (NaN to 0),
     * then reported. The message starts as CST's ("Codelet threshold set to value &gt; 1.0").
     *
     * @param value the new threshold
     * @throws CodeletThresholdBoundsException if {@code value} was outside [0, 1]
     */
    public void setThreshold(double value) throws CodeletThresholdBoundsException {
        if (value >= 0.0 && value <= 1.0) {
            threshold = value;
            return;
        }
        String bound = value > 1.0 ? "> 1.0" : "< 0.0";
        threshold = value > 1.0 ? 1.0 : 0.0;
        throw new CodeletThresholdBoundsException("Codelet threshold set to value " + bound + " (codelet '"
                + name + "' got " + value + ", clamped to " + threshold + ")");
    }

    /** @return the period of the threaded loop, ms */
    public long getTimeStep() {
        return timeStep;
    }

    /**
     * @param ms the period of the threaded loop; 0 runs it continuously, as CST
     * @throws IllegalArgumentException if {@code ms} is negative
     */
    public void setTimeStep(long ms) {
        if (ms < 0) {
            throw new IllegalArgumentException("codelet '" + name + "': timeStep must not be negative, got " + ms);
        }
        timeStep = ms;
    }

    /** @return whether the codelet runs repeatedly (true) or once */
    public boolean shouldLoop() {
        return loop;
    }

    /** @return whether the codelet runs repeatedly (true) or once */
    public boolean isLoop() {
        return loop;
    }

    /** @param loop false to run once only */
    public void setLoop(boolean loop) {
        loopClearedByStop = false;
        this.loop = loop;
    }

    /** @return whether the codelet runs at all */
    public boolean getEnabled() {
        return enabled;
    }

    /** @return whether the codelet runs at all */
    public boolean isEnabled() {
        return enabled;
    }

    /**
     * @param enabled false to skip the codelet until re-enabled; true also forgets lookups that
     *                missed (CST's {@code enable_count})
     */
    public void setEnabled(boolean enabled) {
        missDisabled = false;
        if (enabled) {
            enableCount.set(0);
        }
        this.enabled = enabled;
    }

    /** @return whether profiling was asked for (CST's flag) */
    public boolean isProfiling() {
        return profiling;
    }

    /**
     * CST's profiling switch. The flag is kept and answered by {@link #isProfiling()}; unlike
     * CST, no profile files are written (a library does not write where it was not asked to).
     *
     * @param profiling the new flag
     */
    public void setProfiling(boolean profiling) {
        this.profiling = profiling;
    }

    /**
     * CST: tries to take both this codelet's {@link #lock} and the other's, without waiting.
     *
     * @param accessing the other codelet
     * @return true if both locks are now held by the caller (who must unlock them), false if
     *         neither is
     */
    public synchronized boolean impendingAccess(Codelet accessing) {
        return bothLocks(lock, accessing.lock);
    }

    /**
     * CST: as {@link #impendingAccess(Codelet)}, with a memory buffer's lock.
     *
     * @param accessing the buffer
     * @return true if both locks are now held by the caller
     */
    public synchronized boolean impendingAccessBuffer(MemoryBuffer accessing) {
        return bothLocks(lock, accessing.lock);
    }

    static boolean bothLocks(Lock mine, Lock yours) {
        boolean myLock = false;
        boolean yourLock = false;
        try {
            myLock = mine.tryLock();
            yourLock = yours.tryLock();
        } finally {
            if (!(myLock && yourLock)) {
                if (myLock) {
                    mine.unlock();
                }
                if (yourLock) {
                    yours.unlock();
                }
            }
        }
        return myLock && yourLock;
    }

    /** @return the name of the thread calling this method (CST, for debugging) */
    public String getThreadName() {
        return Thread.currentThread().getName();
    }

    private static String defaultName(Class<?> c) {
        String simple = c.getSimpleName();
        return simple.isEmpty() ? c.getName() : simple; // anonymous classes have no simple name
    }

    /** @return the codelet's name: its class's simple name by default (the binary name if anonymous) */
    public String getName() {
        return name;
    }

    /** @param name the codelet's name, used in logs and errors */
    public void setName(String name) {
        this.name = Objects.requireNonNull(name, "name");
    }

    /** @return the clock of the mind this codelet belongs to (the system clock before insertion) */
    public MindClock getMindClock() {
        return mindClock;
    }

    /** @param clock the mind's clock; set by {@link Mind#insertCodelet(Codelet)} */
    public void setMindClock(MindClock clock) {
        this.mindClock = Objects.requireNonNull(clock, "clock");
    }

    /**
     * CST's format: {@code Codelet [activation=..., name=..., broadcast=[...], inputs=[...],
     * outputs=[...]]}, each list cut at its first 10 memories and left out when null.
     */
    @Override
    public String toString() {
        final int maxLen = 10;
        List<Memory> b = broadcast;
        List<Memory> in = inputs;
        List<Memory> out = outputs;
        return "Codelet [activation=" + activation + ", " + "name=" + name + ", "
                + (b != null ? "broadcast=" + head(b, maxLen) + ", " : "")
                + (in != null ? "inputs=" + head(in, maxLen) + ", " : "")
                + (out != null ? "outputs=" + head(out, maxLen) : "") + "]";
    }

    private static List<Memory> head(List<Memory> list, int max) {
        List<Memory> copy = new ArrayList<>(list);
        return copy.subList(0, Math.min(copy.size(), max));
    }

    /**
     * Reports a codelet's failures without flooding the log: the first with its stack trace, then
     * at most one summary line per second with how many came since the last line. The count
     * itself ({@link Codelet#getFailureCount()}) is kept exactly elsewhere.
     */
    static final class FailureLog {
        /** The least time between two summary lines, ns. */
        static final long SUMMARY_INTERVAL_NS = TimeUnit.SECONDS.toNanos(1);

        private java.util.function.LongSupplier nanoTime = System::nanoTime;
        private java.util.function.Consumer<String> sink; // null: SLF4J at ERROR
        private long lastLineNs;
        private long unreported;
        private Throwable lastUnreported;

        /** Test hooks: the time source and where lines go instead of SLF4J. */
        synchronized void redirect(java.util.function.LongSupplier time, java.util.function.Consumer<String> lines) {
            this.nanoTime = time;
            this.sink = lines;
        }

        synchronized void failed(String codelet, long total, Throwable e) {
            long now = nanoTime.getAsLong();
            if (total == 1) {
                lastLineNs = now;
                emit("codelet '" + codelet + "' threw and keeps running: " + e, e);
                return;
            }
            unreported++;
            lastUnreported = e;
            if (now - lastLineNs >= SUMMARY_INTERVAL_NS) {
                summary(codelet, total, now);
            }
        }

        /** Reports what the last second kept back, e.g. when the codelet's thread ends. */
        synchronized void flush(String codelet) {
            if (unreported > 0) {
                summary(codelet, -1, nanoTime.getAsLong());
            }
        }

        private void summary(String codelet, long total, long now) {
            emit("codelet '" + codelet + "' threw " + unreported + " more time(s)"
                    + (total > 0 ? " (" + total + " in all)" : "") + ", last: " + lastUnreported, null);
            unreported = 0;
            lastUnreported = null;
            lastLineNs = now;
        }

        private void emit(String line, Throwable trace) {
            if (sink != null) {
                sink.accept(line);
            } else if (trace != null) {
                LOG.error("{}", line, trace);
            } else {
                LOG.error("{}", line);
            }
        }
    }
}

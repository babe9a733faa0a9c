package io.github.conaim.core;

import java.util.AbstractList;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import java.util.Objects;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.locks.Condition;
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
public abstract class Codelet implements MemoryObserver {

    private static final Logger LOG = LoggerFactory.getLogger(Codelet.class);

    /** CST's default period of the threaded loop, ms. */
    public static final long DEFAULT_TIME_STEP = 300L;

    private final CopyOnWriteArrayList<Memory> inputs = new CopyOnWriteArrayList<>();
    private final CopyOnWriteArrayList<Memory> outputs = new CopyOnWriteArrayList<>();
    private final CopyOnWriteArrayList<Memory> broadcast = new CopyOnWriteArrayList<>();
    private final List<Memory> inputsView = new MemoryListView(Kind.INPUT, inputs);
    private final List<Memory> outputsView = new MemoryListView(Kind.OUTPUT, outputs);
    private final List<Memory> broadcastView = new MemoryListView(Kind.BROADCAST, broadcast);

    private volatile double activation;
    private volatile double threshold;
    private volatile long timeStep = DEFAULT_TIME_STEP;
    private volatile boolean loop = true;
    private volatile boolean enabled = true;
    private volatile boolean memoryObserver;
    private volatile String name = defaultName(getClass());
    private volatile MindClock mindClock = SystemClock.INSTANCE;

    private final AtomicBoolean pending = new AtomicBoolean();
    private final AtomicLong failures = new AtomicLong();
    private volatile Throwable lastFailure;
    private boolean accessed;
    private boolean ranOnce;
    // CST: a (type, index) lookup that misses inside accessMemoryObjects() makes that run skip
    // calculateActivation() and proc(); the lookup is retried at the next run.
    private volatile Thread accessingThread;
    private int missedLookups;
    private boolean missWarned;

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
            if (!access()) {
                return;
            }
            accessed = true;
        }
        calculateActivation();
        if (activation >= threshold) {
            proc();
        }
        ranOnce = true;
    }

    /** One run of the threaded loop: as CST, memories are re-accessed every time. */
    private boolean runThreaded() {
        if (!access()) {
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
    private boolean access() {
        missedLookups = 0;
        accessingThread = Thread.currentThread();
        try {
            accessMemoryObjects();
        } finally {
            accessingThread = null;
        }
        if (missedLookups == 0) {
            return true;
        }
        if (!missWarned) {
            missWarned = true;
            LOG.warn("codelet '{}' could not find {} memory(ies) it needs; it will not act until they exist",
                    name, missedLookups);
        } else {
            LOG.debug("codelet '{}' still misses {} memory(ies)", name, missedLookups);
        }
        return false;
    }

    private void noteLookup(boolean found) {
        if (!found && accessingThread == Thread.currentThread()) {
            missedLookups++;
        }
    }

    /** @return whether a stepped mind should run this codelet in the current cycle */
    final boolean dueInStep() {
        if (!enabled || (!loop && ranOnce)) {
            return false;
        }
        return !memoryObserver || pending.getAndSet(false);
    }

    /**
     * Starts this codelet's own thread (threaded mode); no effect if it is running. After a
     * {@link #stop()}, a new thread is started; the old one ends after its current run.
     */
    public synchronized void start() {
        if (running) {
            return;
        }
        running = true;
        Thread t = new Thread(this::threadLoop, "codelet-" + name);
        t.setDaemon(true);
        thread = t;
        t.start();
    }

    /** Asks this codelet's thread to stop and wakes it; returns at once. */
    public synchronized void stop() {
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

    /** @return whether the calling thread is this codelet's current, running thread */
    private boolean active() {
        return running && thread == Thread.currentThread();
    }

    private void threadLoop() {
        while (active()) {
            boolean missed = false;
            if (enabled && (!memoryObserver || pending.getAndSet(false))) {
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
            if (!awaitNext(!enabled || missed)) {
                break;
            }
        }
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
            if (memoryObserver && !periodic) {
                while (active() && memoryObserver && !pending.get()) {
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

    private void recordFailure(Throwable e) {
        long n = failures.incrementAndGet();
        lastFailure = e;
        if (n == 1) {
            LOG.error("codelet '{}' threw and keeps running: {}", name, e.toString(), e);
        } else { // a codelet that keeps failing is retried every period: one stack trace is enough
            LOG.error("codelet '{}' threw again ({} failures): {}", name, n, e.toString());
        }
    }

    /** Called by observed inputs: schedules a publish-subscribe run. */
    @Override
    public void notifyCodelet() {
        pending.set(true);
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
     * memories changed, instead of every period (threaded) or every cycle (stepped). A stepped
     * mind runs it in the cycle in which the change happened if it comes later in the cycle's
     * order than the writer, else in the next cycle.
     *
     * @param observe true to run on changes only
     */
    public synchronized void setIsMemoryObserver(boolean observe) {
        if (observe == memoryObserver) {
            return;
        }
        memoryObserver = observe;
        for (Memory m : inputs) {
            observe(m, observe);
        }
        for (Memory m : broadcast) {
            observe(m, observe);
        }
        if (!observe) {
            pending.set(false);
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
        return memoryObserver;
    }

    /** @return whether the codelet runs on input changes (CST's newer name) */
    public boolean isPublishSubscribe() {
        return memoryObserver;
    }

    private void observe(Memory m, boolean on) {
        if (on) {
            m.addMemoryObserver(this);
        } else {
            m.removeMemoryObserver(this);
        }
    }

    // ---------------------------------------------------------------- inputs, outputs, broadcast

    /**
     * The input memories. As in CST the list is live: changes through it (add, remove, set)
     * change the inputs, with publish-subscribe registration kept in step. Its iterators walk a
     * snapshot, so iterating while another thread changes the inputs is safe.
     *
     * @return the live list of inputs
     */
    public List<Memory> getInputs() {
        return inputsView;
    }

    /** @param memories replaces the inputs (the list is copied) */
    public synchronized void setInputs(List<Memory> memories) {
        for (Memory m : new ArrayList<>(inputs)) {
            removesInput(m);
        }
        addInputs(memories);
    }

    /** @param memory a new input; observed if this is a publish-subscribe codelet */
    public synchronized void addInput(Memory memory) {
        inputs.add(Objects.requireNonNull(memory, "memory"));
        if (memoryObserver) {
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
        if (inputs.remove(memory)) {
            unobserveIfUnused(memory);
        }
    }

    /** @param memories the inputs to remove (every occurrence of each) */
    public synchronized void removeFromInput(List<Memory> memories) {
        List<Memory> gone = new ArrayList<>(memories);
        if (inputs.removeAll(gone)) {
            for (Memory m : gone) {
                unobserveIfUnused(m);
            }
        }
    }

    private void unobserveIfUnused(Memory memory) {
        if (memoryObserver && memory != null && !inputs.contains(memory) && !broadcast.contains(memory)) {
            memory.removeMemoryObserver(this);
        }
    }

    /** @return the live list of outputs (see {@link #getInputs()}) */
    public List<Memory> getOutputs() {
        return outputsView;
    }

    /** @param memories replaces the outputs (the list is copied) */
    public synchronized void setOutputs(List<Memory> memories) {
        outputs.clear();
        addOutputs(memories);
    }

    /** @param memory a new output */
    public synchronized void addOutput(Memory memory) {
        outputs.add(Objects.requireNonNull(memory, "memory"));
    }

    /** @param memories new outputs */
    public synchronized void addOutputs(List<Memory> memories) {
        for (Memory m : memories) {
            addOutput(m);
        }
    }

    /** @param memory the output to remove (its first occurrence) */
    public synchronized void removesOutput(Memory memory) {
        outputs.remove(memory);
    }

    /** @param memories the outputs to remove (every occurrence of each) */
    public synchronized void removeFromOutput(List<Memory> memories) {
        outputs.removeAll(new ArrayList<>(memories));
    }

    /** @return the live list of broadcast memories (see {@link #getInputs()}) */
    public List<Memory> getBroadcast() {
        return broadcastView;
    }

    /** @param memories replaces the broadcast list (the list is copied) */
    public synchronized void setBroadcast(List<Memory> memories) {
        for (Memory m : new ArrayList<>(broadcast)) {
            removesBroadcast(m);
        }
        addBroadcasts(memories);
    }

    /** @param memory a new broadcast memory; observed if this is a publish-subscribe codelet */
    public synchronized void addBroadcast(Memory memory) {
        broadcast.add(Objects.requireNonNull(memory, "memory"));
        if (memoryObserver) {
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
        if (broadcast.remove(memory)) {
            unobserveIfUnused(memory);
        }
    }

    /** @param memories the broadcast memories to remove (every occurrence of each) */
    public synchronized void removeFromBroadcast(List<Memory> memories) {
        List<Memory> gone = new ArrayList<>(memories);
        if (broadcast.removeAll(gone)) {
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
     * The {@code index}-th input named {@code type}. As in CST, when called from
     * {@link #accessMemoryObjects()} and no such input exists, the current run does not go on to
     * {@link #calculateActivation()} and {@link #proc()}; it is retried at the next run.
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
     * The {@code index}-th output named {@code type}; a miss inside
     * {@link #accessMemoryObjects()} stops the run as for {@link #getInput(String, int)}.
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
        String n = m.getName();
        return n != null && n.equalsIgnoreCase(name);
    }

    private static Memory byName(List<Memory> list, String name, int index) {
        if (name == null || index < 0) {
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
        if (type == null) {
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
        private final CopyOnWriteArrayList<Memory> list;

        MemoryListView(Kind kind, CopyOnWriteArrayList<Memory> list) {
            this.kind = kind;
            this.list = list;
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
                if (kind != Kind.OUTPUT && memoryObserver) {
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
                    if (memoryObserver) {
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

    /** @param enabled false to skip the codelet until re-enabled */
    public void setEnabled(boolean enabled) {
        this.enabled = enabled;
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

    @Override
    public String toString() {
        return getClass().getSimpleName() + "[" + name + "]";
    }
}

package io.github.conaim.core;

import java.util.ArrayList;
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

    private volatile double activation;
    private volatile double threshold;
    private volatile long timeStep = DEFAULT_TIME_STEP;
    private volatile boolean loop = true;
    private volatile boolean enabled = true;
    private volatile boolean memoryObserver;
    private volatile String name = getClass().getSimpleName();
    private volatile MindClock mindClock = SystemClock.INSTANCE;

    private final AtomicBoolean pending = new AtomicBoolean();
    private final AtomicLong failures = new AtomicLong();
    private volatile Throwable lastFailure;
    private boolean accessed;
    private boolean ranOnce;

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
     * {@link #calculateActivation()}, then {@link #proc()} when activation ≥ threshold.
     */
    final void runStepped() {
        if (!accessed) {
            accessMemoryObjects();
            accessed = true;
        }
        calculateActivation();
        if (activation >= threshold) {
            proc();
        }
        ranOnce = true;
    }

    /** One run of the threaded loop: as CST, memories are re-accessed every time. */
    private void runThreaded() {
        accessMemoryObjects();
        accessed = true;
        calculateActivation();
        if (activation >= threshold) {
            proc();
        }
        ranOnce = true;
    }

    /** @return whether a stepped mind should run this codelet in the current cycle */
    final boolean dueInStep() {
        if (!enabled || (!loop && ranOnce)) {
            return false;
        }
        return !memoryObserver || pending.getAndSet(false);
    }

    /** Starts this codelet's own thread (threaded mode); no effect if it is running. */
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

    private void threadLoop() {
        while (running) {
            if (enabled && (!memoryObserver || pending.getAndSet(false))) {
                try {
                    runThreaded();
                } catch (VirtualMachineError e) {
                    throw e;
                } catch (Throwable e) { // a failing codelet must not kill the mind
                    recordFailure(e);
                }
                if (!loop) {
                    break;
                }
            }
            if (!awaitNext()) {
                break;
            }
        }
        running = false;
    }

    /**
     * Waits for the next period, or, for a publish-subscribe codelet, for the next notification.
     *
     * @return false when the codelet was stopped meanwhile
     */
    private boolean awaitNext() {
        runnerLock.lock();
        try {
            if (memoryObserver) {
                while (running && !pending.get()) {
                    wake.await();
                }
            } else {
                long nanos = TimeUnit.MILLISECONDS.toNanos(timeStep);
                while (running && nanos > 0) {
                    nanos = wake.awaitNanos(nanos);
                }
            }
            return running;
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
        failures.incrementAndGet();
        lastFailure = e;
        LOG.error("codelet '{}' threw and keeps running: {}", name, e.toString(), e);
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
     * Publish-subscribe: when true, the codelet runs only after one of its inputs changed, instead
     * of every period (threaded) or every cycle (stepped).
     */
    public synchronized void setIsMemoryObserver(boolean observe) {
        if (observe == memoryObserver) {
            return;
        }
        memoryObserver = observe;
        for (Memory m : inputs) {
            if (observe) {
                m.addMemoryObserver(this);
            } else {
                m.removeMemoryObserver(this);
            }
        }
    }

    /** Same as {@link #setIsMemoryObserver(boolean)} (CST's newer name). */
    public void setPublishSubscribe(boolean observe) {
        setIsMemoryObserver(observe);
    }

    /** @return whether the codelet runs on input changes */
    public boolean getIsMemoryObserver() {
        return memoryObserver;
    }

    // ---------------------------------------------------------------- inputs, outputs, broadcast

    /** @return a snapshot of the input memories */
    public List<Memory> getInputs() {
        return new ArrayList<>(inputs);
    }

    /** @param memories replaces the inputs */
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

    /** @param memory the input to remove */
    public synchronized void removesInput(Memory memory) {
        if (inputs.remove(memory) && memoryObserver) {
            memory.removeMemoryObserver(this);
        }
    }

    /** @param memories the inputs to remove */
    public synchronized void removeFromInput(List<Memory> memories) {
        for (Memory m : memories) {
            removesInput(m);
        }
    }

    /** @return a snapshot of the output memories */
    public List<Memory> getOutputs() {
        return new ArrayList<>(outputs);
    }

    /** @param memories replaces the outputs */
    public void setOutputs(List<Memory> memories) {
        outputs.clear();
        outputs.addAll(memories);
    }

    /** @param memory a new output */
    public void addOutput(Memory memory) {
        outputs.add(Objects.requireNonNull(memory, "memory"));
    }

    /** @param memories new outputs */
    public void addOutputs(List<Memory> memories) {
        outputs.addAll(memories);
    }

    /** @param memory the output to remove */
    public void removesOutput(Memory memory) {
        outputs.remove(memory);
    }

    /** @param memories the outputs to remove */
    public void removeFromOutput(List<Memory> memories) {
        outputs.removeAll(memories);
    }

    /** @return a snapshot of the broadcast memories */
    public List<Memory> getBroadcast() {
        return new ArrayList<>(broadcast);
    }

    /** @param memories replaces the broadcast list */
    public void setBroadcast(List<Memory> memories) {
        broadcast.clear();
        broadcast.addAll(memories);
    }

    /** @param memory a new broadcast memory */
    public void addBroadcast(Memory memory) {
        broadcast.add(Objects.requireNonNull(memory, "memory"));
    }

    /** @param memories new broadcast memories */
    public void addBroadcasts(List<Memory> memories) {
        broadcast.addAll(memories);
    }

    /** @param memory the broadcast memory to remove */
    public void removesBroadcast(Memory memory) {
        broadcast.remove(memory);
    }

    /** @param memories the broadcast memories to remove */
    public void removeFromBroadcast(List<Memory> memories) {
        broadcast.removeAll(memories);
    }

    /** @return the first input named {@code name}, or null */
    public Memory getInput(String name) {
        return byName(inputs, name);
    }

    /**
     * @param type  the memories' name
     * @param index which of the inputs of that name, 0-based
     * @return that input, or null
     */
    public Memory getInput(String type, int index) {
        int seen = 0;
        for (Memory m : inputs) {
            if (Objects.equals(m.getName(), type) && seen++ == index) {
                return m;
            }
        }
        return null;
    }

    /** @return every input named {@code type} */
    public List<Memory> getInputsOfType(String type) {
        return ofType(inputs, type);
    }

    /** @return the first output named {@code name}, or null */
    public Memory getOutput(String name) {
        return byName(outputs, name);
    }

    /**
     * @param type  the memories' name
     * @param index which of the outputs of that name, 0-based
     * @return that output, or null
     */
    public Memory getOutput(String type, int index) {
        int seen = 0;
        for (Memory m : outputs) {
            if (Objects.equals(m.getName(), type) && seen++ == index) {
                return m;
            }
        }
        return null;
    }

    /** @return every output named {@code type} */
    public List<Memory> getOutputsOfType(String type) {
        return ofType(outputs, type);
    }

    /** @return the first broadcast memory named {@code name}, or null */
    public Memory getBroadcast(String name) {
        return byName(broadcast, name);
    }

    private static Memory byName(List<Memory> list, String name) {
        for (Memory m : list) {
            if (Objects.equals(m.getName(), name)) {
                return m;
            }
        }
        return null;
    }

    private static List<Memory> ofType(List<Memory> list, String type) {
        List<Memory> out = new ArrayList<>();
        for (Memory m : list) {
            if (Objects.equals(m.getName(), type)) {
                out.add(m);
            }
        }
        return out;
    }

    // ---------------------------------------------------------------- properties

    /** @return the activation, in [0, 1] */
    public double getActivation() {
        return activation;
    }

    /**
     * Sets the activation; a value outside [0, 1] is clamped to the nearest bound, then reported.
     *
     * @throws CodeletActivationBoundsException if {@code value} was outside [0, 1]
     */
    public void setActivation(double value) throws CodeletActivationBoundsException {
        if (value > 1.0) {
            activation = 1.0;
            throw new CodeletActivationBoundsException("codelet '" + name + "': activation " + value + " > 1.0, set to 1.0");
        }
        if (value < 0.0) {
            activation = 0.0;
            throw new CodeletActivationBoundsException("codelet '" + name + "': activation " + value + " < 0.0, set to 0.0");
        }
        if (Double.isNaN(value)) {
            activation = 0.0;
            throw new CodeletActivationBoundsException("codelet '" + name + "': activation is NaN, set to 0.0");
        }
        activation = value;
    }

    /** @return the threshold, in [0, 1]; the codelet acts when activation ≥ threshold */
    public double getThreshold() {
        return threshold;
    }

    /**
     * Sets the threshold; a value outside [0, 1] is clamped to the nearest bound, then reported.
     *
     * @throws CodeletThresholdBoundsException if {@code value} was outside [0, 1]
     */
    public void setThreshold(double value) throws CodeletThresholdBoundsException {
        if (value > 1.0) {
            threshold = 1.0;
            throw new CodeletThresholdBoundsException("codelet '" + name + "': threshold " + value + " > 1.0, set to 1.0");
        }
        if (value < 0.0) {
            threshold = 0.0;
            throw new CodeletThresholdBoundsException("codelet '" + name + "': threshold " + value + " < 0.0, set to 0.0");
        }
        if (Double.isNaN(value)) {
            threshold = 0.0;
            throw new CodeletThresholdBoundsException("codelet '" + name + "': threshold is NaN, set to 0.0");
        }
        threshold = value;
    }

    /** @return the period of the threaded loop, ms */
    public long getTimeStep() {
        return timeStep;
    }

    /** @param ms the period of the threaded loop, positive */
    public void setTimeStep(long ms) {
        if (ms <= 0) {
            throw new IllegalArgumentException("codelet '" + name + "': timeStep must be positive, got " + ms);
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

    /** @return the codelet's name, its class's simple name by default */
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

package io.github.conaim.core;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.util.Objects;
import java.util.Arrays;

/**
 * CST's Memory Object: a holder of information I with a timestamp T and an evaluation E (default
 * 0.0). Timestamps come from the mind's clock, so a stepped mind's histories are reproducible.
 * Observers are told after each {@link #setI(Object)}, in the writing thread.
 *
 * <p>Thread-safe without locks: the information and its timestamp are published together as one
 * immutable pair, so a reader never sees the information of one write with the time of another.
 */
public class MemoryObject implements Memory {

    /** The information and the time it was written; {@code stamped} false means "no timestamp". */
    private static final class Written {
        final Object info;
        final long time;
        final boolean stamped;

        Written(Object info, long time, boolean stamped) {
            this.info = info;
            this.time = time;
            this.stamped = stamped;
        }
    }

    private static final Written NOTHING = new Written(null, 0L, false);
    private static final VarHandle STATE;

    static {
        try {
            STATE = MethodHandles.lookup().findVarHandle(MemoryObject.class, "state", Written.class);
        } catch (ReflectiveOperationException e) {
            throw new ExceptionInInitializerError(e);
        }
    }

    private volatile Long id;
    private volatile Written state = NOTHING;
    private volatile Double evaluation = 0.0;
    private volatile String name;
    private volatile MindClock clock;
    private static final MemoryObserver[] NO_OBSERVERS = new MemoryObserver[0];
    // copy-on-write array: setI walks it without a lock or an iterator
    private volatile MemoryObserver[] observers = NO_OBSERVERS;
    private final Object observerLock = new Object();

    /** An unnamed memory object on the system clock, as CST's {@code new MemoryObject()}. */
    public MemoryObject() {
        this(null, SystemClock.INSTANCE);
    }

    /**
     * @param name  the memory's name
     * @param clock the clock that timestamps writes
     */
    public MemoryObject(String name, MindClock clock) {
        this.name = name;
        this.clock = Objects.requireNonNull(clock, "clock");
    }

    @Override
    public Object getI() {
        return state.info;
    }

    @Override
    public int setI(Object newInfo) {
        state = new Written(newInfo, clock.millis(), true); // one publication: no lock, no torn pair
        for (MemoryObserver o : observers) { // an array: no iterator on the hot path
            o.notifyCodelet();
        }
        return -1;
    }

    /**
     * Same as {@link #setI(Object)}, kept for CST code.
     *
     * @param newInfo the new information
     */
    public void updateI(Object newInfo) {
        setI(newInfo);
    }

    @Override
    public Long getTimestamp() {
        Written w = state;
        return w.stamped ? Long.valueOf(w.time) : null;
    }

    /** @param timestamp overrides the timestamp of the last write (null: no timestamp) */
    public void setTimestamp(Long timestamp) {
        Written seen;
        Written next;
        do { // compare-and-set, so that a concurrent setI is never undone
            seen = state;
            next = timestamp == null ? new Written(seen.info, 0L, false) : new Written(seen.info, timestamp, true);
        } while (!STATE.compareAndSet(this, seen, next));
    }

    @Override
    public Double getEvaluation() {
        return evaluation;
    }

    @Override
    public void setEvaluation(Double evaluation) {
        this.evaluation = evaluation;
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

    /**
     * Same as {@link #getId()}: the name older CST code uses.
     *
     * @return the id, or null
     */
    @Deprecated
    public Long getIdmemoryobject() {
        return id;
    }

    /**
     * Same as {@link #setId(Long)}: the name older CST code uses.
     *
     * @param id the new id
     */
    @Deprecated
    public void setIdmemoryobject(Long id) {
        this.id = id;
    }

    /** @return the clock that timestamps writes */
    public MindClock getClock() {
        return clock;
    }

    /** @param clock the clock that timestamps later writes (a mind sets its own on insertion) */
    public void setClock(MindClock clock) {
        this.clock = Objects.requireNonNull(clock, "clock");
    }

    @Override
    public void addMemoryObserver(MemoryObserver observer) {
        Objects.requireNonNull(observer, "observer");
        synchronized (observerLock) {
            MemoryObserver[] now = observers;
            for (MemoryObserver o : now) {
                if (o.equals(observer)) {
                    return;
                }
            }
            MemoryObserver[] next = Arrays.copyOf(now, now.length + 1);
            next[now.length] = observer;
            observers = next;
        }
    }

    @Override
    public void removeMemoryObserver(MemoryObserver observer) {
        synchronized (observerLock) {
            MemoryObserver[] now = observers;
            for (int i = 0; i < now.length; i++) {
                if (now[i].equals(observer)) {
                    MemoryObserver[] next = new MemoryObserver[now.length - 1];
                    System.arraycopy(now, 0, next, 0, i);
                    System.arraycopy(now, i + 1, next, i, now.length - i - 1);
                    observers = next;
                    return;
                }
            }
        }
    }

    /** Value equality over I, E, id, name and T, as CST. */
    @Override
    public boolean equals(Object o) {
        if (this == o) {
            return true;
        }
        if (o == null || o.getClass() != getClass()) {
            return false;
        }
        MemoryObject m = (MemoryObject) o;
        Written a = state;
        Written b = m.state;
        return Objects.equals(a.info, b.info) && Objects.equals(evaluation, m.evaluation)
                && Objects.equals(id, m.id) && Objects.equals(name, m.name)
                && a.stamped == b.stamped && a.time == b.time;
    }

    @Override
    public int hashCode() {
        Written w = state;
        return Objects.hash(w.info, evaluation, id, name, w.stamped ? w.time : null);
    }

    /** CST's format, {@code MemoryObject [idmemoryobject=..., timestamp=..., evaluation=..., I=..., name=...]}. */
    @Override
    public String toString() {
        Written w = state;
        return "MemoryObject [idmemoryobject=" + id + ", timestamp=" + (w.stamped ? w.time : null) + ", evaluation="
                + evaluation + ", I=" + w.info + ", name=" + name + "]";
    }
}

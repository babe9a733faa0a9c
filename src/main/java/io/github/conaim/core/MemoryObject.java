package io.github.conaim.core;

import java.util.Objects;
import java.util.concurrent.CopyOnWriteArrayList;

/**
 * CST's Memory Object: a holder of information I with a timestamp T and an evaluation E (default
 * 0.0). Timestamps come from the mind's clock, so a stepped mind's histories are reproducible.
 * Observers are told after each {@link #setI(Object)}, outside the object's lock.
 */
public class MemoryObject implements Memory {

    private volatile Long id;
    private volatile Long timestamp;
    private volatile Double evaluation = 0.0;
    private volatile Object info;
    private volatile String name;
    private volatile MindClock clock;
    private final CopyOnWriteArrayList<MemoryObserver> observers = new CopyOnWriteArrayList<>();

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
        return info;
    }

    @Override
    public int setI(Object newInfo) {
        synchronized (this) {
            info = newInfo;
            timestamp = clock.millis();
        }
        for (MemoryObserver o : observers) {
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
        return timestamp;
    }

    /** @param timestamp overrides the timestamp of the last write */
    public void setTimestamp(Long timestamp) {
        this.timestamp = timestamp;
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
        observers.addIfAbsent(Objects.requireNonNull(observer, "observer"));
    }

    @Override
    public void removeMemoryObserver(MemoryObserver observer) {
        observers.remove(observer);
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
        return Objects.equals(info, m.info) && Objects.equals(evaluation, m.evaluation)
                && Objects.equals(id, m.id) && Objects.equals(name, m.name)
                && Objects.equals(timestamp, m.timestamp);
    }

    @Override
    public int hashCode() {
        return Objects.hash(info, evaluation, id, name, timestamp);
    }

    @Override
    public String toString() {
        return "MemoryObject [id=" + id + ", timestamp=" + timestamp + ", evaluation=" + evaluation
                + ", I=" + info + ", name=" + name + "]";
    }
}

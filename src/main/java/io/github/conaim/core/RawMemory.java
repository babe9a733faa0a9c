package io.github.conaim.core;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicLong;

/** CST's raw memory: every memory of a mind, with ids given in creation order. */
public class RawMemory {

    private final CopyOnWriteArrayList<Memory> memories = new CopyOnWriteArrayList<>();
    private final AtomicLong nextId = new AtomicLong();
    private final MindClock clock;

    /** A raw memory on the system clock. */
    public RawMemory() {
        this(SystemClock.INSTANCE);
    }

    /** @param clock the clock of the memories it creates */
    public RawMemory(MindClock clock) {
        this.clock = Objects.requireNonNull(clock, "clock");
    }

    /** @return a snapshot of every memory, in insertion order */
    public List<Memory> getAllMemoryObjects() {
        return new ArrayList<>(memories);
    }

    /**
     * Replaces every memory, giving the next id to those that have none (as CST). The list is
     * copied: later changes to it do not reach this raw memory.
     *
     * @param list the new memories
     */
    public synchronized void setAllMemories(List<Memory> list) {
        memories.clear();
        for (Memory m : list) {
            addMemory(m);
        }
    }

    /**
     * Same as {@link #setAllMemories(List)}: the name older CST code uses.
     *
     * @param list the new memories
     */
    @Deprecated
    public void setAllMemoryObjects(List<Memory> list) {
        setAllMemories(list);
    }

    /**
     * @param type a memory name, compared ignoring case (as CST)
     * @return every memory with that name, in insertion order
     */
    public List<Memory> getAllOfType(String type) {
        List<Memory> out = new ArrayList<>();
        for (Memory m : memories) {
            if (m.getName() != null && m.getName().equalsIgnoreCase(type)) {
                out.add(m);
            }
        }
        return out;
    }

    /**
     * Prints every memory's {@code toString()} on {@code System.out}, one a line, as CST's
     * {@code printContent} is defined to do (with {@link MemoryBuffer#printStatus()}, the only
     * places this library prints).
     */
    public void printContent() {
        printContent(System.out);
    }

    /** @param out where {@link #printContent()} writes, for code that should not print on {@code System.out} */
    public void printContent(java.io.PrintStream out) {
        for (Memory m : memories) {
            out.println(m);
        }
    }

    /**
     * Adds a memory, giving it the next id if it has none. A {@link MemoryObject} or
     * {@link MemoryContainer} is put on this raw memory's clock, so that a memory built with
     * {@code new MemoryObject()} and added to a stepped mind is timestamped in simulated time.
     *
     * @param memory the memory
     */
    public synchronized void addMemory(Memory memory) {
        Objects.requireNonNull(memory, "memory");
        if (memory.getId() == null) {
            memory.setId(nextId.getAndIncrement());
        }
        if (memory instanceof MemoryObject) {
            ((MemoryObject) memory).setClock(clock);
        } else if (memory instanceof MemoryContainer) {
            ((MemoryContainer) memory).setClock(clock);
        }
        memories.add(memory);
    }

    /**
     * Same as {@link #addMemory(Memory)}: the name older CST code uses.
     *
     * @param memory the memory
     */
    @Deprecated
    public void addMemoryObject(Memory memory) {
        addMemory(memory);
    }

    /** @return the clock of the memories this raw memory creates and holds */
    public MindClock getClock() {
        return clock;
    }

    /**
     * @param name the container's name
     * @return a new, registered container on this memory's clock
     */
    public MemoryContainer createMemoryContainer(String name) {
        MemoryContainer mc = new MemoryContainer(name, clock);
        addMemory(mc);
        return mc;
    }

    /**
     * @param name the memory's name
     * @param info its initial information, written (and timestamped) at creation
     * @return a new, registered memory object
     */
    public MemoryObject createMemoryObject(String name, Object info) {
        MemoryObject mo = new MemoryObject(name, clock);
        mo.setI(info);
        addMemory(mo);
        return mo;
    }

    /**
     * @param name the memory's name
     * @return a new, registered memory object holding the empty string, as CST's raw memory
     *         (a {@link Mind#createMemoryObject(String)} holds null, as CST's mind)
     */
    public MemoryObject createMemoryObject(String name) {
        return createMemoryObject(name, "");
    }

    /** @param memory removed from this raw memory */
    public void destroyMemory(Memory memory) {
        memories.remove(memory);
    }

    /**
     * Same as {@link #destroyMemory(Memory)}: the name older CST code uses.
     *
     * @param memory removed from this raw memory
     */
    @Deprecated
    public void destroyMemoryObject(Memory memory) {
        destroyMemory(memory);
    }

    /** @return how many memories there are */
    public int size() {
        return memories.size();
    }

    /** Forgets every memory, as CST's {@code RawMemory.shutDown()}. */
    public void shutDown() {
        memories.clear();
    }
}

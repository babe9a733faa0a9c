package io.github.conaim.core;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.locks.Lock;
import java.util.concurrent.locks.ReentrantLock;

/**
 * CST's memory buffer: the last {@code maxCapacity} memory objects put into it, oldest first. When
 * {@link #put(MemoryObject)} drops the oldest to make room, or {@link #remove(MemoryObject)} and
 * {@link #clear()} drop memories, they are also destroyed in the raw memory given (if any).
 */
public class MemoryBuffer {

    private final ArrayList<MemoryObject> memoryObjects = new ArrayList<>();
    private final int maxCapacity;
    private final RawMemory rawMemory;
    /** CST's lock for {@link Codelet#impendingAccessBuffer(MemoryBuffer)}; not used by the buffer itself. */
    public volatile Lock lock = new ReentrantLock();

    /**
     * @param maxCapacity how many memory objects the buffer keeps
     * @param rawMemory   where dropped memories are destroyed; may be null
     */
    public MemoryBuffer(int maxCapacity, RawMemory rawMemory) {
        this.maxCapacity = maxCapacity;
        this.rawMemory = rawMemory;
    }

    /**
     * CST: tries to take both this buffer's {@link #lock} and the codelet's, without waiting.
     *
     * @param accessing the codelet
     * @return true if both locks are now held by the caller, false if neither is
     */
    public boolean impendingAccess(Codelet accessing) {
        return Codelet.bothLocks(lock, accessing.lock);
    }

    /**
     * Puts every memory object of a list, oldest first; the oldest ones make room when full. As in
     * CST, memories dropped here are not destroyed in the raw memory.
     *
     * @param contents the memory objects
     */
    public synchronized void putList(List<MemoryObject> contents) {
        for (MemoryObject mo : contents) {
            if (memoryObjects.size() == maxCapacity) {
                memoryObjects.remove(0);
            }
            memoryObjects.add(mo);
        }
    }

    /**
     * Puts a memory object; when full, the oldest is dropped and destroyed in the raw memory.
     *
     * @param content the memory object
     */
    public synchronized void put(MemoryObject content) {
        if (memoryObjects.size() == maxCapacity) {
            if (rawMemory != null) {
                rawMemory.destroyMemory(memoryObjects.get(0));
            }
            memoryObjects.remove(0);
        }
        memoryObjects.add(content);
    }

    /** @return the buffer's own list, oldest first (live, as CST: hold the buffer's monitor to iterate it) */
    public synchronized List<MemoryObject> get() {
        return memoryObjects;
    }

    /** @return a copy of the contents, oldest first */
    public synchronized ArrayList<MemoryObject> getAll() {
        return new ArrayList<>(memoryObjects);
    }

    /**
     * Takes out the oldest memory object.
     *
     * @return it
     * @throws IndexOutOfBoundsException if the buffer is empty (as CST)
     */
    public synchronized MemoryObject pop() {
        return memoryObjects.remove(0);
    }

    /** @return how many memory objects the buffer holds */
    public synchronized int size() {
        return memoryObjects.size();
    }

    /** @return the newest memory object, or null when empty */
    public synchronized MemoryObject getMostRecent() {
        return memoryObjects.isEmpty() ? null : memoryObjects.get(memoryObjects.size() - 1);
    }

    /** @return the oldest memory object, or null when empty */
    public synchronized MemoryObject getOldest() {
        return memoryObjects.isEmpty() ? null : memoryObjects.get(0);
    }

    /**
     * Removes a memory object from the buffer and destroys it in the raw memory.
     *
     * @param mo the memory object
     * @return whether the buffer held it
     */
    public synchronized boolean remove(MemoryObject mo) {
        if (rawMemory != null) {
            rawMemory.destroyMemory(mo);
        }
        return memoryObjects.remove(mo);
    }

    /** Empties the buffer, destroying its memories in the raw memory. */
    public synchronized void clear() {
        if (rawMemory != null) {
            for (MemoryObject mo : memoryObjects) {
                rawMemory.destroyMemory(mo);
            }
        }
        memoryObjects.clear();
    }

    /** Prints the buffer's contents and size on {@code System.out}, as CST's {@code printStatus} is defined to do. */
    public void printStatus() {
        printStatus(System.out);
    }

    /** @param out where {@link #printStatus()} writes, for code that should not print on {@code System.out} */
    public synchronized void printStatus(java.io.PrintStream out) {
        out.println("###### Memory Buffer ########");
        out.println("# Content: " + memoryObjects);
        out.println("# Size: " + memoryObjects.size());
        out.println("###############################");
    }
}

package io.github.conaim.core;

/**
 * A memory of the mind (CST's {@code Memory}): information I, timestamp T and evaluation E.
 * Implemented by {@link MemoryObject} and {@link MemoryContainer}.
 */
public interface Memory {

    /** @return the information held */
    Object getI();

    /**
     * Sets the information, stamps the time and notifies observers.
     *
     * @param info the new information
     * @return an index for containers, -1 for memory objects (as in CST)
     */
    int setI(Object info);

    /** @return the evaluation */
    Double getEvaluation();

    /** @param evaluation the new evaluation */
    void setEvaluation(Double evaluation);

    /** @return the memory's name (CST's "type") */
    String getName();

    /** @param name the new name */
    void setName(String name);

    /**
     * Alias of {@link #setName(String)}, kept for CST code.
     *
     * @param name the new name
     */
    default void setType(String name) {
        setName(name);
    }

    /** @return the time of the last {@code setI}, in the mind clock's milliseconds; null if never set */
    Long getTimestamp();

    /** @return the id given by {@link RawMemory}, or null */
    Long getId();

    /** @param id the new id */
    void setId(Long id);

    /** @param observer told after each {@code setI} */
    void addMemoryObserver(MemoryObserver observer);

    /** @param observer no longer told */
    void removeMemoryObserver(MemoryObserver observer);
}

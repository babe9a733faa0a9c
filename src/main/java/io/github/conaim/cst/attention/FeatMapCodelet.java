package io.github.conaim.cst.attention;

import io.github.conaim.core.Codelet;
import io.github.conaim.core.Memory;
import io.github.conaim.core.MemoryObject;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;

/**
 * CST 1.6's feature map codelet ({@code br.unicamp.cst.attention.FeatMapCodelet}), on this
 * library's core: the base of CONAIM's feature maps, bottom-up ({@link BottomUpFM}) and
 * top-down ({@link TopDownFM}). Each run publishes one row, a list of {@link #mapDimension}
 * floats, in the output memory named {@link #feat_map_name}, and counts the run in
 * {@link #steps}.
 *
 * <p>The fields are CST's, with CST's names, for subclasses written against CST.
 */
public abstract class FeatMapCodelet extends Codelet {

    /** The output memory, bound by {@link #accessMemoryObjects()}. */
    protected MemoryObject featureMap;
    /** The output memory's name. */
    protected String feat_map_name;
    /** CST's time step field (not used by CST's codelets). */
    protected double dt = 0.05;
    /** CST's sensor count field (not used by CST's codelets). */
    protected int num_sensors;
    /** The time window: the most rows a list held by the output memory is given. */
    protected int timeWindow;
    /** The dimension of a row. */
    protected int mapDimension;
    /** The memory named "WINNERS", for a top-down map; null when there is none. */
    protected MemoryObject winners;
    /** Runs since the last {@link #resetTriggers()}; a run that found no input does not count. */
    public volatile int steps;

    /**
     * @param featmapname the output memory's name
     * @param timeWin     the time window, the size of a buffer
     * @param mapDim      the dimension of a row
     */
    protected FeatMapCodelet(String featmapname, int timeWin, int mapDim) {
        if (featmapname == null) {
            throw new IllegalArgumentException(getClass().getSimpleName() + ": featmapname, the output memory's name,"
                    + " is null");
        }
        if (timeWin <= 0) {
            throw new IllegalArgumentException(getClass().getSimpleName() + " '" + featmapname + "': timeWin, the"
                    + " number of rows the time window holds, must be positive, got " + timeWin);
        }
        feat_map_name = featmapname;
        timeWindow = timeWin;
        mapDimension = mapDim;
        steps = 0;
    }

    /** Sets {@link #steps} back to 0. */
    public void resetTriggers() {
        steps = 0;
    }

    /** Binds the inputs (sensor buffers, and "WINNERS" for a top-down map) and the output. */
    @Override
    public abstract void accessMemoryObjects();

    /**
     * The input at {@code index} of the input list, for a codelet that cannot run without it.
     *
     * @throws IllegalStateException naming the codelet, the index and the number of inputs
     */
    Memory requireInputAt(int index) {
        List<Memory> in = getInputs();
        int size = in == null ? 0 : in.size();
        if (index < 0 || index >= size) {
            throw new IllegalStateException(getClass().getSimpleName() + " '" + getName() + "' reads input #" + index
                    + " (get_sens) but has " + size + " input memor" + (size == 1 ? "y" : "ies"));
        }
        return in.get(index);
    }

    /**
     * Starts this run's row: {@link #mapDimension} zeros. As CST, unless strict, the row is also
     * appended to the list the output memory held (dropping its first element when it held
     * {@link #timeWindow}).
     */
    CopyOnWriteArrayList<Float> startRow() {
        CopyOnWriteArrayList<Float> row = CstSupport.zeros(mapDimension);
        CstSupport.appendToPrevious(this, featureMap, row, timeWindow);
        return row;
    }

    /** @throws IllegalArgumentException unless every argument is positive */
    /**
     * CST's saturation is the input's greatest value, which divides every difference: a positive
     * finite number.
     */
    static void requireSaturation(float saturation, String codelet) {
        if (!(saturation > 0) || Float.isInfinite(saturation)) {
            throw new IllegalArgumentException(codelet + ": saturation, the input's greatest value, must be a positive"
                    + " finite number, got " + saturation);
        }
    }

    /** An image of {@code resolution² × qdn} values must fit a Java array. */
    static void requireImageSize(int resolution, int qdn, String codelet) {
        long values = (long) resolution * resolution * qdn;
        if (values > Integer.MAX_VALUE - 8) {
            throw new IllegalArgumentException(codelet + ": resolution² × qdn = " + values + " values, more than an"
                    + " image can hold (" + (Integer.MAX_VALUE - 8) + ")");
        }
    }

    /**
     * A short image: CST pads it with zeros (a hazard kept unless strict, logged once); a strict
     * codelet refuses it.
     */
    void shortImage(int values, int expected, Memory input, java.util.concurrent.atomic.AtomicBoolean warned) {
        String m = getName() + ": input memory '" + input.getName() + "' holds " + values + " values, fewer than"
                + " resolution² × qdn = " + expected;
        if (isStrict()) {
            throw new IllegalStateException(m);
        }
        if (warned.compareAndSet(false, true)) {
            org.slf4j.LoggerFactory.getLogger(getClass()).warn("{}; the rest is read as zeros, as CST does"
                    + " (setStrict(true) refuses it)", m);
        }
    }

    static void requirePositive(String what, int value, String codelet) {
        if (value <= 0) {
            throw new IllegalArgumentException(codelet + ": " + what + " must be positive, got " + value);
        }
    }
}

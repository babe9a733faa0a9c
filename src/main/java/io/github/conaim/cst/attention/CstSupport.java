package io.github.conaim.cst.attention;

import io.github.conaim.core.Codelet;
import io.github.conaim.core.Memory;
import io.github.conaim.sensory.TimedMap;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.nio.file.StandardOpenOption;
import java.time.LocalDateTime;
import java.time.format.DateTimeFormatter;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicBoolean;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/** What the CST-style codelets of this package share: their hazards, and reading maps of any shape. */
final class CstSupport {

    private static final Logger LOG = LoggerFactory.getLogger(CstSupport.class);
    private static final DateTimeFormatter FILE_STAMP = DateTimeFormatter.ofPattern("yyyy_MM_dd_HH_mm_ss");
    private static final AtomicBoolean PRINT_WARNED = new AtomicBoolean();
    private static final AtomicBoolean IN_PLACE_WARNED = new AtomicBoolean();

    private CstSupport() {
    }

    /**
     * CST's pause at the start of a run: only on the codelet's own thread (threaded mode) and
     * only when it is not strict. A stepped mind never sleeps.
     */
    static void pace(Codelet codelet, long millis, AtomicBoolean warned) {
        if (codelet.isStrict() || !codelet.isRunning()) {
            return;
        }
        if (warned.compareAndSet(false, true)) {
            LOG.warn("{} sleeps {} ms at the start of every threaded run, as CST does; setStrict(true) removes the pause",
                    codelet.getClass().getSimpleName(), millis);
        }
        try {
            Thread.sleep(millis);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt(); // as CST: the run goes on
        }
    }

    /** CST's side effect, logged once: a new row is appended to the list the memory held. */
    static void warnInPlace(String what) {
        if (IN_PLACE_WARNED.compareAndSet(false, true)) {
            LOG.warn("{}: the list a memory held is changed in place, as CST does, while other codelets may read it; "
                    + "setStrict(true) publishes new lists instead", what);
        }
    }

    /**
     * Appends a row to the time window a memory held (CST: trimmed to the time window first),
     * unless strict. A time window is a list of rows, or an empty list. Anything else is left
     * alone, in particular a row an earlier run published (CST appends to it too, changing a row
     * that other threads may be reading).
     */
    @SuppressWarnings("unchecked")
    static void appendToPrevious(Codelet codelet, Memory memory, Object row, int timeWindow) {
        if (codelet.isStrict() || memory == null) {
            return;
        }
        Object previous = memory.getI();
        if (previous instanceof List && isWindow((List<?>) previous)) {
            warnInPlace(codelet.getClass().getSimpleName() + " '" + codelet.getName() + "'");
            List<Object> list = (List<Object>) previous;
            try {
                if (list.size() == timeWindow) {
                    list.remove(0);
                }
                list.add(row);
            } catch (UnsupportedOperationException e) {
                throw new IllegalStateException("memory '" + memory.getName() + "' holds an unmodifiable list, which "
                        + "CST's update changes in place; give it a modifiable list or setStrict(true)", e);
            }
        }
    }

    private static boolean isWindow(List<?> list) {
        try {
            return list.isEmpty() || list.get(0) instanceof List;
        } catch (IndexOutOfBoundsException e) { // emptied meanwhile by another thread
            return true;
        }
    }

    /** CST's {@code ToTxt.printToFile}: one line appended to {@code user.dir/relative}. */
    static void printToFile(Object line, String relative, int timeGraph) {
        String userDir = System.getProperty("user.dir");
        Path file = Paths.get(userDir, relative);
        if (PRINT_WARNED.compareAndSet(false, true)) {
            LOG.warn("print_to_file is on: appending a line per run to {} (CST's switch; pass false to stop it)",
                    file.toAbsolutePath());
        }
        try {
            Files.createDirectories(Paths.get(userDir, "tests"));
            if (file.getParent() != null) {
                Files.createDirectories(file.getParent());
            }
            Files.writeString(file, FILE_STAMP.format(LocalDateTime.now()) + "__" + timeGraph + " " + line
                    + System.lineSeparator(), StandardCharsets.UTF_8, StandardOpenOption.CREATE, StandardOpenOption.APPEND);
        } catch (IOException e) {
            LOG.warn("could not append to {}: {}", file, e.toString());
        }
    }

    /** @return {@code n} zeros, as the rows CST starts from */
    static CopyOnWriteArrayList<Float> zeros(int n) {
        Float[] z = new Float[n];
        java.util.Arrays.fill(z, 0f);
        return new CopyOnWriteArrayList<>(z);
    }

    /** @return {@code n} integer zeros */
    static CopyOnWriteArrayList<Integer> intZeros(int n) {
        Integer[] z = new Integer[n];
        java.util.Arrays.fill(z, 0);
        return new CopyOnWriteArrayList<>(z);
    }

    /** @return the values as CST's list of floats */
    static CopyOnWriteArrayList<Float> toList(float[] values) {
        Float[] boxed = new Float[values.length];
        for (int i = 0; i < values.length; i++) {
            boxed[i] = values[i];
        }
        return new CopyOnWriteArrayList<>(boxed);
    }

    /**
     * The values a sensor memory holds, for a feature map: a list of numbers, a
     * {@code float[]} or {@code double[]}, or a CST sensor buffer (a list of memory objects,
     * whose newest one's values are taken).
     *
     * @return the values, or null when the memory holds nothing (null or an empty list)
     * @throws IllegalStateException naming the memory when it holds anything else
     */
    static float[] sensorValues(Object info, Memory memory, String codelet) {
        if (info instanceof List) {
            List<?> list = (List<?>) info;
            if (list.isEmpty()) {
                return null;
            }
            Object last = list.get(list.size() - 1);
            if (last instanceof Memory) { // a sensor buffer: its newest reading
                return sensorValues(((Memory) last).getI(), memory, codelet);
            }
        }
        float[] values = numbers(info);
        if (info != null && values == null) {
            throw new IllegalStateException(codelet + ": input memory '" + memory.getName() + "' holds a "
                    + info.getClass().getTypeName() + ", expected a List of numbers (or a sensor buffer of them)");
        }
        return values == null || values.length == 0 ? null : values;
    }

    /**
     * The newest row of a feature map memory: CST's time window of rows (its last row), one row
     * of numbers (what CST's feature map codelets publish), a {@link TimedMap}, or a
     * {@code float[]}/{@code double[]}.
     *
     * @return the row, or null when the memory holds nothing yet (null or an empty list)
     * @throws IllegalStateException naming the memory when it holds anything else
     */
    static float[] newestRow(Object info, Memory memory, String codelet) {
        if (info == null) {
            return null;
        }
        if (info instanceof TimedMap) {
            TimedMap m = (TimedMap) info;
            float[] row = new float[m.size()];
            for (int i = 0; i < row.length; i++) {
                row[i] = (float) m.get(i);
            }
            return row;
        }
        if (info instanceof List) {
            List<?> list = (List<?>) info;
            if (list.isEmpty()) {
                return null;
            }
            Object last = list.get(list.size() - 1);
            if (last instanceof List) {
                float[] row = numbers(last);
                if (row == null) {
                    throw new IllegalStateException(codelet + ": feature map memory '" + memory.getName()
                            + "' holds a row that is not all numbers");
                }
                return row;
            }
        }
        float[] row = numbers(info);
        if (row == null) {
            throw new IllegalStateException(codelet + ": feature map memory '" + memory.getName() + "' holds a "
                    + info.getClass().getTypeName() + ", expected a List of rows, a row of numbers or a TimedMap");
        }
        return row;
    }

    /** @return the numbers of a list of numbers, a float[] or a double[]; null for anything else */
    static float[] numbers(Object info) {
        if (info instanceof float[]) {
            return ((float[]) info).clone();
        }
        if (info instanceof double[]) {
            double[] d = (double[]) info;
            float[] f = new float[d.length];
            for (int i = 0; i < d.length; i++) {
                f[i] = (float) d[i];
            }
            return f;
        }
        if (info instanceof List) {
            Object[] items = ((List<?>) info).toArray();
            float[] f = new float[items.length];
            for (int i = 0; i < items.length; i++) {
                if (!(items[i] instanceof Number)) {
                    return null;
                }
                f[i] = ((Number) items[i]).floatValue();
            }
            return f;
        }
        return null;
    }
}

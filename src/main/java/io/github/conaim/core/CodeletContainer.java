package io.github.conaim.core;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CopyOnWriteArrayList;

/**
 * CST's codelet container: a group of codelets that acts as one {@link Memory}. The container's
 * input, output and broadcast lists are the unions of its codelets' lists, and each codelet added
 * is given the container's lists themselves, so every codelet of the group sees the inputs,
 * outputs and broadcasts of all (as CST). As a memory:
 * <ul>
 *   <li>{@link #getI()} is the codelet of greatest activation (the last of equals);</li>
 *   <li>{@link #setI(Object)} writes the information into every codelet's inputs;</li>
 *   <li>{@link #getEvaluation()} is the greatest evaluation among that codelet's inputs and
 *       broadcasts, and {@link #getTimestamp()} the timestamp of the memory holding it;</li>
 *   <li>observers are registered on every codelet's inputs and broadcasts.</li>
 * </ul>
 * The container's own lists are thread-safe (copy-on-write), so codelets running on their own
 * threads may iterate them while the group changes.
 */
public class CodeletContainer implements Memory {

    private final HashMap<String, List<Memory>> mapInputs = new HashMap<>();
    private final HashMap<String, List<Memory>> mapOutputs = new HashMap<>();
    private final HashMap<String, List<Memory>> mapBroadcast = new HashMap<>();
    /** The outputs of every codelet (CST's protected field). */
    protected volatile List<Memory> outputs = new CopyOnWriteArrayList<>();
    /** The inputs of every codelet (CST's protected field). */
    protected volatile List<Memory> inputs = new CopyOnWriteArrayList<>();
    private volatile List<Memory> broadcast = new CopyOnWriteArrayList<>();
    private final CopyOnWriteArrayList<Codelet> codelets = new CopyOnWriteArrayList<>();
    private volatile String name;
    private volatile Long id;

    /** An empty container. */
    public CodeletContainer() {
    }

    /**
     * @param codelets          the codelets, added in order
     * @param isToStartCodelets whether each is started (threaded mode) when added
     */
    public CodeletContainer(ArrayList<Codelet> codelets, boolean isToStartCodelets) {
        for (Codelet c : codelets) {
            addCodelet(c, isToStartCodelets);
        }
    }

    @Override
    public Long getId() {
        return id;
    }

    @Override
    public void setId(Long id) {
        this.id = id;
    }

    /** @return the greatest activation among the codelets, 0 when there are none */
    public synchronized double getActivation() {
        double max = 0.0;
        for (Codelet c : codelets) {
            double a = c.getActivation();
            if (a >= max) {
                max = a;
            }
        }
        return max;
    }

    /** @return the container's inputs (live) */
    public synchronized List<Memory> getInputs() {
        return inputs;
    }

    /**
     * Replaces the container's inputs with the given list itself, as CST: the codelets added
     * later get it; the codelets already in the group keep the list they were given.
     *
     * @param inputs the new inputs
     */
    public synchronized void setInputs(List<Memory> inputs) {
        for (Map.Entry<String, List<Memory>> e : mapInputs.entrySet()) {
            e.setValue(inputs);
        }
        this.inputs = inputs;
    }

    /** @return the container's broadcast memories (live) */
    public synchronized List<Memory> getBroadcast() {
        return broadcast;
    }

    /**
     * Replaces the container's broadcast list, as {@link #setInputs(List)}.
     *
     * @param broadcast the new broadcast memories
     */
    public synchronized void setBroadcast(List<Memory> broadcast) {
        for (Map.Entry<String, List<Memory>> e : mapBroadcast.entrySet()) {
            e.setValue(broadcast);
        }
        this.broadcast = broadcast;
    }

    /** @return the container's outputs (live) */
    public synchronized List<Memory> getOutputs() {
        return outputs;
    }

    /**
     * Replaces the container's outputs, as {@link #setInputs(List)}.
     *
     * @param outputs the new outputs
     */
    public synchronized void setOutputs(List<Memory> outputs) {
        for (Map.Entry<String, List<Memory>> e : mapOutputs.entrySet()) {
            e.setValue(outputs);
        }
        this.outputs = outputs;
    }

    /**
     * Adds a codelet: its inputs, broadcasts and outputs join the container's, and the codelet is
     * given the container's lists. The codelet is remembered by name, which should be unique in
     * the group.
     *
     * @param codelet          the codelet
     * @param isToStartCodelet whether to start it (threaded mode)
     */
    public void addCodelet(Codelet codelet, boolean isToStartCodelet) {
        synchronized (this) {
            List<Memory> addedInputs = copy(codelet.inputs);
            inputs.addAll(addedInputs);
            codelet.setInputs(inputs);
            mapInputs.put(codelet.name, addedInputs);

            List<Memory> addedBroadcasts = copy(codelet.broadcast);
            broadcast.addAll(addedBroadcasts);
            codelet.setBroadcast(broadcast);
            mapBroadcast.put(codelet.name, addedBroadcasts);

            List<Memory> addedOutputs = copy(codelet.outputs);
            outputs.addAll(addedOutputs);
            codelet.setOutputs(outputs);
            mapOutputs.put(codelet.name, addedOutputs);

            codelets.add(codelet);
        }
        if (isToStartCodelet) {
            codelet.start();
        }
    }

    private static List<Memory> copy(List<Memory> list) {
        return list == null ? new ArrayList<>() : new ArrayList<>(list);
    }

    /**
     * Removes a codelet; the memories it brought leave the container's lists.
     *
     * @param codelet the codelet
     */
    public synchronized void removeCodelet(Codelet codelet) {
        codelets.remove(codelet);
        removeAll(inputs, mapInputs.remove(codelet.name));
        removeAll(broadcast, mapBroadcast.remove(codelet.name));
        removeAll(outputs, mapOutputs.remove(codelet.name));
    }

    private static void removeAll(List<Memory> from, List<Memory> gone) {
        if (from != null && gone != null) {
            from.removeAll(new ArrayList<>(gone));
        }
    }

    /** The codelet of greatest activation (the last of equals), or null when there is none. */
    private Codelet mostActive() {
        Codelet best = null;
        double max = 0.0;
        for (Codelet c : codelets) {
            double a = c.getActivation();
            if (a >= max) {
                max = a;
                best = c;
            }
        }
        return best;
    }

    /** @return the codelet of greatest activation, or null */
    @Override
    public synchronized Object getI() {
        return mostActive();
    }

    /**
     * Writes {@code info} into every input of every codelet (an input the codelets share is
     * written once per codelet, as CST).
     *
     * @return -1
     */
    @Override
    public int setI(Object info) {
        for (Codelet c : codelets) {
            List<Memory> in = c.inputs;
            if (in != null) {
                for (Memory m : in) {
                    m.setI(info);
                }
            }
        }
        return -1;
    }

    private static double eval(Memory m) {
        Double e = m.getEvaluation();
        return e == null ? 0.0 : e;
    }

    /** @return the greatest evaluation among the most active codelet's inputs and broadcasts, 0 if none */
    @Override
    public synchronized Double getEvaluation() {
        double maxInput = 0.0;
        double maxBroadcast = 0.0;
        Codelet best = mostActive();
        if (best != null) {
            for (Memory m : listOf(best.inputs)) {
                maxInput = Math.max(maxInput, eval(m));
            }
            for (Memory m : listOf(best.broadcast)) {
                maxBroadcast = Math.max(maxBroadcast, eval(m));
            }
        }
        return maxInput > maxBroadcast ? maxInput : maxBroadcast;
    }

    private static List<Memory> listOf(List<Memory> list) {
        return list == null ? List.of() : list;
    }

    @Override
    public String getName() {
        return name;
    }

    @Override
    public void setName(String name) {
        this.name = name;
    }

    /** Sets the evaluation of every input of the container. */
    @Override
    public synchronized void setEvaluation(Double eval) {
        for (Memory m : listOf(inputs)) {
            m.setEvaluation(eval);
        }
    }

    /**
     * @return the timestamp of the memory of greatest evaluation (the last of equals) among the
     *         most active codelet's inputs and broadcasts, or null
     */
    @Override
    public synchronized Long getTimestamp() {
        double maxInput = 0.0;
        double maxBroadcast = 0.0;
        Long tsInput = null;
        Long tsBroadcast = null;
        Codelet best = mostActive();
        if (best != null) {
            for (Memory m : listOf(best.inputs)) {
                double e = eval(m);
                if (e >= maxInput) {
                    maxInput = e;
                    tsInput = m.getTimestamp();
                }
            }
            for (Memory m : listOf(best.broadcast)) {
                double e = eval(m);
                if (e >= maxBroadcast) {
                    maxBroadcast = e;
                    tsBroadcast = m.getTimestamp();
                }
            }
        }
        return maxBroadcast > maxInput ? tsBroadcast : tsInput;
    }

    /** Registers the observer on every input and broadcast memory of every codelet. */
    @Override
    public void addMemoryObserver(MemoryObserver observer) {
        for (Codelet c : codelets) {
            for (Memory m : listOf(c.inputs)) {
                m.addMemoryObserver(observer);
            }
            for (Memory m : listOf(c.broadcast)) {
                m.addMemoryObserver(observer);
            }
        }
    }

    @Override
    public void removeMemoryObserver(MemoryObserver observer) {
        for (Codelet c : codelets) {
            for (Memory m : listOf(c.inputs)) {
                m.removeMemoryObserver(observer);
            }
            for (Memory m : listOf(c.broadcast)) {
                m.removeMemoryObserver(observer);
            }
        }
    }

    /** @return the codelets, in the order added (live, thread-safe) */
    public List<Codelet> getAll() {
        return codelets;
    }

    /**
     * @param name a codelet's name, compared exactly
     * @return the first codelet of that name, or null
     */
    public Codelet getCodelet(String name) {
        for (Codelet c : codelets) {
            if (c.name != null && c.name.equals(name)) {
                return c;
            }
        }
        return null;
    }
}

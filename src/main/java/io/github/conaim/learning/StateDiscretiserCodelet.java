package io.github.conaim.learning;

import io.github.conaim.core.Codelet;
import io.github.conaim.core.Memory;
import io.github.conaim.robot.codelets.GetSonarCodelet;
import io.github.conaim.sensory.TimedMap;
import java.util.EnumSet;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import java.util.function.Function;

/**
 * Perception of the learner's state: reads the memories its {@link StateEncoder} asks for
 * ({@link StateEncoder#inputs()}), encodes them (eq. 7.1 for the thesis's {@link StateDiscretiser},
 * or any other encoder) and writes the state index, an {@link Integer}, to the
 * {@value LearnerCodelet#STATE_MEMORY} memory. Run it in the LEARNING phase before the
 * {@link LearnerCodelet}, after attention.
 *
 * <p>Inputs, by name: the salience map (a {@link TimedMap}, or a {@code double[]}, of 8 values,
 * for {@link StateEncoder.Input#SALIENCE}), the range readings (a {@code double[]} of 8 readings
 * in metres, divided here by the sonar range, for {@link StateEncoder.Input#SONAR}; by default
 * {@value GetSonarCodelet#OUTPUT}) and the winner (an {@link Integer}, −1 for none, for
 * {@link StateEncoder.Input#WINNER}). The salience map's and the winner's names are the
 * pathway's, so whoever wires the codelet passes them in ({@link #setSalienceMemoryName},
 * {@link #setWinnerMemoryName}); the agent's wiring does. Memories holding another
 * type are adapted with {@link #setSalienceReader(Function)} / {@link #setSonarReader(Function)}.
 * The reading memories of the senses the encoder names ({@link StateEncoder#senses()}) are given
 * with {@link #addSenseInput(String, Memory)} and handed over as they are ({@link #sense(String)}).
 */
public class StateDiscretiserCodelet extends Codelet implements StateEncoder.Readings {

    private final StateEncoder encoder;
    private final Set<StateEncoder.Input> inputs;
    private final double sonarRange;
    private String salienceName;
    private String sonarName = GetSonarCodelet.OUTPUT;
    private String winnerName;
    private Function<Object, double[]> salienceReader = StateDiscretiserCodelet::asDoubles;
    private Function<Object, double[]> sonarReader = StateDiscretiserCodelet::asDoubles;
    private Memory salience;
    private Memory sonar;
    private Memory winner;
    private Memory state;
    private double[] sonarScratch;
    private double[] salienceNow;
    private double[] sonarNow;
    private int winnerNow = -1;
    private final Map<String, Memory> senseMemories = new LinkedHashMap<>();

    /**
     * @param discretiser the state function of eq. 7.1
     * @param sonarRange  the sonar's maximum range in metres (SPEC §3: 1 m), positive
     */
    public StateDiscretiserCodelet(StateDiscretiser discretiser, double sonarRange) {
        this((StateEncoder) discretiser, sonarRange);
    }

    /**
     * @param encoder    the state function
     * @param sonarRange the sonar's maximum range in metres (SPEC §3: 1 m), positive
     */
    public StateDiscretiserCodelet(StateEncoder encoder, double sonarRange) {
        this.encoder = Objects.requireNonNull(encoder, "encoder");
        this.inputs = EnumSet.noneOf(StateEncoder.Input.class);
        this.inputs.addAll(encoder.inputs());
        if (!(sonarRange > 0.0) || !Double.isFinite(sonarRange)) {
            throw new IllegalArgumentException("sonarRange must be positive and finite, got " + sonarRange);
        }
        this.sonarRange = sonarRange;
        setName("StateDiscretiser");
    }

    /** @param name the name of the input memory holding the salience map */
    public void setSalienceMemoryName(String name) {
        this.salienceName = Objects.requireNonNull(name, "name");
    }

    /** @param name the name of the input memory holding the sonar readings */
    public void setSonarMemoryName(String name) {
        this.sonarName = Objects.requireNonNull(name, "name");
    }

    /** @param name the name of the input memory holding the winner's index */
    public void setWinnerMemoryName(String name) {
        this.winnerName = Objects.requireNonNull(name, "name");
    }

    /**
     * Gives the encoder a sense's reading memory, which it reads through {@link #sense(String)};
     * the memory becomes an input of this codelet.
     *
     * @param sense  the sense's name, one of the encoder's {@link StateEncoder#senses()}
     * @param memory the memory the sense's SENSING codelet fills
     * @throws IllegalArgumentException if the encoder does not read that sense
     */
    public void addSenseInput(String sense, Memory memory) {
        if (!encoder.senses().contains(sense)) {
            throw new IllegalArgumentException("the encoder " + encoder + " reads the senses " + encoder.senses()
                    + ", not " + sense);
        }
        senseMemories.put(sense, Objects.requireNonNull(memory, "memory"));
        addInput(memory);
    }

    /** @param reader turns the salience memory's information into the 8 salience values */
    public void setSalienceReader(Function<Object, double[]> reader) {
        this.salienceReader = Objects.requireNonNull(reader, "reader");
    }

    /** @param reader turns the sonar memory's information into the 8 readings in metres */
    public void setSonarReader(Function<Object, double[]> reader) {
        this.sonarReader = Objects.requireNonNull(reader, "reader");
    }

    /**
     * @return the discretiser of eq. 7.1
     * @throws IllegalStateException when the encoder is another one ({@link #getEncoder()})
     */
    public StateDiscretiser getDiscretiser() {
        if (encoder instanceof StateDiscretiser d) {
            return d;
        }
        throw new IllegalStateException("codelet '" + getName() + "' encodes with " + encoder
                + ", not a StateDiscretiser");
    }

    /** @return the encoder */
    public StateEncoder getEncoder() {
        return encoder;
    }

    private String named(String name, String what, String setter) {
        if (name == null) {
            throw new IllegalStateException("codelet '" + getName() + "' reads the " + what
                    + " but was given no memory name for it: call " + setter);
        }
        return name;
    }

    @Override
    public void accessMemoryObjects() {
        if (inputs.contains(StateEncoder.Input.SALIENCE)) {
            salience = requireInput(named(salienceName, "salience map", "setSalienceMemoryName"));
        }
        if (inputs.contains(StateEncoder.Input.SONAR)) {
            sonar = requireInput(sonarName);
        }
        if (inputs.contains(StateEncoder.Input.WINNER)) {
            winner = requireInput(named(winnerName, "winner", "setWinnerMemoryName"));
        }
        for (String s : encoder.senses()) {
            if (!senseMemories.containsKey(s)) {
                throw new IllegalStateException("codelet '" + getName() + "': the encoder reads the sense " + s
                        + " but was given no memory for it: call addSenseInput");
            }
        }
        state = requireOutput(LearnerCodelet.STATE_MEMORY);
    }

    @Override
    public void calculateActivation() {
        // Runs every cycle: the default activation 0 meets the default threshold 0.
    }

    @Override
    public void proc() {
        salienceNow = salience == null ? null : read(salience, salienceReader);
        sonarNow = null;
        if (sonar != null) {
            double[] metres = read(sonar, sonarReader);
            if (sonarScratch == null || sonarScratch.length != metres.length) {
                sonarScratch = new double[metres.length];
            }
            for (int i = 0; i < metres.length; i++) {
                sonarScratch[i] = metres[i] / sonarRange;
            }
            sonarNow = sonarScratch;
        }
        winnerNow = winner == null ? -1 : readWinner(winner);
        int e;
        try {
            e = encoder.encode(this);
        } catch (IllegalArgumentException ex) {
            throw new IllegalArgumentException("codelet '" + getName() + "': " + ex.getMessage(), ex);
        }
        if (e < 0 || e >= encoder.stateCount()) {
            throw new IllegalStateException("codelet '" + getName() + "': " + encoder + " returned state " + e
                    + ", outside [0, " + encoder.stateCount() + ")");
        }
        state.setI(e);
    }

    /** @return this cycle's salience values (during {@link #proc()}) */
    @Override
    public double[] salience() {
        return salienceNow;
    }

    /** @return this cycle's normalised range readings (during {@link #proc()}) */
    @Override
    public double[] sonar() {
        return sonarNow;
    }

    /** @return this cycle's winner index, or −1 (during {@link #proc()}) */
    @Override
    public int winner() {
        return winnerNow;
    }

    /**
     * @return the current value of a sense's reading memory (during {@link #proc()})
     * @throws IllegalArgumentException if the encoder does not read that sense
     * @throws IllegalStateException    if the memory holds no value yet
     */
    @Override
    public Object sense(String name) {
        Memory m = senseMemories.get(name);
        if (m == null) {
            throw new IllegalArgumentException("the encoder " + encoder + " reads the senses " + encoder.senses()
                    + ", not " + name);
        }
        Object info = m.getI();
        if (info == null) {
            throw new IllegalStateException("codelet '" + getName() + "': memory '" + m.getName() + "' holds no value yet");
        }
        return info;
    }

    private int readWinner(Memory m) {
        Object info = m.getI();
        if (info == null) {
            return -1;
        }
        if (info instanceof Number num) {
            return Math.max(-1, num.intValue());
        }
        throw new IllegalStateException("codelet '" + getName() + "': memory '" + m.getName() + "' holds a "
                + info.getClass().getName() + ", not a winner index");
    }

    private double[] read(Memory m, Function<Object, double[]> reader) {
        Object info = m.getI();
        if (info == null) {
            throw new IllegalStateException("codelet '" + getName() + "': memory '" + m.getName() + "' holds no value yet");
        }
        double[] v = reader.apply(info);
        if (v == null) {
            throw new IllegalStateException("codelet '" + getName() + "': memory '" + m.getName()
                    + "' holds a " + info.getClass().getName() + " its reader cannot turn into values");
        }
        return v;
    }

    private static double[] asDoubles(Object info) {
        if (info instanceof TimedMap m) {
            return m.toArray();
        }
        return info instanceof double[] ? (double[]) info : null;
    }
}

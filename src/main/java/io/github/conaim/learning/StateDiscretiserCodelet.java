package io.github.conaim.learning;

import io.github.conaim.attention.pioneer.AttentionPathway;
import io.github.conaim.core.Codelet;
import io.github.conaim.core.Memory;
import io.github.conaim.robot.codelets.GetSonarCodelet;
import io.github.conaim.sensory.TimedMap;
import java.util.Objects;
import java.util.function.Function;

/**
 * Perception of the learner's state: reads the salience map and/or the sonar memory, discretises
 * them with a {@link StateDiscretiser} (eq. 7.1) and writes the state index, an {@link Integer},
 * to the {@value LearnerCodelet#STATE_MEMORY} memory. Run it in the LEARNING phase before the
 * {@link LearnerCodelet}, after attention.
 *
 * <p>Inputs, by name: {@value AttentionPathway#SALIENCE_MAP} (the pathway's {@link TimedMap}, or a
 * {@code double[]}, of 8 values, needed by SALIENCE and SALIENCE_SONAR) and
 * {@value GetSonarCodelet#OUTPUT} (a {@code double[]} of 8 readings in
 * metres, divided here by the sonar range; needed by SONAR and SALIENCE_SONAR). Memories holding
 * another type are adapted with {@link #setSalienceReader(Function)} / {@link #setSonarReader(Function)}.
 */
public class StateDiscretiserCodelet extends Codelet {

    /** @deprecated the name belongs to its writer: use {@link AttentionPathway#SALIENCE_MAP} */
    @Deprecated
    public static final String SALIENCE_MAP_MEMORY = AttentionPathway.SALIENCE_MAP;
    /** @deprecated the name belongs to its writer: use {@link GetSonarCodelet#OUTPUT} */
    @Deprecated
    public static final String SONAR_MEMORY = GetSonarCodelet.OUTPUT;

    private final StateDiscretiser discretiser;
    private final double sonarRange;
    private String salienceName = AttentionPathway.SALIENCE_MAP;
    private String sonarName = GetSonarCodelet.OUTPUT;
    private Function<Object, double[]> salienceReader = StateDiscretiserCodelet::asDoubles;
    private Function<Object, double[]> sonarReader = StateDiscretiserCodelet::asDoubles;
    private Memory salience;
    private Memory sonar;
    private Memory state;
    private double[] sonarScratch;

    /**
     * @param discretiser the state function
     * @param sonarRange  the sonar's maximum range in metres (SPEC §3: 1 m), positive
     */
    public StateDiscretiserCodelet(StateDiscretiser discretiser, double sonarRange) {
        this.discretiser = Objects.requireNonNull(discretiser, "discretiser");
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

    /** @param reader turns the salience memory's information into the 8 salience values */
    public void setSalienceReader(Function<Object, double[]> reader) {
        this.salienceReader = Objects.requireNonNull(reader, "reader");
    }

    /** @param reader turns the sonar memory's information into the 8 readings in metres */
    public void setSonarReader(Function<Object, double[]> reader) {
        this.sonarReader = Objects.requireNonNull(reader, "reader");
    }

    /** @return the discretiser */
    public StateDiscretiser getDiscretiser() {
        return discretiser;
    }

    @Override
    public void accessMemoryObjects() {
        StateMode mode = discretiser.mode();
        if (mode != StateMode.SONAR) {
            salience = requireInput(salienceName);
        }
        if (mode != StateMode.SALIENCE) {
            sonar = requireInput(sonarName);
        }
        state = requireOutput(LearnerCodelet.STATE_MEMORY);
    }

    @Override
    public void calculateActivation() {
        // Runs every cycle: the default activation 0 meets the default threshold 0.
    }

    @Override
    public void proc() {
        double[] s = salience == null ? null : read(salience, salienceReader);
        double[] n = null;
        if (sonar != null) {
            double[] metres = read(sonar, sonarReader);
            if (sonarScratch == null || sonarScratch.length != metres.length) {
                sonarScratch = new double[metres.length];
            }
            for (int i = 0; i < metres.length; i++) {
                sonarScratch[i] = metres[i] / sonarRange;
            }
            n = sonarScratch;
        }
        int e;
        try {
            e = discretiser.encode(s, n);
        } catch (IllegalArgumentException ex) {
            throw new IllegalArgumentException("codelet '" + getName() + "': " + ex.getMessage(), ex);
        }
        state.setI(e);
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

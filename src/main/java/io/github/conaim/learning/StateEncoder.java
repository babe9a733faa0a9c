package io.github.conaim.learning;

import java.util.Objects;
import java.util.Set;

/**
 * Turns what an agent senses into the state index of a tabular learner. The
 * {@link StateDiscretiserCodelet} reads the memories an encoder asks for ({@link #inputs()}), hands
 * them over as {@link Readings} and writes the index to {@value LearnerCodelet#STATE_MEMORY}.
 *
 * <p>Built in ({@link StateMode}): the thesis's encoders of eq. 7.1 ({@link StateDiscretiser}:
 * salience, min–max or absolute levels; sonar; salience + sonar) and attentional encoders beyond
 * the thesis ({@link FocusEncoder}: the focus of attention crossed with what avoiding needs). An
 * encoder of one's own implements this interface (it may read any of the agent's senses by name,
 * {@link #senses()}) and reaches an agent through a {@link Factory}
 * given to {@code AgentSpec}:
 *
 * <pre>{@code
 * StateEncoder.Factory nearest = shape -> new StateEncoder() {   // the index of the nearest sonar
 *     public Set<Input> inputs() { return Set.of(Input.SONAR); }
 *     public int stateCount() { return shape.sonarCount(); }
 *     public int encode(Readings r) {
 *         double[] n = r.sonar();
 *         int best = 0;
 *         for (int i = 1; i < n.length; i++) if (n[i] < n[best]) best = i;
 *         return best;
 *     }
 * };
 * }</pre>
 */
public interface StateEncoder {

    /** What an encoder can read. */
    enum Input {
        /** The salience map L, one value per sonar direction. */
        SALIENCE,
        /** The range readings divided by the sensors' range (1 is nothing within reach). */
        SONAR,
        /** The attentional winner's index, −1 when there is none. */
        WINNER
    }

    /** The values of one cycle, read from the memories the encoder asked for. */
    interface Readings {
        /** @return the salience map (only when {@link Input#SALIENCE} was asked for), not to be changed */
        double[] salience();

        /** @return the normalised range readings (only when {@link Input#SONAR} was asked for), not to be changed */
        double[] sonar();

        /** @return the winner's index, or −1 (only meaningful when {@link Input#WINNER} was asked for) */
        int winner();

        /**
         * @param name a sense's name the encoder asked for ({@link StateEncoder#senses()})
         * @return the current value of the sense's reading memory (for the built-in touch sense a
         *         {@code robot.BumperReading}, for hearing a {@code double[]}), not to be changed
         * @throws IllegalArgumentException if the encoder did not ask for that sense
         */
        default Object sense(String name) {
            throw new IllegalArgumentException("the encoder did not ask for the sense " + name);
        }
    }

    /**
     * What an encoder is built for: the body's range sensors and the learner's discretisation.
     *
     * @param sonarCount the number of range sensors (and salience values), positive
     * @param tau        levels per dimension τ, at least 2
     * @param lambda     level width λ, positive
     * @param scaling    how salience values become levels (eq. 7.1's min–max, or absolute)
     */
    record Shape(int sonarCount, int tau, double lambda, StateDiscretiser.SalienceScaling scaling) {

        /** The Pioneer's 8 sonars with τ and λ, min–max salience levels. */
        public static Shape pioneer(int tau, double lambda) {
            return new Shape(StateDiscretiser.DEFAULT_DIMENSION, tau, lambda, StateDiscretiser.SalienceScaling.MIN_MAX);
        }

        /** @throws IllegalArgumentException naming the component out of range */
        public Shape {
            if (sonarCount <= 0) {
                throw new IllegalArgumentException("sonarCount must be positive, got " + sonarCount);
            }
            if (tau < 2) {
                throw new IllegalArgumentException("tau must be at least 2, got " + tau);
            }
            if (!(lambda > 0) || !Double.isFinite(lambda)) {
                throw new IllegalArgumentException("lambda must be positive and finite, got " + lambda);
            }
            Objects.requireNonNull(scaling, "scaling");
        }

        /** @return the first central sensor: index 2 of the Pioneer's 8 (SPEC §6), {@code n/4} in general */
        public int centralFrom() {
            return sonarCount / 4;
        }

        /** @return the last central sensor, inclusive: index 5 of 8, {@code n − 1 − n/4} in general */
        public int centralTo() {
            return sonarCount - 1 - sonarCount / 4;
        }
    }

    /** Makes an agent's encoder for its body; {@link StateMode}'s constants are the built-in ones. */
    @FunctionalInterface
    interface Factory {
        /**
         * @param shape the body's sensors and the learner's discretisation
         * @return the encoder
         * @throws IllegalArgumentException if the encoder cannot be built for that shape
         */
        StateEncoder create(Shape shape);
    }

    /** @return the inputs {@link #encode} reads */
    Set<Input> inputs();

    /**
     * @return the names of the agent's senses whose readings {@link #encode} reads through
     *         {@link Readings#sense(String)} (none by default); building the agent fails, naming
     *         the sense, when the agent lacks one
     */
    default Set<String> senses() {
        return Set.of();
    }

    /** @return the number of states: {@link #encode} returns values in [0, stateCount) */
    int stateCount();

    /**
     * @param readings the current values of {@link #inputs()}
     * @return the state index, in [0, {@link #stateCount()})
     * @throws IllegalArgumentException naming the input and index of a missing, short or non-finite value
     */
    int encode(Readings readings);
}

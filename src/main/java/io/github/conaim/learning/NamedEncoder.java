package io.github.conaim.learning;

import java.util.Locale;
import java.util.Objects;
import java.util.regex.Pattern;

/**
 * A state encoder with a name: a configuration's mode, which labels its results
 * ({@code EXP02-salience}, {@code BUMP01-bumped-sonar}). The built-in ones are {@link StateMode}'s
 * constants; one of one's own is {@link #of(String, boolean, StateEncoder.Factory)}, which an
 * experiment of one's own lists among its modes.
 */
public interface NamedEncoder extends StateEncoder.Factory {

    /** @return the name, upper case with underscores, e.g. {@code SONAR_NEAREST} */
    String name();

    /** @return whether the encoder goes beyond the thesis (the thesis has only the first three modes) */
    boolean beyondThesis();

    /** @return whether the encoder needs the attention pathway (the salience map or the winner) */
    boolean needsAttention();

    /**
     * @param tau        levels per dimension τ
     * @param sonarCount the number of range sensors
     * @return the number of states, or {@link Long#MAX_VALUE} when it overflows a long
     */
    long stateCount(int tau, int sonarCount);

    /** @return the name as results and the command line write it, e.g. {@code sonar-nearest} */
    default String slug() {
        return name().toLowerCase(Locale.ROOT).replace('_', '-');
    }

    /**
     * An encoder of one's own under a name.
     *
     * @param name           upper-case letters, digits and underscores, starting with a letter, not
     *                       a built-in mode's
     * @param needsAttention whether it reads the salience map or the winner
     * @param factory        makes it for a body and a discretisation
     * @return the named encoder; its state count is the one its encoder reports when built with
     *         λ = 0.2 and min–max salience levels
     * @throws IllegalArgumentException if the name is not of that form or is a built-in mode's
     */
    static NamedEncoder of(String name, boolean needsAttention, StateEncoder.Factory factory) {
        return new Own(name, needsAttention, factory);
    }

    /**
     * An encoder of one's own ({@link #of}).
     *
     * @param name           its name
     * @param needsAttention whether it reads the salience map or the winner
     * @param factory        makes it
     */
    record Own(String name, boolean needsAttention, StateEncoder.Factory factory) implements NamedEncoder {

        private static final Pattern NAME = Pattern.compile("[A-Z][A-Z0-9_]{0,39}");

        /** @throws IllegalArgumentException naming the bad name */
        public Own {
            Objects.requireNonNull(name, "name");
            Objects.requireNonNull(factory, "factory");
            if (!NAME.matcher(name).matches()) {
                throw new IllegalArgumentException("an encoder's name is upper-case letters, digits and underscores,"
                        + " starting with a letter, at most 40 characters; got '" + name + "'");
            }
            for (StateMode m : StateMode.values()) {
                if (m.name().equals(name)) {
                    throw new IllegalArgumentException("the encoder name " + name + " is a built-in mode's");
                }
            }
        }

        @Override
        public boolean beyondThesis() {
            return true;
        }

        @Override
        public long stateCount(int tau, int sonarCount) {
            return create(new StateEncoder.Shape(sonarCount, tau, 0.2, StateDiscretiser.SalienceScaling.MIN_MAX))
                    .stateCount();
        }

        @Override
        public StateEncoder create(StateEncoder.Shape shape) {
            return factory.create(shape);
        }

        /** Equal when the names are: a name labels one encoder in results. */
        @Override
        public boolean equals(Object o) {
            return o instanceof Own other && other.name.equals(name);
        }

        @Override
        public int hashCode() {
            return name.hashCode();
        }

        @Override
        public String toString() {
            return name;
        }
    }
}

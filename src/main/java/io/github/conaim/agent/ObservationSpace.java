package io.github.conaim.agent;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;

/**
 * What an {@link Environment.Observation} holds, field by field ({@link Environment#observationSpace()}).
 *
 * @param sonar    the range readings
 * @param laser    the laser readings, or {@link Space.Absent} for a non-attentive agent
 * @param salience the salience map, or {@link Space.Absent} for a non-attentive agent
 * @param winner   the attentional winner, −1 for none
 * @param state    the discretised state
 */
public record ObservationSpace(Space.Box sonar, Space laser, Space salience, Space.Discrete winner,
        Space.Discrete state) {

    /** @throws NullPointerException if a field is missing; laser and salience are a box or absent */
    public ObservationSpace {
        Objects.requireNonNull(sonar, "sonar");
        requireBoxOrAbsent(laser, "laser");
        requireBoxOrAbsent(salience, "salience");
        Objects.requireNonNull(winner, "winner");
        Objects.requireNonNull(state, "state");
    }

    /** @return the fields in the observation's order: sonar, laser, salience, winner, state */
    public List<Space> fields() {
        return List.of(sonar, laser, salience, winner, state);
    }

    /**
     * @param name a field's name
     * @return its space
     * @throws IllegalArgumentException naming the fields if there is none of that name
     */
    public Space field(String name) {
        for (Space s : fields()) {
            if (s.name().equals(name)) {
                return s;
            }
        }
        throw new IllegalArgumentException("no observation field " + name + "; the fields are sonar, laser,"
                + " salience, winner, state");
    }

    /** @return whether every field of {@code o} lies in its space ({@link #violations} is empty) */
    public boolean contains(Environment.Observation o) {
        return violations(o).isEmpty();
    }

    /**
     * @param o an observation
     * @return one line per field of {@code o} outside its space (wrong length, a value out of
     *         range, a value where the field is absent or none where it is present); empty when
     *         there is none
     */
    public List<String> violations(Environment.Observation o) {
        List<String> out = new ArrayList<>();
        check(sonar, o.sonar(), out);
        check(laser, o.laser(), out);
        check(salience, o.salience(), out);
        if (!winner.contains(o.winner())) {
            out.add("winner " + o.winner() + " is outside [" + winner.low() + ", " + winner.high() + "]");
        }
        if (!state.contains(o.state())) {
            out.add("state " + o.state() + " is outside [" + state.low() + ", " + state.high() + "]");
        }
        return out;
    }

    private static void check(Space space, double[] value, List<String> out) {
        if (space instanceof Space.Absent a) {
            if (value != null) {
                out.add(a.name() + " is absent from this environment but the observation holds " + value.length
                        + " values");
            }
        } else if (space instanceof Space.Box b && !b.contains(value)) {
            out.add(b.name() + " " + (value == null ? "is null" : Arrays.toString(value)) + ": expected "
                    + b.size() + " values in [" + b.low() + ", " + b.high() + "]");
        }
    }

    private static void requireBoxOrAbsent(Space s, String what) {
        Objects.requireNonNull(s, what);
        if (s instanceof Space.Discrete) {
            throw new IllegalArgumentException(what + " is an array (a box) or absent, not " + s);
        }
    }
}

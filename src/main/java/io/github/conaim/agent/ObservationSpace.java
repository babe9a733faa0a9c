package io.github.conaim.agent;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.random.RandomGenerator;

/**
 * What an {@link Environment.Observation} holds, field by field ({@link Environment#observationSpace()}),
 * Gymnasium's {@code Dict} space: an ordered map from a field's name to its {@link Space}. The
 * fields are {@code sonar}, {@code laser}, then each further sense that declares an observation
 * space ({@link Sense#observationSpace}: the built-in touch and hearing, or a sense of one's own),
 * in the spec's order, then {@code salience}, {@code winner} and {@code state}. A non-attentive
 * agent's laser and salience are {@link Space.Absent}.
 *
 * <p>{@link #flat()} is the flat box an observation flattens to ({@link #flatten}): every present
 * field in order, a box's elements, a discrete field's value as one real.
 */
public final class ObservationSpace {

    private final Map<String, Space> fields;
    private final Space.FlatBox flat;

    /**
     * The thesis's five fields.
     *
     * @param sonar    the range readings
     * @param laser    the laser readings, or {@link Space.Absent} for a non-attentive agent
     * @param salience the salience map, or {@link Space.Absent} for a non-attentive agent
     * @param winner   the attentional winner, −1 for none
     * @param state    the discretised state
     */
    public ObservationSpace(Space.Box sonar, Space laser, Space salience, Space.Discrete winner, Space.Discrete state) {
        this(List.of(Objects.requireNonNull(sonar, "sonar"), requireBoxOrAbsent(laser, "laser"),
                requireBoxOrAbsent(salience, "salience"), Objects.requireNonNull(winner, "winner"),
                Objects.requireNonNull(state, "state")));
    }

    /**
     * @param fields the fields in order, at least one; {@code laser} and {@code salience}, when
     *               there, are a box or absent (a wrapper's space may hold other fields only, e.g.
     *               one flat box)
     * @throws IllegalArgumentException on no field, two fields of one name or a mistyped field
     */
    public ObservationSpace(List<? extends Space> fields) {
        Map<String, Space> m = new LinkedHashMap<>();
        for (Space s : fields) {
            if (m.put(s.name(), s) != null) {
                throw new IllegalArgumentException("two observation fields are named " + s.name());
            }
        }
        if (m.isEmpty()) {
            throw new IllegalArgumentException("an observation space needs at least one field");
        }
        this.fields = Collections.unmodifiableMap(m);
        for (String name : List.of("laser", "salience")) {
            if (m.containsKey(name)) {
                requireBoxOrAbsent(m.get(name), name);
            }
        }
        this.flat = flatSpace(m.values());
    }

    private static Space.FlatBox flatSpace(Iterable<Space> fields) {
        List<Double> low = new ArrayList<>();
        List<Double> high = new ArrayList<>();
        List<String> labels = new ArrayList<>();
        List<Boolean> whole = new ArrayList<>();
        for (Space s : fields) {
            if (s instanceof Space.Box b) {
                for (int i = 0; i < b.size(); i++) {
                    low.add(b.low());
                    high.add(b.high());
                    labels.add(b.name() + "[" + i + "]");
                    whole.add(false);
                }
            } else if (s instanceof Space.Discrete d) {
                low.add((double) d.low());
                high.add((double) d.high());
                labels.add(d.name());
                whole.add(true);
            } else if (s instanceof Space.FlatBox f) {
                for (int i = 0; i < f.size(); i++) {
                    low.add(f.low()[i]);
                    high.add(f.high()[i]);
                    labels.add(f.name() + "." + f.labels().get(i));
                    whole.add(f.whole()[i]);
                }
            }
        }
        boolean[] w = new boolean[whole.size()];
        for (int i = 0; i < w.length; i++) {
            w[i] = whole.get(i);
        }
        return new Space.FlatBox("observation", low.stream().mapToDouble(Double::doubleValue).toArray(),
                high.stream().mapToDouble(Double::doubleValue).toArray(), labels, w,
                "every present field of the observation in order: a box's elements, a discrete field's value");
    }

    /** @return the range readings' space, or null for a space without that box */
    public Space.Box sonar() {
        return fields.get("sonar") instanceof Space.Box b ? b : null;
    }

    /** @return the laser's space, {@link Space.Absent}, or null for a space without that field */
    public Space laser() {
        return fields.get("laser");
    }

    /** @return the salience map's space, {@link Space.Absent}, or null for a space without that field */
    public Space salience() {
        return fields.get("salience");
    }

    /** @return the winner's space, or null for a space without that discrete field */
    public Space.Discrete winner() {
        return fields.get("winner") instanceof Space.Discrete d ? d : null;
    }

    /** @return the state's space, or null for a space without that discrete field */
    public Space.Discrete state() {
        return fields.get("state") instanceof Space.Discrete d ? d : null;
    }

    /** @return the fields in the observation's order (absent ones included) */
    public List<Space> fields() {
        return List.copyOf(fields.values());
    }

    /** @return the names of the fields an observation holds (the absent ones left out), in order */
    public List<String> names() {
        List<String> out = new ArrayList<>();
        fields.forEach((k, v) -> {
            if (!(v instanceof Space.Absent)) {
                out.add(k);
            }
        });
        return out;
    }

    /**
     * @param name a field's name
     * @return its space
     * @throws IllegalArgumentException naming the fields if there is none of that name
     */
    public Space field(String name) {
        Space s = fields.get(name);
        if (s == null) {
            throw new IllegalArgumentException("no observation field " + name + "; the fields are "
                    + String.join(", ", fields.keySet()));
        }
        return s;
    }

    /** @return the flat box {@link #flatten} fills */
    public Space.FlatBox flat() {
        return flat;
    }

    /**
     * Writes {@code o}'s fields into {@code out} from {@code offset}, in {@link #flat()}'s layout; a
     * present field the observation lacks is written as NaN.
     *
     * @return the offset after the last element written
     * @throws IllegalArgumentException if a box field has another length
     */
    public int flatten(Environment.Observation o, double[] out, int offset) {
        int k = offset;
        for (Space s : fields.values()) {
            if (s instanceof Space.Discrete) {
                Integer v = o.discrete(s.name());
                out[k++] = v == null ? Double.NaN : v;
            } else if (!(s instanceof Space.Absent)) {
                int n = s.flatSize();
                double[] v = o.box(s.name());
                if (v == null) {
                    Arrays.fill(out, k, k + n, Double.NaN);
                } else if (v.length != n) {
                    throw new IllegalArgumentException("observation field " + s.name() + " has " + v.length
                            + " values, its space " + n);
                } else {
                    System.arraycopy(v, 0, out, k, n);
                }
                k += n;
            }
        }
        return k;
    }

    /** @return {@code o} flattened into a new array of {@link #flat()}'s size */
    public double[] flatten(Environment.Observation o) {
        double[] out = new double[flat.size()];
        flatten(o, out, 0);
        return out;
    }

    /**
     * @param random the generator, e.g. {@link Environment#random()}
     * @return an observation whose every field is drawn from its space ({@link Space#sample})
     */
    public Environment.Observation sample(RandomGenerator random) {
        Map<String, Object> values = new LinkedHashMap<>();
        for (Space s : fields.values()) {
            if (!(s instanceof Space.Absent)) {
                values.put(s.name(), s.sample(random));
            }
        }
        return Environment.Observation.of(values);
    }

    /** @return whether every field of {@code o} lies in its space ({@link #violations} is empty) */
    public boolean contains(Environment.Observation o) {
        return violations(o).isEmpty();
    }

    /**
     * @param o an observation
     * @return one line per field of {@code o} outside its space (wrong length, a value out of
     *         range, a value where the field is absent or none where it is present, a field this
     *         space does not have); empty when there is none
     */
    public List<String> violations(Environment.Observation o) {
        List<String> out = new ArrayList<>();
        for (Space s : fields.values()) {
            Object v = o.get(s.name());
            if (s instanceof Space.Absent a) {
                if (v != null) {
                    out.add(a.name() + " is absent from this environment but the observation holds "
                            + (v instanceof double[] d ? d.length + " values" : String.valueOf(v)));
                }
            } else if (s instanceof Space.Discrete d) {
                if (!d.containsValue(v)) {
                    out.add(d.name() + " " + v + " is outside [" + d.low() + ", " + d.high() + "]");
                }
            } else if (!s.containsValue(v)) {
                out.add(s.name() + " " + (v == null ? "is null" : describe(v)) + ": expected " + s.flatSize()
                        + " values in " + bounds(s));
            }
        }
        for (String name : o.names()) {
            if (!fields.containsKey(name)) {
                out.add(name + " is not a field of this space (" + String.join(", ", fields.keySet()) + ")");
            }
        }
        return out;
    }

    private static String bounds(Space s) {
        return s instanceof Space.Box b ? "[" + b.low() + ", " + b.high() + "]" : "its bounds";
    }

    private static String describe(Object v) {
        return v instanceof double[] d ? Arrays.toString(d) : String.valueOf(v);
    }

    private static Space requireBoxOrAbsent(Space s, String what) {
        Objects.requireNonNull(s, what);
        if (!(s instanceof Space.Box) && !(s instanceof Space.Absent)) {
            throw new IllegalArgumentException(what + " is an array (a box) or absent, not " + s);
        }
        return s;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof ObservationSpace s && fields.equals(s.fields);
    }

    @Override
    public int hashCode() {
        return fields.hashCode();
    }

    @Override
    public String toString() {
        return "ObservationSpace" + fields.values();
    }
}

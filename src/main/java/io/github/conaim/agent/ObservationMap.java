package io.github.conaim.agent;

import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;

/**
 * The fields of an {@link Environment.Observation}: names and values ({@code double[]} or
 * {@link Integer}) in order, immutable. Two arrays rather than a map: an observation has a handful
 * of fields, and one is made per step.
 */
final class ObservationMap {

    private static final String[] THESIS = {"sonar", "laser", "salience", "winner", "state"};
    private static final String[] NON_ATTENTIVE = {"sonar", "winner", "state"};

    private final String[] names;
    private final Object[] values;

    private ObservationMap(String[] names, Object[] values) {
        this.names = names;
        this.values = values;
    }

    static ObservationMap thesis(double[] sonar, double[] laser, double[] salience, int winner, int state) {
        if (sonar != null && laser != null && salience != null) {
            return new ObservationMap(THESIS, new Object[] {sonar.clone(), laser.clone(), salience.clone(), winner, state});
        }
        if (sonar != null && laser == null && salience == null) {
            return new ObservationMap(NON_ATTENTIVE, new Object[] {sonar.clone(), winner, state});
        }
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("sonar", sonar);
        m.put("laser", laser);
        m.put("salience", salience);
        m.put("winner", winner);
        m.put("state", state);
        return of(m);
    }

    static ObservationMap of(Map<String, ?> fields) {
        String[] n = new String[fields.size()];
        Object[] v = new Object[fields.size()];
        int k = 0;
        for (Map.Entry<String, ?> e : fields.entrySet()) {
            String name = Objects.requireNonNull(e.getKey(), "field name");
            Object value = e.getValue();
            if (value instanceof double[] d) {
                value = d.clone();
            } else if (value != null && !(value instanceof Integer)) {
                throw new IllegalArgumentException("observation field " + name + " holds a "
                        + value.getClass().getName() + ", not a double[] or an Integer");
            }
            if (value != null) {
                n[k] = name;
                v[k++] = value;
            }
        }
        return new ObservationMap(Arrays.copyOf(n, k), Arrays.copyOf(v, k));
    }

    private Object raw(String name) {
        for (int i = 0; i < names.length; i++) {
            if (names[i].equals(name)) {
                return values[i];
            }
        }
        return null;
    }

    List<String> names() {
        return List.of(names);
    }

    Object get(String name) {
        Object v = raw(name);
        return v instanceof double[] d ? d.clone() : v;
    }

    double[] box(String name) {
        return raw(name) instanceof double[] d ? d.clone() : null;
    }

    Integer discrete(String name) {
        return raw(name) instanceof Integer i ? i : null;
    }

    double[] flatten() {
        int n = 0;
        for (Object v : values) {
            n += v instanceof double[] d ? d.length : 1;
        }
        double[] out = new double[n];
        int k = 0;
        for (Object v : values) {
            if (v instanceof double[] d) {
                System.arraycopy(d, 0, out, k, d.length);
                k += d.length;
            } else {
                out[k++] = (Integer) v;
            }
        }
        return out;
    }

    @Override
    public boolean equals(Object o) {
        if (!(o instanceof ObservationMap b) || !Arrays.equals(names, b.names)) {
            return false;
        }
        for (int i = 0; i < values.length; i++) {
            Object x = values[i];
            Object y = b.values[i];
            if (x instanceof double[] dx ? !(y instanceof double[] dy && Arrays.equals(dx, dy)) : !x.equals(y)) {
                return false;
            }
        }
        return true;
    }

    @Override
    public int hashCode() {
        int h = 1;
        for (int i = 0; i < values.length; i++) {
            Object v = values[i];
            h = 31 * h + (names[i].hashCode() ^ (v instanceof double[] d ? Arrays.hashCode(d) : v.hashCode()));
        }
        return h;
    }

    /** The thesis's fields as they always printed, then any other field. */
    @Override
    public String toString() {
        double[] laser = box("laser");
        Integer winner = discrete("winner");
        Integer state = discrete("state");
        StringBuilder b = new StringBuilder("Observation[sonar=").append(Arrays.toString(box("sonar")))
                .append(", laser=").append(laser == null ? "null" : laser.length + " rays")
                .append(", salience=").append(Arrays.toString(box("salience")))
                .append(", winner=").append(winner == null ? -1 : winner)
                .append(", state=").append(state == null ? -1 : state);
        for (int i = 0; i < names.length; i++) {
            if (!Environment.THESIS_FIELDS.contains(names[i])) {
                Object v = values[i];
                b.append(", ").append(names[i]).append('=')
                        .append(v instanceof double[] d ? Arrays.toString(d) : String.valueOf(v));
            }
        }
        return b.append(']').toString();
    }
}

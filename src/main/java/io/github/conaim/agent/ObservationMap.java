package io.github.conaim.agent;

import java.util.Arrays;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;

/** The fields of an {@link Environment.Observation}: name to {@code double[]} or {@link Integer}, in order, immutable. */
final class ObservationMap {

    private final Map<String, Object> fields;

    private ObservationMap(Map<String, Object> fields) {
        this.fields = Collections.unmodifiableMap(fields);
    }

    static ObservationMap thesis(double[] sonar, double[] laser, double[] salience, int winner, int state) {
        Map<String, Object> m = new LinkedHashMap<>();
        putCopy(m, "sonar", sonar);
        putCopy(m, "laser", laser);
        putCopy(m, "salience", salience);
        m.put("winner", winner);
        m.put("state", state);
        return new ObservationMap(m);
    }

    private static void putCopy(Map<String, Object> m, String name, double[] v) {
        if (v != null) {
            m.put(name, v.clone());
        }
    }

    static ObservationMap of(Map<String, ?> fields) {
        Map<String, Object> m = new LinkedHashMap<>();
        fields.forEach((k, v) -> {
            Objects.requireNonNull(k, "field name");
            if (v instanceof double[] d) {
                m.put(k, d.clone());
            } else if (v instanceof Integer i) {
                m.put(k, i);
            } else if (v != null) {
                throw new IllegalArgumentException("observation field " + k + " holds a " + v.getClass().getName()
                        + ", not a double[] or an Integer");
            }
        });
        return new ObservationMap(m);
    }

    List<String> names() {
        return List.copyOf(fields.keySet());
    }

    Object get(String name) {
        Object v = fields.get(name);
        return v instanceof double[] d ? d.clone() : v;
    }

    double[] box(String name) {
        return fields.get(name) instanceof double[] d ? d.clone() : null;
    }

    Integer discrete(String name) {
        return fields.get(name) instanceof Integer i ? i : null;
    }

    double[] flatten() {
        int n = 0;
        for (Object v : fields.values()) {
            n += v instanceof double[] d ? d.length : 1;
        }
        double[] out = new double[n];
        int k = 0;
        for (Object v : fields.values()) {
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
        if (!(o instanceof ObservationMap b) || !names().equals(b.names())) {
            return false;
        }
        for (Map.Entry<String, Object> e : fields.entrySet()) {
            Object x = e.getValue();
            Object y = b.fields.get(e.getKey());
            if (x instanceof double[] dx ? !(y instanceof double[] dy && Arrays.equals(dx, dy)) : !x.equals(y)) {
                return false;
            }
        }
        return true;
    }

    @Override
    public int hashCode() {
        int h = 1;
        for (Map.Entry<String, Object> e : fields.entrySet()) {
            Object v = e.getValue();
            h = 31 * h + (e.getKey().hashCode() ^ (v instanceof double[] d ? Arrays.hashCode(d) : v.hashCode()));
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
        for (Map.Entry<String, Object> e : fields.entrySet()) {
            if (!Environment.THESIS_FIELDS.contains(e.getKey())) {
                Object v = e.getValue();
                b.append(", ").append(e.getKey()).append('=')
                        .append(v instanceof double[] d ? Arrays.toString(d) : String.valueOf(v));
            }
        }
        return b.append(']').toString();
    }
}

package io.github.conaim.experiment;

import io.github.conaim.core.io.Range;
import java.util.Arrays;

/**
 * The checks {@link ExperimentConfig} makes of its fields: each throws an
 * {@link IllegalArgumentException} naming the source, the field, the rule and the value.
 */
final class ExperimentConfigChecks {

    private ExperimentConfigChecks() {
    }

    static void wheels(String source, String field, double[] v) {
        if (v == null || v.length != 2 || !Double.isFinite(v[0]) || !Double.isFinite(v[1])) {
            throw bad(source, field, v == null ? "null" : Arrays.toString(v),
                    "must be two finite wheel speeds [left, right] in rad/s");
        }
        for (int i = 0; i < 2; i++) {
            String p = Range.WHEEL_SPEED.problem(v[i]);
            if (p != null) {
                throw new IllegalArgumentException(source + ": field '" + field + "[" + i + "]' " + p
                        + " (the wheels' limit)");
            }
        }
    }

    static void reward(String source, String field, double v) {
        finite(source, field, v);
        range(source, field, v, Range.REWARD);
    }

    static void range(String source, String field, double v, Range r) {
        String p = r.problem(v);
        if (p != null) {
            throw new IllegalArgumentException(source + ": field '" + field + "' " + p);
        }
    }

    static void notNull(String source, String field, Object v, Enum<?>[] values) {
        if (v == null) {
            throw bad(source, field, "null", "must be " + ExperimentConfigJson.alternatives(values));
        }
    }

    static void positive(String source, String field, long v) {
        if (v <= 0) {
            throw bad(source, field, v, "must be positive");
        }
    }

    static void nonNegative(String source, String field, long v) {
        if (v < 0) {
            throw bad(source, field, v, "must not be negative");
        }
    }

    static void finite(String source, String field, double v) {
        if (!Double.isFinite(v)) {
            throw bad(source, field, v, "must be a finite number");
        }
    }

    static void unit(String source, String field, double v, boolean zeroAllowed) {
        if (!(v <= 1.0) || !(zeroAllowed ? v >= 0.0 : v > 0.0)) {
            throw bad(source, field, v, zeroAllowed ? "must be in [0, 1]" : "must be in (0, 1]");
        }
    }

    static IllegalArgumentException bad(String source, String field, Object value, String rule) {
        return new IllegalArgumentException(source + ": field '" + field + "' " + rule + ", got " + value);
    }
}

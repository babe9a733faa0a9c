package io.github.conaim.experiment;

import io.github.conaim.core.io.Range;
import java.util.Arrays;

/**
 * The checks of the {@code config.json} fields ({@link ConfigField}, {@link Protocol}): each
 * returns null for a valid value, else the problem, naming the field, the rule and the value
 * ({@code field 'alpha' must be in (0, 1], got 0.0}); a reader puts its source in front.
 */
final class ExperimentConfigChecks {

    private ExperimentConfigChecks() {
    }

    /** @return the problem of a pair of wheel speeds [left, right], rad/s, each within the wheels' limit */
    static String wheels(String field, double[] v) {
        if (v == null || v.length != 2 || !Double.isFinite(v[0]) || !Double.isFinite(v[1])) {
            return bad(field, v == null ? "null" : Arrays.toString(v),
                    "must be two finite wheel speeds [left, right] in rad/s");
        }
        for (int i = 0; i < 2; i++) {
            String p = Range.WHEEL_SPEED.problem(v[i]);
            if (p != null) {
                return "field '" + field + "[" + i + "]' " + p + " (the wheels' limit)";
            }
        }
        return null;
    }

    /** @return the problem of a finite reward in {@link Range#REWARD} */
    static String reward(String field, double v) {
        return Double.isFinite(v) ? range(field, v, Range.REWARD) : bad(field, v, "must be a finite number");
    }

    /** @return the problem of a value outside {@code r} */
    static String range(String field, double v, Range r) {
        String p = r.problem(v);
        return p == null ? null : "field '" + field + "' " + p;
    }

    /** @return the problem of a null enum constant, naming the constants */
    static String notNull(String field, Object v, Enum<?>[] values) {
        return v == null ? bad(field, "null", "must be " + ExperimentConfigJson.alternatives(values)) : null;
    }

    /** @return the problem of a count: negative (or zero when {@code zeroAllowed} is false), or outside {@code r} */
    static String count(String field, long v, boolean zeroAllowed, Range r) {
        if (zeroAllowed ? v < 0 : v <= 0) {
            return bad(field, v, zeroAllowed ? "must not be negative" : "must be positive");
        }
        return range(field, v, r);
    }

    /** @return the problem of a probability or rate outside [0, 1] (or (0, 1] when {@code zeroAllowed} is false) */
    static String unit(String field, double v, boolean zeroAllowed) {
        if (!(v <= 1.0) || !(zeroAllowed ? v >= 0.0 : v > 0.0)) {
            return bad(field, v, zeroAllowed ? "must be in [0, 1]" : "must be in (0, 1]");
        }
        return null;
    }

    /** @return {@code field 'NAME' RULE, got VALUE} */
    static String bad(String field, Object value, String rule) {
        return "field '" + field + "' " + rule + ", got " + value;
    }
}

package io.github.conaim.sim.scene;

import com.fasterxml.jackson.databind.JsonNode;
import io.github.conaim.core.io.Range;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;

/**
 * The value checks of a scene file's JSON, for {@link SceneReader}: each reads one value at a path
 * and throws a {@link SceneException} naming the source, the path and the problem.
 */
abstract class SceneJsonFields {

    final String source;

    SceneJsonFields(String source) {
        this.source = source;
    }

    SceneException error(String path, String problem) {
        return new SceneException(source, path, problem);
    }

    void object(JsonNode n, String path, List<String> required, List<String> optional) {
        if (n == null || !n.isObject()) {
            throw error(path, "expected an object, got " + describe(n));
        }
        for (Iterator<String> it = n.fieldNames(); it.hasNext();) {
            String f = it.next();
            if (!required.contains(f) && !optional.contains(f)) {
                List<String> all = new ArrayList<>(required);
                all.addAll(optional);
                throw error(path + "." + f, "unknown field \"" + f + "\" (allowed: " + String.join(", ", all) + ")");
            }
        }
        for (String f : required) {
            if (!n.has(f)) {
                throw error(path + "." + f, "missing required field \"" + f + "\"");
            }
        }
    }

    JsonNode array(JsonNode n, String path) {
        if (n == null || !n.isArray()) {
            throw error(path, "expected an array, got " + describe(n));
        }
        return n;
    }

    String string(JsonNode n, String path) {
        if (n == null || !n.isTextual()) {
            throw error(path, "expected a string, got " + describe(n));
        }
        return n.textValue();
    }

    String name(JsonNode n, String path) {
        return n.has("name") ? string(n.get("name"), path + ".name") : "";
    }

    double number(JsonNode n, String path) {
        if (n == null || !n.isNumber()) {
            throw error(path, "expected a number, got " + describe(n));
        }
        double v = n.doubleValue();
        if (!Double.isFinite(v)) {
            throw error(path, "must be a finite number, got " + v);
        }
        return v;
    }

    void positive(double v, String path) {
        if (!(v > 0)) {
            throw error(path, "non-positive size: must be > 0, got " + v);
        }
        within(v, Range.SIZE, path);
    }

    /** @return {@code v}, or a {@link SceneException} at {@code path} when it is outside {@code r} */
    double within(double v, Range r, String path) {
        String p = r.problem(v);
        if (p != null) {
            throw error(path, p);
        }
        return v;
    }

    /** A coordinate: within {@link Range#COORDINATE}. */
    double[] coordinates(JsonNode n, String path, int min, int max) {
        double[] v = vector(n, path, min, max);
        for (int i = 0; i < v.length; i++) {
            within(v[i], i == 2 ? Range.ANGLE : Range.COORDINATE, path + "[" + i + "]");
        }
        return v;
    }

    double nonNegative(JsonNode n, String path) {
        double v = number(n, path);
        if (v < 0) {
            throw error(path, "must be >= 0, got " + v);
        }
        return v;
    }

    int positiveInt(JsonNode n, String path) {
        double v = number(n, path);
        if (!n.isIntegralNumber() || !n.canConvertToInt()) {
            throw error(path, "expected an integer, got " + n);
        }
        if (v <= 0) {
            throw error(path, "must be > 0, got " + n.intValue());
        }
        return n.intValue();
    }

    double[] vector(JsonNode n, String path, int min, int max) {
        if (n == null || !n.isArray()) {
            throw error(path, "expected an array of " + sizes(min, max) + " numbers, got " + describe(n));
        }
        if (n.size() < min || n.size() > max) {
            throw error(path, "expected " + sizes(min, max) + " numbers, got " + n.size());
        }
        double[] v = new double[n.size()];
        for (int i = 0; i < v.length; i++) {
            v[i] = number(n.get(i), path + "[" + i + "]");
        }
        return v;
    }

    String sizes(int min, int max) {
        return min == max ? Integer.toString(min) : min + " or " + max;
    }

    int colour(JsonNode n, String path, int dflt) {
        if (!n.has("colour")) {
            return dflt;
        }
        String s = string(n.get("colour"), path + ".colour");
        if (!s.matches("#[0-9a-fA-F]{6}")) {
            throw error(path + ".colour", "expected a colour \"#rrggbb\", got \"" + s + "\"");
        }
        return Integer.parseInt(s.substring(1), 16);
    }

    String describe(JsonNode n) {
        if (n == null || n.isMissingNode()) {
            return "nothing";
        }
        if (n.isNull()) {
            return "null";
        }
        String kind = n.isObject() ? "an object" : n.isArray() ? "an array" : n.isTextual() ? "a string"
                : n.isNumber() ? "a number" : n.isBoolean() ? "a boolean" : n.getNodeType().toString();
        String text = n.toString();
        return kind + " " + (text.length() > 40 ? text.substring(0, 40) + "..." : text);
    }
}

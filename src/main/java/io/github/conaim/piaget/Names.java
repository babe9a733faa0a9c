package io.github.conaim.piaget;

import java.util.Locale;

/** Forgiving name matching shared by abilities and sensors. */
final class Names {

    private Names() {
    }

    /**
     * Reduces a name to lower-case letters and digits, so "Track objects", "track-objects" and
     * "TRACK_OBJECTS" compare equal.
     */
    static String key(String s) {
        return s == null ? "" : s.toLowerCase(Locale.ROOT).replaceAll("[^a-z0-9]", "");
    }

    /**
     * Whether a user's query names a sensor: its full name ("Tact (pressure sensors)"), the part
     * before the parenthesis ("tact") or the part inside it ("pressure sensors"), in any case and
     * with any punctuation.
     */
    static boolean sensorMatches(String sensorName, String query) {
        String q = key(query);
        if (q.isEmpty()) {
            return false;
        }
        if (q.equals(key(sensorName))) {
            return true;
        }
        int open = sensorName.indexOf('(');
        int close = sensorName.lastIndexOf(')');
        if (open < 0) {
            return false;
        }
        if (q.equals(key(sensorName.substring(0, open)))) {
            return true;
        }
        return close > open && q.equals(key(sensorName.substring(open + 1, close)));
    }
}

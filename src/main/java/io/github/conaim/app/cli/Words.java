package io.github.conaim.app.cli;

/** Counted nouns for the command line's lines: "1 run", "2 runs". */
final class Words {

    private Words() {
    }

    /** @return "n noun" with the noun in the plural unless n is 1 ("1 run", "0 runs", "3 configurations") */
    static String count(long n, String singular) {
        return n + " " + (n == 1 ? singular : plural(singular));
    }

    /**
     * The one line every command prints for results it finds complete and does not run again:
     * {@code "EXP01-sonar/seed-1: already complete in results/EXP01-sonar/seed-1, skipped"}.
     *
     * @param what  what was found complete: a run, or a count of them ("3 runs")
     * @param where the folder that holds it
     */
    static String skipped(String what, java.nio.file.Path where) {
        return what + ": already complete in " + where + ", skipped";
    }

    /** @return the plural of one of the command line's nouns */
    static String plural(String singular) {
        if (singular.endsWith("s") || singular.endsWith("x")) {
            return singular + "es";
        }
        if (singular.endsWith("y") && !singular.endsWith("ay") && !singular.endsWith("ey")) {
            return singular.substring(0, singular.length() - 1) + "ies";
        }
        return singular + "s";
    }
}

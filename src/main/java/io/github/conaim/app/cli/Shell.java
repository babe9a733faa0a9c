package io.github.conaim.app.cli;

/** Quoting for the command lines {@code reproduce --list-jobs} prints. */
final class Shell {

    private Shell() {
    }

    /** @return {@code s} as one POSIX shell word */
    static String quote(String s) {
        if (s.matches("[A-Za-z0-9_./:=,+-]+")) {
            return s;
        }
        return "'" + s.replace("'", "'\\''") + "'";
    }
}

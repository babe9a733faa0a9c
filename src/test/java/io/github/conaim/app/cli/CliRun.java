package io.github.conaim.app.cli;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.util.ArrayList;
import java.util.List;
import picocli.CommandLine;

/** Runs the command line in process with captured output, as {@code conaim ARGS} would. */
record CliRun(int exit, String out, String err) {

    static CliRun of(String... args) {
        return on(ConaimCli.commandLine(), args);
    }

    /** The command line {@link #reusing} runs, one per thread: building one is most of a small run's time. */
    private static final ThreadLocal<CommandLine> REUSED = ThreadLocal.withInitial(ConaimCli::commandLine);

    /**
     * {@link #of}, on this thread's one command line instead of a new one: picocli resets every
     * option and parameter to its initial value before it parses, so a run sees only its own
     * arguments (FuzzTest checks the outcomes equal those of fresh command lines).
     */
    static CliRun reusing(String... args) {
        return on(REUSED.get(), args);
    }

    private static CliRun on(CommandLine cl, String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(err, true));
        int exit = cl.execute(args);
        return new CliRun(exit, out.toString(), err.toString());
    }

    /** Splits a POSIX shell line into words: blanks separate, single quotes quote (as {@code Shell.quote} writes). */
    static List<String> words(String line) {
        List<String> words = new ArrayList<>();
        StringBuilder w = new StringBuilder();
        boolean quoted = false;
        boolean any = false;
        for (int i = 0; i < line.length(); i++) {
            char ch = line.charAt(i);
            if (ch == '\'') {
                quoted = !quoted;
                any = true;
            } else if (ch == ' ' && !quoted) {
                if (any) {
                    words.add(w.toString());
                }
                w.setLength(0);
                any = false;
            } else if (ch == '\\' && !quoted && i + 1 < line.length()) {
                w.append(line.charAt(++i));
                any = true;
            } else {
                w.append(ch);
                any = true;
            }
        }
        if (any) {
            words.add(w.toString());
        }
        return words;
    }
}

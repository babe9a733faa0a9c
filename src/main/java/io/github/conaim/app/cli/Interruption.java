package io.github.conaim.app.cli;

import java.io.PrintStream;
import java.util.Arrays;
import java.util.List;

/**
 * What an interrupted command (Ctrl-C, SIGINT, SIGTERM) says on its way out: one line with the
 * command that resumes it. Runs, reproductions and sweeps keep their checkpoints, so the line is
 * the same command, with {@code --resume} where the command needs it.
 */
final class Interruption {

    private static volatile String hint;

    private Interruption() {
    }

    /**
     * @return the line an interrupted {@code conaim ARGS} prints, or null for a command that has
     *         nothing to resume
     */
    static String hint(String[] args) {
        if (args.length == 0) {
            return null;
        }
        String command = args[0];
        List<String> rest = Arrays.asList(args).subList(1, args.length);
        if (rest.contains("--help") || rest.contains("-h") || rest.contains("--list-jobs") || rest.contains("--status")) {
            return null;
        }
        StringBuilder line = new StringBuilder("scripts/conaim");
        for (String a : args) {
            line.append(' ').append(Shell.quote(a));
        }
        switch (command) {
            case "run", "reproduce" -> {
                if (!rest.contains("--resume")) {
                    line.append(" --resume");
                }
                return "conaim: interrupted; the checkpoints are kept; resume with: " + line;
            }
            case "sweep" -> {
                return "conaim: interrupted; complete runs and checkpoints are kept; resume with the same command: "
                        + line;
            }
            default -> {
                return null;
            }
        }
    }

    /** Prints {@link #hint} for {@code args} if the JVM stops before {@link #finished} is called. */
    static void install(String[] args, PrintStream err) {
        hint = hint(args);
        if (hint != null) {
            Runtime.getRuntime().addShutdownHook(new Thread(() -> {
                String h = hint;
                if (h != null) {
                    err.println(h);
                    err.flush();
                }
            }, "conaim-interrupted"));
        }
    }

    /** The command ended by itself: nothing to say on the way out. */
    static void finished() {
        hint = null;
    }
}

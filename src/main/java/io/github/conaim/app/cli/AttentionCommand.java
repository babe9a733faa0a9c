package io.github.conaim.app.cli;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.core.StreamWriteFeature;
import io.github.conaim.attention.Winner;
import io.github.conaim.attention.pioneer.AttentionParameters;
import io.github.conaim.attention.pioneer.AttentionPathway;
import io.github.conaim.core.Mind;
import io.github.conaim.robot.replay.ReplayFormatException;
import io.github.conaim.robot.replay.ReplayOutsideCommunication;
import io.github.conaim.sensory.TimedMap;
import io.github.conaim.sensory.pioneer.DirectionScore;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.Locale;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/**
 * {@code conaim attention}: runs the bottom-up attentional pathway (SPEC §4–§5) over a recorded
 * sensor log, without a simulator, on a simulated clock that takes each line's {@code t}, and
 * writes one line of maps and winners per input line.
 *
 * <h2>Input</h2>
 * JSON Lines, {@code {"t": <ms>, "sonar": [8 numbers, m], "laser": [180 numbers, m]}}; see
 * {@link ReplayOutsideCommunication} for the rules.
 *
 * <h2>Output</h2>
 * One JSON object per input line, in order:
 * {@code {"t", "direction": [8], "distance": [8], "combined": [8], "attentional": [8],
 * "salience": [8], "winner": <index or -1>, "winners": [[index, firingTime], ...]}}, where for the
 * cycle at t: direction = F1(t), distance = F2(t), combined = C(t), salience = L(t) = C(t) ⊙ M(t−1),
 * attentional = M(t), winner = argmax L(t) (−1 when max L(t) ≤ 0) and winners = the active list
 * after the cycle.
 *
 * <h2>Atomic, and nothing lost</h2>
 * Lines go to {@code OUT.jsonl.partial} as they are computed, each flushed to the operating
 * system when written. At the end of the log the partial file is renamed to {@code OUT.jsonl}
 * (atomically where the file system can), so {@code OUT.jsonl} is only ever a complete result
 * (an earlier one is replaced only then). A malformed line stops the run with exit code 2 and a
 * message naming its number and what is wrong; the partial file is kept with every line computed
 * before it, and an earlier {@code OUT.jsonl} is left untouched.
 */
@Command(name = "attention",
        header = "Run the bottom-up attention pathway over a sensor log (JSON Lines).", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Run the bottom-up attentional pathway over a sensor log (JSON Lines) and write its maps and"
                + " winners, one line per input line, to DIR/<log name>-attention.jsonl.",
            "Input lines: {\"t\": <ms>, \"sonar\": [8 numbers, m], \"laser\": [180 numbers, m]}.",
            "Output lines: {\"t\", \"direction\", \"distance\", \"combined\", \"attentional\", \"salience\", \"winner\","
                + " \"winners\"}; see docs/attention.md.",
            "Example: conaim attention log.jsonl --out results/attention"},
        exitCodeListHeading = "Exit codes:%n",
        exitCodeList = {"0:done", "1:failure", "2:bad arguments or a malformed input line"})
final class AttentionCommand implements Callable<Integer> {

    /** The output's name in {@code --out}: the log's name without {@code .jsonl}, then this. */
    static final String SUFFIX = "-attention.jsonl";

    @Spec
    CommandSpec spec;

    @Parameters(index = "0", arity = "0..1", paramLabel = "FILE", description = "The sensor log (JSON Lines).")
    Path log;

    @Option(names = "--out", paramLabel = "DIR", defaultValue = "results/attention",
            description = "Output folder (default ${DEFAULT-VALUE}); the result is written atomically.")
    Path out;

    @Option(names = "--direction-scores", defaultValue = "AGREEMENT", paramLabel = "SCORE",
            description = "How F1 scores a direction: ${COMPLETION-CANDIDATES} (default ${DEFAULT-VALUE}):"
                    + " AGREEMENT is count/N (eq. 6.2), RARITY is 1 - count/N. One score: a replay is one pathway"
                    + " (validate's --direction-scores takes a list).")
    DirectionScore directionScore;

    @Option(names = "--direction-score", hidden = true, paramLabel = "SCORE",
            description = "Deprecated: --direction-scores SCORE.")
    DirectionScore legacyDirectionScore;

    @Option(names = "--input", hidden = true, paramLabel = "FILE", description = "Deprecated: the log, as FILE.")
    Path legacyInput;

    @Option(names = "--output", hidden = true, paramLabel = "FILE",
            description = "Deprecated: the exact output file instead of --out DIR.")
    Path legacyOutput;

    /** Counts of one replay run. */
    record Summary(long lines, long winnersRecorded) {
    }

    @Override
    public Integer call() throws IOException {
        if (legacyDirectionScore != null) {
            CliExceptionHandler.deprecated(spec.commandLine(), "attention --direction-score", "--direction-scores");
            if (spec.commandLine().getParseResult().hasMatchedOption("--direction-scores")) {
                throw new InputException("give --direction-scores or the deprecated --direction-score, not both");
            }
            directionScore = legacyDirectionScore;
        }
        if (legacyInput != null) {
            CliExceptionHandler.deprecated(spec.commandLine(), "--input FILE", "the positional FILE");
            if (log != null) {
                throw new InputException("give the sensor log once: FILE or --input FILE, not both");
            }
        }
        Path input = log != null ? log : legacyInput;
        if (input == null) {
            throw new InputException("missing the sensor log FILE (see 'conaim attention --help')");
        }
        if (Files.isDirectory(input)) {
            throw new InputException("FILE " + input + ": is a folder, expected a sensor log (JSON Lines)");
        }
        if (!Files.exists(input)) {
            throw new InputException("FILE " + input + (Files.isSymbolicLink(input) ? ": a link to nothing"
                    : ": no such file"));
        }
        if (!Files.isRegularFile(input)) {
            throw new InputException("FILE " + input + ": is not a regular file (a device, FIFO or socket), expected a"
                    + " sensor log (JSON Lines)");
        }
        Path output = outputFile(input);
        PathGuard guard = new PathGuard().inputFile("FILE", input);
        if (legacyOutput == null) {
            guard.outputFolder("--out", out);
        }
        guard.outputFile(legacyOutput != null ? "--output" : "--out", output);
        Path partial = partialPath(output);
        Path parent = output.toAbsolutePath().getParent();
        if (parent != null) {
            Files.createDirectories(parent);
        }
        AttentionParameters params = AttentionParameters.DEFAULTS.withDirectionScore(directionScore);
        long start = System.nanoTime(); // throughput report only; the run itself is on simulated time
        Summary summary;
        try (ReplayOutsideCommunication replay = ReplayOutsideCommunication.open(input);
                Writer out = Files.newBufferedWriter(partial, StandardCharsets.UTF_8)) {
            summary = replay(replay, out, params);
        } catch (ReplayFormatException e) {
            long kept = e.getLineNumber() - 1;
            String keptWhat = kept == 0 ? "; no line came before it (" + partial + " is empty)"
                    : "; the " + kept + (kept == 1 ? " line" : " lines") + " before it are kept in " + partial;
            throw new InputException(e.getMessage() + keptWhat, e);
        } catch (NoSuchFileException e) {
            Files.deleteIfExists(partial);
            throw new InputException("cannot open " + e.getFile() + ": no such file or directory", e);
        } catch (IOException | java.io.UncheckedIOException | IllegalArgumentException e) {
            // nothing of it is kept: a write that failed (a full disk) or an input refused before a line was read
            Files.deleteIfExists(partial);
            throw e;
        }
        moveIntoPlace(partial, output);
        double seconds = (System.nanoTime() - start) / 1e9;
        spec.commandLine().getErr().println(String.format(Locale.ROOT,
                "conaim attention: %d lines, %d winners recorded, %.0f lines/s",
                summary.lines(), summary.winnersRecorded(), summary.lines() / Math.max(seconds, 1e-9)));
        spec.commandLine().getErr().flush();
        spec.commandLine().getOut().println("wrote " + output);
        spec.commandLine().getOut().flush();
        return ConaimCli.EXIT_OK;
    }

    /**
     * Runs the pathway over every line of {@code replay}, writing one JSON line per input line
     * and flushing each.
     *
     * @throws ReplayFormatException at the first malformed line, after flushing the lines before it
     */
    static Summary replay(ReplayOutsideCommunication replay, Writer out, AttentionParameters params) throws IOException {
        Mind mind = Mind.stepped(Mind.DEFAULT_CYCLE_PERIOD_MS);
        AttentionPathway pathway = AttentionPathway.install(mind, replay, params);
        JsonGenerator g = JsonFactory.builder().enable(StreamWriteFeature.USE_FAST_DOUBLE_WRITER).build()
                .createGenerator(out);
        g.disable(JsonGenerator.Feature.AUTO_CLOSE_TARGET);
        g.setRootValueSeparator(null);
        long lines = 0;
        try {
            while (replay.step()) {
                mind.stepAt(replay.getTimeMs());
                writeLine(g, replay.getTimeMs(), pathway);
                g.writeRaw('\n');
                g.flush();
                lines++;
            }
        } finally {
            g.flush();
        }
        return new Summary(lines, pathway.recordedWinners());
    }

    private static void writeLine(JsonGenerator g, long t, AttentionPathway p) throws IOException {
        g.writeStartObject();
        g.writeNumberField("t", t);
        writeMap(g, "direction", p.direction());
        writeMap(g, "distance", p.distance());
        writeMap(g, "combined", p.combined());
        writeMap(g, "attentional", p.attentional());
        writeMap(g, "salience", p.salience());
        g.writeNumberField("winner", p.winner());
        g.writeArrayFieldStart("winners");
        for (Winner w : p.winners()) {
            g.writeStartArray();
            g.writeNumber(w.index());
            g.writeNumber(w.firingTime());
            g.writeEndArray();
        }
        g.writeEndArray();
        g.writeEndObject();
    }

    private static void writeMap(JsonGenerator g, String field, TimedMap m) throws IOException {
        g.writeFieldName(field);
        if (m == null) {
            g.writeNull();
            return;
        }
        g.writeStartArray();
        for (int i = 0; i < m.size(); i++) {
            g.writeNumber(m.get(i));
        }
        g.writeEndArray();
    }

    /** @return where the result of {@code input} goes: {@code --output}, or {@code DIR/<name>-attention.jsonl} */
    private Path outputFile(Path input) {
        if (legacyOutput != null) {
            CliExceptionHandler.deprecated(spec.commandLine(), "--output FILE", "--out DIR");
            if (spec.commandLine().getParseResult().hasMatchedOption("--out")) {
                throw new InputException("give --out DIR or the deprecated --output FILE, not both");
            }
            return legacyOutput;
        }
        String name = input.getFileName().toString();
        if (name.endsWith(".jsonl")) {
            name = name.substring(0, name.length() - ".jsonl".length());
        }
        return out.resolve(name + SUFFIX);
    }

    /** @return {@code OUT.jsonl.partial} next to {@code OUT.jsonl} */
    static Path partialPath(Path output) {
        return output.resolveSibling(output.getFileName() + ".partial");
    }

    private static void moveIntoPlace(Path partial, Path output) {
        try {
            try {
                Files.move(partial, output, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(partial, output, StandardCopyOption.REPLACE_EXISTING);
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot rename " + partial + " to " + output + ": " + e.getMessage(), e);
        }
    }
}

package io.github.conaim.app.cli;

import io.github.conaim.experiment.validation.ValidationExperiment;
import io.github.conaim.experiment.validation.ValidationExperiment.Result;
import io.github.conaim.app.report.Plotting;
import io.github.conaim.app.report.ValidationReport;
import io.github.conaim.sensory.pioneer.DirectionScore;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneLoader;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code conaim validate}: the attentional modules validation of thesis §6.6, run for real in the
 * validation scene, with and without inhibition of return, for one or both direction scores;
 * writes CSV traces, a JSON summary, plots and optionally the markdown report.
 */
@Command(name = "validate",
        header = "Run the attention validation of thesis §6.6 and write its report.", mixinStandardHelpOptions = true,
        description = {
            "Run the attentional modules validation (thesis §6.6): the attentive robot stands still among walls,"
                + " objects and a Braitenberg robot while the bottom-up pathway runs; each direction score is run"
                + " with inhibition of return and with a no-IOR control. Writes trace-<run>.csv, summary.json and"
                + " plots (PNG and SVG) into --out, and with --report the markdown report (its figures go next to it)."
                + " The same runs validate the top-down map (beyond the thesis): the winner against a moving goal"
                + " without a salient stimulus, and who wins against one by the top-down weight.",
            "Example: conaim validate --direction-scores AGREEMENT,RARITY --out results/validation --report docs/validation.md"})
final class ValidateCommand implements Callable<Integer> {

    /** The fewest cycles a validation run may have: its plots and windows need samples. */
    static final int MIN_CYCLES = 10;

    @Spec
    CommandSpec spec;

    @Option(names = "--seconds", paramLabel = "S", defaultValue = "120",
            description = "Simulated seconds per run (default ${DEFAULT-VALUE}).")
    double seconds;

    @Option(names = "--direction-scores", paramLabel = "SCORE", defaultValue = "AGREEMENT,RARITY", split = ",",
            description = "How F1 scores a direction, one run (and its no-IOR control) each: ${COMPLETION-CANDIDATES},"
                    + " comma-separated (default ${DEFAULT-VALUE}; SPEC §4 reports both); attention's"
                    + " --direction-scores takes one.")
    List<DirectionScore> directionScores;

    @Option(names = "--direction-score", hidden = true, paramLabel = "SCORE", split = ",",
            description = "Deprecated: --direction-scores SCORE[,SCORE].")
    List<DirectionScore> legacyDirectionScores;

    @Option(names = "--scene", paramLabel = "SCENE", defaultValue = "validation",
            description = "A scene file or standard name (default ${DEFAULT-VALUE}).")
    String scene;

    @Option(names = "--seed", paramLabel = "N", defaultValue = ConaimCli.DEFAULT_SEED,
            description = "The world's seed (only sensor noise uses it; default ${DEFAULT-VALUE}).")
    long seed;

    @Option(names = "--no-progress", description = "No progress lines on stderr.")
    boolean noProgress;

    @Option(names = "--out", paramLabel = "DIR", defaultValue = "results/validation",
            description = "Output folder (default ${DEFAULT-VALUE}).")
    Path out;

    @Option(names = "--report", paramLabel = "FILE",
            description = "Also write the markdown report here (e.g. docs/validation.md); plots are copied next to it.")
    Path report;

    @Override
    public Integer call() {
        if (!(seconds > 0) || !Double.isFinite(seconds)) {
            throw new InputException("--seconds: must be a positive number, got " + seconds);
        }
        if (seconds > 24 * 3600) {
            throw new InputException("--seconds: at most 86400 (one simulated day), got " + seconds);
        }
        if (legacyDirectionScores != null) {
            CliExceptionHandler.deprecated(spec.commandLine(), "validate --direction-score", "--direction-scores");
            if (spec.commandLine().getParseResult().hasMatchedOption("--direction-scores")) {
                throw new InputException("give --direction-scores or the deprecated --direction-score, not both");
            }
            directionScores = legacyDirectionScores;
        }
        List<DirectionScore> scores = directionScores.stream().distinct().sorted().toList();
        if (report != null && !report.getFileName().toString().endsWith(".md")) {
            throw new InputException("--report: must name a markdown file ending in .md, got " + report);
        }
        Plotting.require(); // the traces come with plots
        PathGuard guard = new PathGuard();
        if (java.nio.file.Files.exists(Path.of(scene))) {
            guard.inputFile("--scene", Path.of(scene));
        }
        guard.outputFolder("--out", out);
        if (report != null) {
            guard.outputFile("--report", report).plotFolder("--report (its figures)",
                    report.resolveSibling(report.getFileName().toString().replaceFirst("\\.md$", "")));
        }
        Scene s = new SceneLoader().resolve(scene);
        int period = s.world().cyclePeriodMs();
        if (seconds * 1000 < MIN_CYCLES * period) {
            throw new InputException("--seconds: must cover at least " + MIN_CYCLES + " cycles of the scene's " + period
                    + " ms (" + MIN_CYCLES * period / 1000.0 + " s), got " + seconds);
        }
        PrintWriter stderr = spec.commandLine().getErr();
        long t0 = System.nanoTime();
        ValidationReport r = ValidationReport.run(s, seconds, scores, seed, (index, total, slug) -> {
            if (!noProgress) {
                stderr.println(String.format(Locale.ROOT, "validate: runs %d-%d of %d (%s, then its no-IOR control),"
                        + " %s so far", 2 * index + 1, 2 * index + 2, 2 * total, slug,
                        ProgressReporter.duration((System.nanoTime() - t0) / 1e9)));
                stderr.flush();
            }
        });
        List<Path> pngs = r.write(out);
        PrintWriter stdout = spec.commandLine().getOut();
        for (Result res : r.results()) {
            var m = res.metrics();
            stdout.println(String.format(Locale.ROOT,
                    "%-16s %d cycles, %d winners recorded, %d switches (%.1f/min), %d indices, at the robot %.1f%%"
                            + " (chance %.1f%%), %s, design criteria %s",
                    res.settings().slug(), m.cycles(), m.recordedWinners(), m.switches(), m.switchesPerMinute(),
                    m.distinctIndices(), 100 * m.atRobotShare(), 100 * m.chanceAtRobot(), peakAndTrough(m),
                    ValidationReport.evaluate(res).passed() ? "pass" : "not all pass"));
        }
        stdout.println("wrote " + out + " (traces, " + ValidationReport.SUMMARY + ", " + pngs.size() + " plots)");
        if (report != null) {
            r.writeReport(report, pngs, out, command(scores));
            stdout.println("wrote " + report);
        }
        stdout.flush();
        return ConaimCli.EXIT_OK;
    }

    /** "M peak 1.627 trough 0.329", or why they are undefined: never NaN. */
    static String peakAndTrough(io.github.conaim.experiment.validation.ValidationMetrics m) {
        double peak = m.excitationPeak();
        double trough = m.inhibitionTrough();
        if (Double.isNaN(peak) || Double.isNaN(trough)) {
            return "M peak and trough undefined (no winner's attentional course fits in the run: "
                    + m.courseWinners() + " winners with a full course)";
        }
        return String.format(Locale.ROOT, "M peak %.3f trough %.3f", peak, trough);
    }

    /** The command as the report quotes it: only what shapes the numbers, in a fixed form. */
    private String command(List<DirectionScore> scores) {
        StringBuilder sb = new StringBuilder("scripts/conaim validate --seconds ");
        sb.append(seconds == Math.rint(seconds) ? Long.toString((long) seconds) : Double.toString(seconds));
        sb.append(" --direction-scores ").append(String.join(",", scores.stream().map(Enum::name).toList()));
        if (!scene.equals("validation")) {
            sb.append(" --scene ").append(scene);
        }
        if (seed != Long.parseLong(ConaimCli.DEFAULT_SEED)) {
            sb.append(" --seed ").append(seed);
        }
        sb.append(" --out ").append(out).append(" --report ").append(report);
        return sb.toString();
    }

}

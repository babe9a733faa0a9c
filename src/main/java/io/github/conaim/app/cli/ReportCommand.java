package io.github.conaim.app.cli;

import io.github.conaim.app.report.ReproductionReport;
import io.github.conaim.experiment.ResultsScan;
import io.github.conaim.experiment.ResultsStore;
import io.github.conaim.app.report.TrajectoryRenderer;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/**
 * {@code conaim report}: reads every stored run ({@code <slug>/seed-<n>/}) under one or more result
 * folders (for example those of a batch sweep's jobs), merges them and writes the reproduction
 * report with its plots in a folder beside it ({@code results/reproduction.md} and
 * {@code results/reproduction/} by default; {@code --update-docs} refreshes the committed
 * {@code docs/reproduction.md} and {@code docs/reproduction/} instead). Folders without {@code summary.json} are listed in the report as
 * incomplete runs; a complete run with a missing or malformed file stops the command (exit 2).
 */
@Command(name = "report",
        header = "Merge result folders and write the reproduction report with its plots.", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Merge the result folders of finished runs and write the reproduction report (markdown) and"
                + " its PNG plots, in a folder named after the report, beside it.",
            "By default the report goes under results/, never over a tracked file; --update-docs refreshes the"
                + " committed docs/reproduction.md and its plots.",
            "A run folder is <slug>/seed-<n>/ (e.g. EXP02-salience/seed-1/) anywhere under RESULTS_DIR; it is"
                + " complete when it has summary.json."},
        exitCodeListHeading = "Exit codes:%n",
        exitCodeList = {"0:done", "1:failure", "2:bad arguments or input: a missing folder, no runs found, or a malformed"
                + " result file"})
final class ReportCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Option(names = "--report", paramLabel = "FILE",
            description = "The report to write (default " + ReproduceCommand.RESULTS_REPORT + "); its plots go to a"
                    + " folder of the same name beside it.")
    Path report;

    @Option(names = "--update-docs",
            description = "Write the committed " + ReproduceCommand.DOCS_REPORT + " (and its plots) instead.")
    boolean updateDocs;

    @Option(names = "--out", hidden = true, paramLabel = "FILE", description = "Deprecated: the report, as --report.")
    Path legacyOut;

    @Parameters(arity = "1..*", paramLabel = "RESULTS_DIR", description = "result folders to merge")
    List<Path> resultDirs;

    /** @return whether {@code p} is in a run folder ({@code <slug>/seed-<n>/...}), whose files a scan reads */
    static boolean insideRunFolder(Path p) {
        for (Path q = p.getParent(); q != null && q.getParent() != null; q = q.getParent()) {
            if (q.getFileName().toString().matches("seed-\\d{1,18}") && q.getParent().getFileName() != null
                    && ResultsStore.parseSlug(q.getParent().getFileName().toString()).isPresent()) {
                return true;
            }
        }
        return false;
    }

    @Override
    public Integer call() {
        System.setProperty("java.awt.headless", "true");
        if (legacyOut != null) {
            CliExceptionHandler.deprecated(spec.commandLine(), "report --out FILE", "--report FILE");
        }
        Path out = ReproduceCommand.reportPath(report != null ? report : legacyOut, updateDocs,
                Path.of(ReproduceCommand.RESULTS_REPORT));
        PathGuard guard = new PathGuard();
        for (Path d : resultDirs) {
            if (!Files.isDirectory(d)) {
                throw new InputException("results folder " + d + (Files.exists(d) ? ": is a file, expected a folder"
                        : ": no such directory"));
            }
            guard.inputFolder("RESULTS_DIR", d, rel -> insideRunFolder(PathGuard.real(d).resolve(rel)));
        }
        String option = report != null ? "--report" : legacyOut != null ? "--out" : updateDocs ? "--update-docs"
                : "the default report";
        guard.outputFile(option, out).outputFolder(option + " (its plots)", ReproductionReport.plotDir(out));
        ResultsScan scan = ResultsStore.scan(resultDirs);
        if (scan.runs().isEmpty() && scan.incomplete().isEmpty()) {
            throw new InputException("no run folders (<slug>/seed-<n>, e.g. EXP02-salience/seed-1) under "
                    + String.join(", ", resultDirs.stream().map(Path::toString).toList()));
        }
        ReproductionReport.Written w = ReproductionReport.write(scan,
                resultDirs.stream().map(Path::toString).toList(), out, TrajectoryRenderer.discover());
        PrintWriter o = spec.commandLine().getOut();
        o.printf("wrote %s and %d plots in %s (%d complete runs of %d configurations, %d incomplete)%n",
                w.markdown(), w.plots().size(), w.plotDir(), w.runs(), w.configurations(), w.incomplete());
        o.flush();
        if (!w.failedPlots().isEmpty()) {
            PrintWriter e = spec.commandLine().getErr();
            for (Map.Entry<String, String> f : w.failedPlots().entrySet()) {
                e.println("conaim report: warning: plot " + f.getKey() + " not drawn: " + f.getValue());
            }
            e.flush();
        }
        return ConaimCli.EXIT_OK;
    }
}

package io.github.conaim.app.cli;

import io.github.conaim.app.report.Plotting;
import io.github.conaim.app.report.ConfirmatoryReport;
import io.github.conaim.app.report.SensitivityReport;
import io.github.conaim.experiment.study.ConfirmatoryAnalysis;
import io.github.conaim.experiment.study.StudyAnalysis;
import io.github.conaim.experiment.study.TaskAnalysis;
import io.github.conaim.experiment.study.TaskReferences;
import io.github.conaim.app.report.TaskReport;
import io.github.conaim.experiment.study.Sweep;
import io.github.conaim.experiment.study.SweepDesign;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import java.util.concurrent.atomic.AtomicInteger;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** Runs a design of settings (factors and levels) over configurations and seeds, and its report. */
@Command(name = "sweep", header = "Run a design of parameter settings over configurations and seeds.",
        mixinStandardHelpOptions = true,
        description = {"Run every setting of a design file (factors and their levels: a full factorial, a two-level "
            + "fractional factorial or a listed design; see docs/study-protocol.md) over its configurations and seeds. "
            + "Each job trains one configuration and seed once and tests it under every test variant of the settings "
            + "that share it. Complete runs are skipped and training resumes from its checkpoint, so a sweep can be "
            + "stopped and started again, and --list-jobs prints one command per job for GNU parallel or Slurm.",
            "Example: conaim sweep docs/study/design.json --out results/study --list-jobs | parallel -j 2"},
        exitCodeListHeading = "Exit codes:%n",
        exitCodeList = {"0:done", "1:failure", "2:bad arguments or input"})
final class SweepCommand implements Callable<Integer> {

    @Parameters(index = "0", paramLabel = "DESIGN", description = "The design file (JSON).")
    Path designFile;

    @Option(names = "--out", paramLabel = "DIR", required = true, description = "Results folder of the sweep.")
    Path out;

    @Option(names = "--jobs", converter = Counts.Jobs.class, paramLabel = "N", description = "Jobs in parallel (default: the number of cores).")
    Integer jobs;

    @Option(names = "--job", paramLabel = "K", split = ",", description = "Run only these jobs (numbers from --list-jobs).")
    List<Integer> only;

    @Option(names = "--list-jobs", description = "Print one command per job that is not complete, and exit.")
    boolean listJobs;

    @Option(names = "--batch", converter = Counts.Batch.class, paramLabel = "N", defaultValue = "1",
            description = "With --list-jobs: N jobs per printed command (default ${DEFAULT-VALUE}), so that one process runs"
                    + " several jobs and starts its JVM once.")
    int batch;

    @Option(names = "--report", paramLabel = "FILE",
            description = "After the runs, write the study's report (docs/study-protocol.md's analysis) to FILE, its"
                    + " plots in a folder beside it; with every job complete, only the report is written.")
    Path report;

    @Option(names = "--status", description = "Print how many jobs are complete, and exit.")
    boolean status;

    /** Which analysis {@code --report} writes. */
    enum Analysis {
        /** The first learning study's (docs/study-protocol.md): claims C1–C5, its four configurations. */
        LEARNING_STUDY,
        /** The confirmatory study's (docs/study-2-protocol.md): the gate, exploration, any configurations. */
        CONFIRMATORY,
        /** The task analysis (docs/studies/4-task/protocol.md): the task score against the twin and the reflex explorer. */
        TASK
    }

    @Option(names = "--analysis", paramLabel = "MODE", defaultValue = "LEARNING_STUDY",
            converter = AnalysisConverter.class,
            description = "The analysis --report writes: ${COMPLETION-CANDIDATES} (any case, '-' for '_'): the first"
                    + " learning study's (docs/study-protocol.md, with plots), the confirmatory study's"
                    + " (docs/study-2-protocol.md, text only) or the task score's (docs/studies/4-task/protocol.md,"
                    + " text only) (default ${DEFAULT-VALUE}).")
    Analysis analysis;

    /** Reads {@code learning-study} or {@code confirmatory}, any case. */
    static final class AnalysisConverter implements picocli.CommandLine.ITypeConverter<Analysis> {
        @Override
        public Analysis convert(String value) {
            String v = value.trim().toUpperCase(Locale.ROOT).replace('-', '_');
            for (Analysis a : Analysis.values()) {
                if (a.name().equals(v)) {
                    return a;
                }
            }
            throw new picocli.CommandLine.TypeConversionException("expected learning-study, confirmatory or task, got '"
                    + value + "'");
        }
    }

    @Spec
    CommandSpec spec;

    @picocli.CommandLine.ParentCommand
    ConaimCli parent;

    @Override
    public Integer call() throws InterruptedException {
        if (report != null && !listJobs && !status && analysis == Analysis.LEARNING_STUDY) {
            Plotting.require(); // before any run, not after the last
        }
        SweepDesign design = SweepDesign.load(designFile,
                parent == null ? io.github.conaim.experiment.Experiments.thesis() : parent.experiments);
        Sweep sweep = new Sweep(design, out);
        PrintWriter stdout = spec.commandLine().getOut();
        List<Sweep.TrainingJob> all = sweep.jobs();
        if (batch <= 0) {
            throw new IllegalArgumentException("--batch must be positive, got " + batch);
        }
        if (listJobs || status) {
            return listOrStatus(sweep, design, all, stdout);
        }
        List<Sweep.TrainingJob> chosen = chosen(all);
        int threads = jobs != null ? jobs : Runtime.getRuntime().availableProcessors();
        if (threads <= 0) {
            throw new IllegalArgumentException("--jobs must be positive, got " + threads);
        }
        PathGuard guard = new PathGuard().inputFile("DESIGN", designFile).outputFolder("--out", out,
                rel -> PathGuard.inRunFolder(rel) || rel.getName(0).toString().equals("train")
                        || rel.toString().equals(Sweep.DESIGN_FILE));
        if (report != null) {
            guard.outputFile("--report", report);
            if (analysis == Analysis.LEARNING_STUDY) {
                guard.plotFolder("--report (its plots)", SensitivityReport.plotDir(report));
            }
        }
        sweep.checkStored(chosen); // a folder of other parameters is refused before anything is written
        if (report != null && chosen.stream().allMatch(sweep::isComplete)) {
            return writeReport(sweep, stdout);
        }
        sweep.writeDesign();
        AtomicInteger done = new AtomicInteger();
        long t0 = System.nanoTime();
        sweep.runAll(chosen, threads, (j, ran, wall) -> {
            synchronized (stdout) {
                int of = j.targets().size() * (design.untrainedTwins() ? 2 : 1); // a run and its twin
                stdout.printf(Locale.ROOT, "%d/%d job %d (%s, seed %d): %s%s in %.1f s%n", done.incrementAndGet(),
                        chosen.size(), j.index(), j.configuration().slug(), j.seed(),
                        ran == of ? "made its " + Words.count(of, "run") : "made " + ran + " of its " + Words.count(of, "run"),
                        ran == of ? "" : " (" + (of - ran) + " already complete)", wall);
                stdout.flush();
            }
        });
        stdout.printf(Locale.ROOT, "wrote %s: %s in %.1f s%n", out, Words.count(chosen.size(), "job"),
                (System.nanoTime() - t0) / 1e9);
        stdout.flush();
        return report != null ? writeReport(sweep, stdout) : ConaimCli.EXIT_OK;
    }

    /** Prints the pending jobs' commands (--list-jobs) and the folder's progress (--status). */
    private int listOrStatus(Sweep sweep, SweepDesign design, List<Sweep.TrainingJob> all, PrintWriter stdout) {
        int complete = 0;
        List<Integer> pending = new ArrayList<>();
        for (Sweep.TrainingJob j : all) {
            if (sweep.isComplete(j)) {
                complete++;
            } else {
                pending.add(j.index());
            }
        }
        for (int i = 0; listJobs && i < pending.size(); i += batch) {
            StringBuilder ks = new StringBuilder();
            for (int k = i; k < Math.min(pending.size(), i + batch); k++) {
                ks.append(k > i ? "," : "").append(pending.get(k));
            }
            stdout.println("scripts/conaim sweep " + Shell.quote(designFile.toString()) + " --out "
                    + Shell.quote(out.toString()) + " --job " + ks + " --jobs 1");
        }
        if (status) {
            stdout.printf(Locale.ROOT, "%s: %d of %s complete; a job trains one configuration at one seed under"
                    + " one training setting and tests it under every test variant (%s x %s, %s, %s; settings"
                    + " that differ only in what a configuration does not read share its jobs)%n", out, complete,
                    Words.count(all.size(), "training job"), Words.count(design.settings().size(), "training setting"),
                    Words.count(design.tests().size(), "test variant"),
                    Words.count(design.configurations().size(), "configuration"),
                    Words.count(design.seeds().size(), "seed"));
        }
        stdout.flush();
        return ConaimCli.EXIT_OK;
    }

    /** @return the jobs --job names, each once, or all of them */
    private List<Sweep.TrainingJob> chosen(List<Sweep.TrainingJob> all) {
        List<Sweep.TrainingJob> chosen = new ArrayList<>();
        if (only == null) {
            chosen.addAll(all);
        } else {
            for (int k : only) {
                if (k < 0 || k >= all.size()) {
                    throw new IllegalArgumentException("--job " + k + ": the design has jobs 0 to " + (all.size() - 1));
                }
                if (!chosen.contains(all.get(k))) {
                    chosen.add(all.get(k)); // a job listed twice runs once
                }
            }
        }
        return chosen;
    }

    private int writeReport(Sweep sweep, PrintWriter stdout) {
        if (analysis == Analysis.TASK) {
            String command = "scripts/conaim sweep " + designFile + " --out " + out + " --analysis task --report " + report;
            java.util.Map<TaskAnalysis.Group, TaskAnalysis.Cell> picks = TaskReport.write(
                    new TaskAnalysis(sweep, new TaskReferences()), report, "Study " + sweep.design().name()
                    + ": the task score against the untrained twin and the reflex explorer", command, null);
            picks.forEach((g, c) -> stdout.println("pick for " + g.name().toLowerCase(Locale.ROOT).replace('_', ' ')
                    + ": " + c.configuration().slug() + " in " + c.id() + " " + c.training().levels() + " "
                    + c.test().levels() + "; task score median " + String.format(Locale.ROOT, "%.2f", c.summary().median())
                    + " (higher is better)"));
            stdout.println("wrote " + report);
            stdout.flush();
            return ConaimCli.EXIT_OK;
        }
        if (analysis == Analysis.CONFIRMATORY) {
            List<ConfirmatoryAnalysis.SettingResult> picks = ConfirmatoryReport.write(new ConfirmatoryAnalysis(sweep),
                    report, "Study " + sweep.design().name() + ": trained agents against their untrained twins", "scripts/conaim sweep "
                    + designFile + " --out " + out + " --analysis confirmatory --report " + report);
            String[] names = {"thesis", "attentive"};
            for (int i = 0; i < 2; i++) {
                ConfirmatoryAnalysis.SettingResult p = picks.get(i);
                stdout.println("pick for the " + names[i] + " configurations: " + (p == null ? "none"
                        : p.id() + " " + p.training().levels() + " " + p.test().levels()));
            }
            stdout.println("wrote " + report);
            stdout.flush();
            return ConaimCli.EXIT_OK;
        }
        if (!io.github.conaim.app.report.PartialStudyReport.missing(sweep.design()).isEmpty()) {
            String cannot = io.github.conaim.app.report.PartialStudyReport.write(sweep, report,
                    designFile + " --out " + out + " --report " + report);
            stdout.println("wrote " + report + " (each setting's test results; not scored: " + cannot + ")");
            stdout.flush();
            return ConaimCli.EXIT_OK;
        }
        StudyAnalysis analysis = new StudyAnalysis(sweep);
        StudyAnalysis.SettingResult pick = SensitivityReport.write(analysis, report,
                designFile + " --out " + out + " --report " + report);
        stdout.println("pick of the rule: " + pick.id() + " " + pick.training().levels() + " " + pick.test().levels());
        stdout.println("wrote " + report);
        stdout.flush();
        return ConaimCli.EXIT_OK;
    }
}

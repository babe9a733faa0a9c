package io.github.conaim.app.cli;

import io.github.conaim.app.report.Plotting;
import io.github.conaim.app.report.ProfilesReport;
import io.github.conaim.app.report.ReproductionReport;
import io.github.conaim.experiment.Profile;
import io.github.conaim.experiment.study.ProfileComparison;
import io.github.conaim.experiment.results.ResultsScan;
import io.github.conaim.experiment.results.ResultsStore;
import io.github.conaim.app.report.TrajectoryRenderer;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/**
 * {@code conaim report}: reads every stored run ({@code <slug>/seed-<n>/}) under one or more result
 * folders, groups the folders by parameter profile and writes the reproduction report
 * ({@code results/reproduction.md} by default; {@code --update-docs} refreshes the committed
 * {@code docs/reproduction.md} instead). A folder's profile is the one its name is the label of
 * ({@code OUT/spec}, {@code OUT/calibrated}), else the one profile whose parameters every run under
 * it has, with the scale fields ignored ({@link io.github.conaim.experiment.study.ProfileComparison#recognise});
 * a folder of no profile is a set of its own, named after it; folders of the same profile or name
 * merge (a sweep's copies from several machines). A folder holding profile folders stands for them.
 * One set gives one report with its plots in a folder beside it; several give a summary comparing
 * them and, beside it, {@code <stem>-<label>.md} per set. Folders without {@code summary.json} are
 * listed as incomplete runs; a complete run with a missing or malformed file stops the command
 * (exit 2).
 */
@Command(name = "report",
        header = "Merge result folders and write the reproduction report with its plots.", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Merge the result folders of finished runs and write the reproduction report (markdown) and"
                + " its plots (PNG, and SVG for print), in a folder named after the report, beside it.",
            "By default the report goes under results/, never over a tracked file; --update-docs refreshes the"
                + " committed docs/reproduction.md and its plots.",
            "A run folder is <slug>/seed-<n>/ (e.g. EXP02-salience/seed-1/) anywhere under RESULTS_DIR; it is"
                + " complete when it has summary.json.",
            "Each RESULTS_DIR is one parameter profile's: the profile it is named after (one of"
                + " ${bundle:defaults.profiles}), else the one whose parameters all its runs have (episodes, test runs, checkpoint"
                + " interval and window aside), else a set named after the folder. A folder with profile"
                + " sub-folders (OUT of 'reproduce --profiles') stands for them. Folders of one profile merge;"
                + " several profiles give a summary, side by side, and REPORT-<profile>.md beside it for each."},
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

    @Option(names = "--no-progress", description = "No progress lines on stderr.")
    boolean noProgress;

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
        Plotting.require();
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
        guard.outputFile(option, out).plotFolder(option + " (its plots)", ReproductionReport.plotDir(out));
        PrintWriter e = spec.commandLine().getErr();
        List<ProfileComparison.RunSet> sets = sets(expand(resultDirs, e));
        int runs = 0;
        int incomplete = 0;
        for (ProfileComparison.RunSet s : sets) {
            runs += s.scan().runs().size();
            incomplete += s.scan().incomplete().size();
        }
        List<String> legacy = requireTodaysScenes(sets);
        if (!legacy.isEmpty()) {
            e.println("conaim report: note: " + Words.count(legacy.size(), "run folder") + " made before run folders"
                    + " recorded their identity (no " + io.github.conaim.experiment.results.RunIdentity.FILE
                    + ", so their scenes are not checked): " + String.join(", ", legacy.stream().limit(3).map(
                            l -> l.substring(0, l.indexOf(": "))).toList()) + (legacy.size() > 3 ? " and "
                            + (legacy.size() - 3) + " more" : ""));
        }
        if (runs == 0 && incomplete == 0) {
            throw new InputException("no run folders (<slug>/seed-<n>, e.g. EXP02-salience/seed-1) under "
                    + String.join(", ", resultDirs.stream().map(Path::toString).toList()));
        }
        List<String> args = new ArrayList<>(spec.commandLine().getParseResult().originalArgs());
        args.remove("--no-progress"); // how it was shown does not change what the report says
        PrintWriter err = spec.commandLine().getErr();
        long t0 = System.nanoTime();
        ProfilesReport.Written w = ProfilesReport.write(sets, ReproduceCommand.command("report", args), out,
                TrajectoryRenderer.discover(), progress("report", !noProgress, err, t0), ReproduceCommand.tasks(sets));
        PrintWriter o = spec.commandLine().getOut();
        for (ReproductionReport.Written d : w.details()) {
            o.printf("wrote %s and %s in %s (from %s of %s, %d incomplete)%n", d.markdown(),
                    Words.count(d.plots().size(), "plot"), d.plotDir(), Words.count(d.runs(), "complete run"),
                    Words.count(d.configurations(), "configuration"), d.incomplete());
        }
        if (w.details().size() != 1) {
            o.printf("wrote %s (the summary of %d profiles: %s)%n", w.summary(), sets.size(),
                    String.join(", ", sets.stream().map(ProfileComparison.RunSet::label).toList()));
        }
        o.flush();
        for (ReproductionReport.Written d : w.details()) {
            for (Map.Entry<String, String> f : d.failedPlots().entrySet()) {
                e.println("conaim report: warning: plot " + f.getKey() + " not drawn: " + f.getValue());
            }
        }
        e.flush();
        return ConaimCli.EXIT_OK;
    }

    /**
     * Every complete run passes the one identity check ({@link io.github.conaim.experiment.results.RunCheck}):
     * its definition, identity and checkpoint agree with its summary, and it was made on the scene its
     * configuration simulates today (the report draws today's scene under its trajectories).
     *
     * @return the folders made before run folders recorded their identity, each with a line saying so
     * @throws InputException in one line naming the file and the field
     */
    static List<String> requireTodaysScenes(List<ProfileComparison.RunSet> sets) {
        Map<String, io.github.conaim.sim.scene.Scene> scenes = new LinkedHashMap<>();
        List<String> legacy = new ArrayList<>();
        for (ProfileComparison.RunSet s : sets) {
            for (io.github.conaim.experiment.results.StoredRun r : s.scan().runs()) {
                io.github.conaim.experiment.Experiment e = r.result().configuration().experiment();
                io.github.conaim.sim.scene.Scene scene = scenes.computeIfAbsent(e.scene(), n -> e.loadScene());
                io.github.conaim.experiment.results.RunCheck.Outcome o;
                try {
                    o = io.github.conaim.experiment.results.RunCheck.requireComplete(r.dir(),
                            io.github.conaim.experiment.results.RunCheck.Expected.of(r.result().configuration(),
                                    r.result().seed(), null, scene));
                } catch (IllegalArgumentException x) {
                    String m = x.getMessage().replace("; use another output folder, or remove this one to run again", "");
                    throw new InputException(m + (m.contains("field 'scene") || m.contains("another scene") ? "; the report draws today's scene, so report"
                            + " this run with the version that made it" : ""));
                }
                o.legacy().ifPresent(legacy::add);
            }
        }
        return legacy;
    }

    /**
     * A folder with sub-folders named after profiles ({@code OUT} of a {@code reproduce --profiles}
     * run) stands for those sub-folders.
     */
    static List<Path> expand(List<Path> dirs, PrintWriter err) {
        List<Path> out = new ArrayList<>();
        for (Path d : dirs) {
            List<Path> children = new ArrayList<>();
            for (Profile p : Profile.values()) {
                Path c = d.resolve(p.label());
                if (Files.isDirectory(c)) {
                    children.add(c);
                }
            }
            if (children.isEmpty() || Profile.ofLabel(fileName(d)).isPresent()) {
                out.add(d);
            } else {
                err.println("conaim report: " + d + " holds profile folders: reporting "
                        + String.join(", ", children.stream().map(Path::toString).toList())
                        + " (name other folders under it to report them too)");
                out.addAll(children);
            }
        }
        return out;
    }

    /**
     * Groups the folders into sets of runs, one per profile ({@link ProfileComparison#recognise}: by the
     * folder's name, else by its runs' parameters); a folder of no profile is a set named after it. Folders
     * of the same name merge (copies of one sweep from several machines).
     */
    static List<ProfileComparison.RunSet> sets(List<Path> dirs) {
        Map<String, List<Path>> folders = new LinkedHashMap<>();
        Map<String, Optional<Profile>> profiles = new LinkedHashMap<>();
        Map<String, ResultsScan> scans = new LinkedHashMap<>();
        for (Path d : dirs) {
            ResultsScan scan = ResultsStore.scan(List.of(d));
            Optional<Profile> p = ProfileComparison.recognise(d, scan);
            String label = p.map(Profile::label).orElse(otherLabel(d));
            folders.computeIfAbsent(label, k -> new ArrayList<>()).add(d);
            profiles.put(label, p);
            scans.put(label, scan);
        }
        List<ProfileComparison.RunSet> out = new ArrayList<>();
        for (Map.Entry<String, List<Path>> f : folders.entrySet()) {
            ResultsScan scan = f.getValue().size() == 1 ? scans.get(f.getKey()) : ResultsStore.scan(f.getValue());
            out.add(new ProfileComparison.RunSet(f.getKey(), profiles.get(f.getKey()),
                    f.getValue().stream().map(Path::toString).toList(), scan));
        }
        return out;
    }

    /** The name of a set of no profile: its folder's name, made safe for a file name. */
    private static String otherLabel(Path d) {
        String name = fileName(d).replaceAll("[^A-Za-z0-9._-]", "-");
        // reproduction-piaget.md is the Piagetian report's name
        return name.isEmpty() ? "runs" : name.equals("piaget") ? "piaget-runs" : name;
    }

    private static String fileName(Path d) {
        Path n = d.toAbsolutePath().normalize().getFileName();
        return n == null ? "" : n.toString();
    }

    /**
     * @param command the command's name, the lines' prefix
     * @param show    whether to print at all
     * @param err     where the lines go
     * @param t0      {@link System#nanoTime()} when the command began
     * @return a progress that prints one line per configuration whose figures are drawn
     */
    static io.github.conaim.app.report.ReportProgress progress(String command, boolean show, PrintWriter err, long t0) {
        if (!show) {
            return io.github.conaim.app.report.ReportProgress.NONE;
        }
        return (name, index, total, what) -> {
            err.println(String.format(java.util.Locale.ROOT, "%s: %s: figures of %s (%d/%d), %s so far",
                    command, name, what, Math.min(index + 1, total), total,
                    ProgressReporter.duration((System.nanoTime() - t0) / 1e9)));
            err.flush();
        };
    }
}

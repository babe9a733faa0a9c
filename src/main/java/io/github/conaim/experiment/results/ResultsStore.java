package io.github.conaim.experiment.results;

import io.github.conaim.core.io.AtomicFiles;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.ExperimentJson;
import io.github.conaim.experiment.run.AttentionSample;
import io.github.conaim.experiment.run.EpisodeMetrics;
import io.github.conaim.experiment.run.MetricsCsv;
import io.github.conaim.experiment.run.TimedPose;
import io.github.conaim.experiment.thesis.ThesisMeasure;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.TreeMap;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Collectors;
import java.util.stream.Stream;

/**
 * Stores finished runs, one folder each, and reads them back.
 *
 * <h2>Layout of {@code <out>/<slug>/seed-<n>/} (format version {@value #FORMAT_VERSION})</h2>
 * <ul>
 * <li>{@code config.json}: {@link ExperimentConfig#toJson()};</li>
 * <li>{@code train.csv}, {@code test.csv}: {@link MetricsCsv}, one line per episode;</li>
 * <li>{@code test-trajectory-<k>.csv}, one per test run: {@code t_ms,x,y,yaw};</li>
 * <li>{@code test-attention-0.csv}, attentive agents only: {@code t_ms,salience0..salience7,winner}
 *     of every cycle of test run 0 (winner −1 = none);</li>
 * <li>{@code summary.json}: identity, cost and the means of both phases (see {@link #summaryJson}).</li>
 * </ul>
 * Every file is written atomically and {@code summary.json} last: a folder with it holds a complete
 * run; without it the run did not finish. Rewriting a run first deletes its summary, so an
 * interrupted rewrite reads as incomplete, never as a mix of two runs. Doubles are written with
 * {@link Double#toString(double)} and read back bit for bit. Other files in the folder (a runner's
 * checkpoints) are left alone.
 *
 * <p>Reading checks every file and that they agree (the folder's name, the summary's identity and
 * counts, the CSV headers); a problem is a {@link ResultsFormatException} naming the file. The means
 * in {@code summary.json} are for people and other tools: readers recompute them from the CSVs.
 */
public final class ResultsStore {

    /** Version of the folder layout, written as {@code formatVersion} in {@code summary.json}. */
    public static final int FORMAT_VERSION = 1;
    /** The file that marks a run complete. */
    public static final String SUMMARY = "summary.json";
    /** The run's parameters. */
    public static final String CONFIG = "config.json";
    /** The definition of an experiment that is not the thesis's ({@link ExperimentJson}), in its runs' folders. */
    public static final String EXPERIMENT = "experiment.json";
    /** Training metrics. */
    public static final String TRAIN = "train.csv";
    /** Test metrics. */
    public static final String TEST = "test.csv";
    /** The attention trace of test run 0. */
    public static final String ATTENTION = "test-attention-0.csv";

    private static final String TRAJECTORY_HEADER = "t_ms,x,y,yaw";
    private static final Pattern TRAJECTORY_FILE = Pattern.compile("test-trajectory-(\\d+)\\.csv");
    private static final Pattern SEED_DIR = Pattern.compile("seed-(\\d{1,18})");
    private static final Pattern SLUG = Pattern.compile("([A-Za-z][A-Za-z0-9_]*)-([a-z-]+)");
    private static final int SCAN_DEPTH = 8;
    private static final org.slf4j.Logger LOG = org.slf4j.LoggerFactory.getLogger(ResultsStore.class);

    private ResultsStore() {
    }

    /** @return {@code out/<slug>/seed-<seed>} */
    public static Path runDir(Path out, Configuration configuration, long seed) {
        return out.resolve(configuration.slug()).resolve("seed-" + seed);
    }

    /** @return whether {@code runDir} holds a complete run (its {@code summary.json} exists) */
    public static boolean isComplete(Path runDir) {
        return Files.isRegularFile(runDir.resolve(SUMMARY));
    }

    /** @return the name of test run {@code k}'s trajectory file */
    public static String trajectoryFile(int k) {
        return "test-trajectory-" + k + ".csv";
    }

    // ------------------------------------------------------------------ writing

    /**
     * Writes {@code run} to {@code out/<slug>/seed-<n>/}, replacing a previous run of the same
     * configuration and seed.
     *
     * @return the run's folder
     * @throws UncheckedIOException naming the file that could not be written
     */
    public static Path write(Path out, RunResult run) {
        return write(out, run, null);
    }

    /**
     * Writes {@code run} as {@link #write(Path, RunResult)} does, with its {@link RunIdentity} (the
     * scene it simulated) in {@value RunIdentity#FILE}, written before {@code summary.json}; with
     * a null identity the folder gets none (and loses an earlier run's).
     *
     * @return the run's folder
     * @throws UncheckedIOException naming the file that could not be written
     */
    public static Path write(Path out, RunResult run, RunIdentity identity) {
        Path dir = runDir(out, run.configuration(), run.seed());
        try {
            Files.createDirectories(dir);
            Files.deleteIfExists(dir.resolve(SUMMARY));
            Files.deleteIfExists(dir.resolve(RunIdentity.FILE));
        } catch (IOException e) {
            throw new UncheckedIOException("cannot prepare " + dir + ": " + e.getMessage(), e);
        }
        if (identity != null) {
            if (!identity.slug().equals(run.slug()) || identity.seed() != run.seed()) {
                throw new IllegalArgumentException("the identity of " + identity.slug() + " seed " + identity.seed()
                        + " for a run of " + run.slug() + " seed " + run.seed());
            }
            identity.write(dir);
        }
        if (!run.configuration().experiment().isThesis()) {
            AtomicFiles.writeString(dir.resolve(EXPERIMENT), ExperimentJson.toJson(run.configuration().experiment()));
        }
        AtomicFiles.writeString(dir.resolve(CONFIG), run.config().toJson() + "\n");
        MetricsCsv.write(dir.resolve(TRAIN), run.actionNames(), run.train());
        MetricsCsv.write(dir.resolve(TEST), run.actionNames(), run.test());
        for (int k = 0; k < run.testTrajectories().size(); k++) {
            AtomicFiles.writeString(dir.resolve(trajectoryFile(k)), formatTrajectory(run.testTrajectories().get(k)));
        }
        if (!run.attention().isEmpty()) {
            AtomicFiles.writeString(dir.resolve(ATTENTION), formatAttention(run.attention()));
        }
        removeStale(dir, run);
        AtomicFiles.writeString(dir.resolve(SUMMARY), summaryJson(run));
        LOG.debug("stored {} in {}", run, dir);
        return dir;
    }

    /** Deletes trajectory and attention files an earlier run of this folder left and this one has not. */
    private static void removeStale(Path dir, RunResult run) {
        try (Stream<Path> files = Files.list(dir)) {
            for (Path f : files.collect(Collectors.toList())) {
                Matcher m = TRAJECTORY_FILE.matcher(f.getFileName().toString());
                boolean staleTrajectory = m.matches() && parseIndex(m.group(1)) >= run.testTrajectories().size();
                boolean staleAttention = f.getFileName().toString().equals(ATTENTION) && run.attention().isEmpty();
                if (staleTrajectory || staleAttention) {
                    Files.deleteIfExists(f);
                }
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot clean " + dir + ": " + e.getMessage(), e);
        }
    }

    private static long parseIndex(String digits) {
        try {
            return Long.parseLong(digits);
        } catch (NumberFormatException e) {
            return Long.MAX_VALUE;
        }
    }

    /** @return the CSV of one trajectory */
    static String formatTrajectory(List<TimedPose> poses) {
        StringBuilder sb = new StringBuilder(TRAJECTORY_HEADER).append('\n');
        for (TimedPose p : poses) {
            sb.append(p.tMs()).append(',').append(p.pose().x()).append(',').append(p.pose().y()).append(',')
                    .append(p.pose().yaw()).append('\n');
        }
        return sb.toString();
    }

    private static String attentionHeader() {
        StringBuilder sb = new StringBuilder("t_ms");
        for (int i = 0; i < AttentionSample.SIZE; i++) {
            sb.append(",salience").append(i);
        }
        return sb.append(",winner").toString();
    }

    /** @return the CSV of an attention trace */
    static String formatAttention(List<AttentionSample> samples) {
        StringBuilder sb = new StringBuilder(attentionHeader()).append('\n');
        for (AttentionSample s : samples) {
            sb.append(s.tMs());
            for (int i = 0; i < AttentionSample.SIZE; i++) {
                sb.append(',').append(s.salience(i));
            }
            sb.append(',').append(s.winner()).append('\n');
        }
        return sb.toString();
    }

    /**
     * The summary of a run: {@code formatVersion, slug, experiment, mode, seed, episodes, testRuns,
     * attentionSamples, wallSeconds, totalCycles, cyclesPerSecond, resumedFromEpisode, actions,
     * testActionCountsMean}
     * (action name → mean count over the test runs), {@code train} and {@code test} ({@code episodes,
     * meanReward, meanSteps, collisions, collisionRate}) and, when the thesis table has the
     * configuration, {@code thesis} ({@code column, measure, thesisValue, measured}; see
     * {@link ThesisMeasure}). Numbers that are undefined (a mean over no episodes) are null.
     *
     * @return the JSON text
     */
    public static String summaryJson(RunResult run) {
        return SummaryJson.write(run);
    }

    // ------------------------------------------------------------------ reading

    /**
     * Reads the complete run in {@code dir}.
     *
     * @throws ResultsFormatException naming the file when one is missing, malformed or disagrees
     *                                with the others (a folder without {@code summary.json} is
     *                                an incomplete run)
     */
    public static RunResult read(Path dir) {
        Path summaryFile = dir.resolve(SUMMARY);
        if (Files.isDirectory(summaryFile)) {
            throw new ResultsFormatException(summaryFile, "is a directory, expected the run's summary file");
        }
        if (!Files.isRegularFile(summaryFile)) {
            throw new ResultsFormatException(summaryFile, "no such file: the run is incomplete");
        }
        SummaryJson.Summary s = SummaryJson.read(summaryFile);
        checkFolderName(dir, s);
        Path configFile = dir.resolve(CONFIG);
        ExperimentConfig config;
        try {
            config = ExperimentConfig.load(configFile);
        } catch (IllegalArgumentException e) {
            throw new ResultsFormatException(configFile, stripSource(e.getMessage(), configFile), e);
        }
        crossCheck(dir, s, config);
        List<EpisodeMetrics> train = readMetrics(dir.resolve(TRAIN), EpisodeMetrics.TRAIN, s.actions(), s.episodes(),
                summaryFile, "episodes");
        List<EpisodeMetrics> test = readMetrics(dir.resolve(TEST), EpisodeMetrics.TEST, s.actions(), s.testRuns(),
                summaryFile, "testRuns");
        List<List<TimedPose>> trajectories = new ArrayList<>();
        for (int k = 0; k < s.testRuns(); k++) {
            trajectories.add(readTrajectory(dir.resolve(trajectoryFile(k))));
        }
        List<AttentionSample> attention = List.of();
        if (s.attentionSamples() > 0) {
            Path f = dir.resolve(ATTENTION);
            attention = readAttention(f);
            if (attention.size() != s.attentionSamples()) {
                throw new ResultsFormatException(f, attention.size() + " samples, but " + summaryFile.getFileName()
                        + " field 'attentionSamples' says " + s.attentionSamples());
            }
        }
        try {
            return new RunResult(s.configuration(), s.seed(), config, s.actions(), train, test, trajectories, attention,
                    s.wallSeconds(), s.totalCycles(), s.resumedFromEpisode(), s.cyclesRun());
        } catch (IllegalArgumentException e) {
            throw new ResultsFormatException(dir, "inconsistent run: " + e.getMessage(), e);
        }
    }

    /**
     * What {@code config.json} and {@code identity.json} state that {@code summary.json} states too
     * must agree with it: the episodes and test runs of the parameters, the configuration and the
     * seed of the identity (a folder without {@code identity.json} has nothing to compare).
     *
     * @throws ResultsFormatException naming the file, the field and both values
     */
    private static void crossCheck(Path dir, SummaryJson.Summary s, ExperimentConfig config) {
        Path configFile = dir.resolve(CONFIG);
        if (config.episodes() != s.episodes()) {
            throw disagree(configFile, "episodes", Integer.toString(config.episodes()), Integer.toString(s.episodes()));
        }
        if (config.testRuns() != s.testRuns()) {
            throw disagree(configFile, "testRuns", Integer.toString(config.testRuns()), Integer.toString(s.testRuns()));
        }
        Optional<RunIdentity> identity = RunIdentity.read(dir);
        if (identity.isPresent()) {
            Path file = dir.resolve(RunIdentity.FILE);
            if (!identity.get().slug().equals(s.configuration().slug())) {
                throw disagree(file, "slug", "\"" + identity.get().slug() + "\"", "\"" + s.configuration().slug() + "\"");
            }
            if (identity.get().seed() != s.seed()) {
                throw disagree(file, "seed", Long.toString(identity.get().seed()), Long.toString(s.seed()));
            }
        }
    }

    private static ResultsFormatException disagree(Path file, String field, String there, String summary) {
        return new ResultsFormatException(file, "field '" + field + "' is " + there + ", but " + SUMMARY
                + " field '" + field + "' says " + summary + ": the files are of different runs");
    }

    private static String stripSource(String message, Path file) {
        String prefix = file + ": ";
        return message.startsWith(prefix) ? message.substring(prefix.length()) : message;
    }

    private static void checkFolderName(Path dir, SummaryJson.Summary s) {
        Path abs = dir.toAbsolutePath().normalize();
        String name = abs.getFileName() == null ? "" : abs.getFileName().toString();
        String parent = abs.getParent() == null || abs.getParent().getFileName() == null ? ""
                : abs.getParent().getFileName().toString();
        String expected = s.configuration().slug() + "/seed-" + s.seed();
        if (!name.equals("seed-" + s.seed()) || !parent.equals(s.configuration().slug())) {
            throw new ResultsFormatException(dir.resolve(SUMMARY), "describes " + expected
                    + ", but the folder is " + parent + "/" + name);
        }
    }

    private static List<EpisodeMetrics> readMetrics(Path file, String phase, List<String> actions, int expectedRows,
            Path summaryFile, String summaryField) {
        if (!Files.isRegularFile(file)) {
            throw new ResultsFormatException(file, "no such file");
        }
        MetricsCsv.Table table;
        try {
            table = MetricsCsv.read(file);
        } catch (IllegalArgumentException e) {
            throw new ResultsFormatException(file, stripSource(e.getMessage(), file), e);
        }
        if (!table.actionNames().equals(actions)) {
            throw new ResultsFormatException(file, "line 1: action columns " + table.actionNames() + ", expected "
                    + actions);
        }
        List<EpisodeMetrics> rows = table.rows();
        for (int i = 0; i < rows.size(); i++) {
            if (!rows.get(i).phase().equals(phase)) {
                throw new ResultsFormatException(file, "episode " + rows.get(i).episode() + ": column 'phase' is '"
                        + rows.get(i).phase() + "', expected '" + phase + "'");
            }
        }
        if (rows.size() != expectedRows) {
            throw new ResultsFormatException(file, rows.size() + " episodes, but " + summaryFile.getFileName()
                    + " field '" + summaryField + "' says " + expectedRows);
        }
        return rows;
    }

    private static List<String> lines(Path file) {
        try {
            return MetricsCsv.readLines(file);
        } catch (io.github.conaim.core.io.TextFiles.NotTextException
                | io.github.conaim.core.io.InputFiles.RefusedException e) {
            throw new ResultsFormatException(file, e.getMessage());
        } catch (NoSuchFileException e) {
            throw new ResultsFormatException(file, "no such file");
        } catch (IOException e) {
            throw new ResultsFormatException(file, "cannot read: " + e.getMessage(), e);
        }
    }

    private static String[] header(Path file, List<String> lines, String expected) {
        if (lines.isEmpty() || !lines.get(0).equals(expected)) {
            throw new ResultsFormatException(file, "line 1: expected the header '" + expected + "', got '"
                    + (lines.isEmpty() ? "" : lines.get(0)) + "'");
        }
        return expected.split(",");
    }

    static List<TimedPose> readTrajectory(Path file) {
        List<String> lines = lines(file);
        String[] header = header(file, lines, TRAJECTORY_HEADER);
        List<TimedPose> out = new ArrayList<>();
        for (int ln = 1; ln < lines.size(); ln++) {
            if (lines.get(ln).isBlank()) {
                continue;
            }
            String[] f = fields(file, lines.get(ln), ln, header);
            long t = parseLong(file, ln, header[0], f[0]);
            double x = parseDouble(file, ln, header[1], f[1]);
            double y = parseDouble(file, ln, header[2], f[2]);
            double yaw = parseDouble(file, ln, header[3], f[3]);
            out.add(TimedPose.of(t, x, y, yaw));
        }
        return out;
    }

    static List<AttentionSample> readAttention(Path file) {
        List<String> lines = lines(file);
        String[] header = header(file, lines, attentionHeader());
        List<AttentionSample> out = new ArrayList<>();
        for (int ln = 1; ln < lines.size(); ln++) {
            if (lines.get(ln).isBlank()) {
                continue;
            }
            String[] f = fields(file, lines.get(ln), ln, header);
            long t = parseLong(file, ln, header[0], f[0]);
            double[] s = new double[AttentionSample.SIZE];
            for (int i = 0; i < s.length; i++) {
                s[i] = parseDouble(file, ln, header[i + 1], f[i + 1]);
            }
            long w = parseLong(file, ln, "winner", f[f.length - 1]);
            if (w < AttentionSample.NO_WINNER || w >= AttentionSample.SIZE) {
                throw new ResultsFormatException(file, "line " + (ln + 1) + ", column 'winner': " + w
                        + " is neither -1 (none) nor in [0, " + AttentionSample.SIZE + ")");
            }
            out.add(new AttentionSample(t, s, (int) w));
        }
        return out;
    }

    private static String[] fields(Path file, String line, int ln, String[] header) {
        String[] f = line.split(",", -1);
        if (f.length != header.length) {
            throw new ResultsFormatException(file, "line " + (ln + 1) + ": " + f.length + " columns, the header has "
                    + header.length);
        }
        return f;
    }

    private static long parseLong(Path file, int ln, String column, String text) {
        try {
            return Long.parseLong(text);
        } catch (NumberFormatException e) {
            throw new ResultsFormatException(file, "line " + (ln + 1) + ", column '" + column + "': '" + text
                    + "' is not an integer");
        }
    }

    private static double parseDouble(Path file, int ln, String column, String text) {
        double v;
        try {
            v = Double.parseDouble(text);
        } catch (NumberFormatException e) {
            throw new ResultsFormatException(file, "line " + (ln + 1) + ", column '" + column + "': '" + text
                    + "' is not a number");
        }
        if (!Double.isFinite(v)) {
            throw new ResultsFormatException(file, "line " + (ln + 1) + ", column '" + column + "': " + text
                    + " is not finite");
        }
        return v;
    }

    // ------------------------------------------------------------------ scanning

    /**
     * Finds every run folder ({@code <slug>/seed-<n>}) under {@code roots} (each may be a batch's
     * output folder, a slug folder or a run folder), reads the complete ones and lists the others.
     * The same configuration and seed complete in two places is an error: merging is for folders of
     * different runs. A complete copy wins over incomplete ones.
     *
     * @throws IllegalArgumentException    if a root is not a directory
     * @throws ResultsFormatException      naming the file of a complete run that cannot be read
     */
    public static ResultsScan scan(List<Path> roots) {
        Map<String, List<Path>> found = new TreeMap<>();
        Map<String, Configuration> configurations = new LinkedHashMap<>();
        Map<String, Long> seeds = new LinkedHashMap<>();
        for (Path root : roots) {
            if (!Files.isDirectory(root)) {
                throw new IllegalArgumentException("results folder " + root + ": no such directory");
            }
            List<Path> dirs;
            try (Stream<Path> walk = Files.walk(root, SCAN_DEPTH)) {
                dirs = walk.filter(Files::isDirectory).sorted().collect(Collectors.toList());
            } catch (IOException | UncheckedIOException e) {
                throw new IllegalArgumentException("results folder " + root + ": cannot list: " + e.getMessage(), e);
            }
            for (Path d : dirs) {
                Path abs = d.toAbsolutePath().normalize();
                if (abs.getFileName() == null || abs.getParent() == null || abs.getParent().getFileName() == null) {
                    continue;
                }
                Matcher seed = SEED_DIR.matcher(abs.getFileName().toString());
                if (!seed.matches()) {
                    continue;
                }
                Optional<Configuration> c = parseSlug(abs.getParent().getFileName().toString(), abs);
                if (c.isEmpty()) {
                    requireNoLostDefinition(abs);
                    continue;
                }
                String key = c.get().slug() + "/seed-" + Long.parseLong(seed.group(1));
                List<Path> at = found.computeIfAbsent(key, k -> new ArrayList<>());
                // the same folder reached through two roots is one run; keep the path as the user gave it
                if (at.stream().noneMatch(p -> p.toAbsolutePath().normalize().equals(abs))) {
                    at.add(d);
                }
                configurations.put(key, c.get());
                seeds.put(key, Long.parseLong(seed.group(1)));
            }
        }
        List<StoredRun> runs = new ArrayList<>();
        List<IncompleteRun> incomplete = new ArrayList<>();
        for (Map.Entry<String, List<Path>> e : found.entrySet()) {
            for (Path d : e.getValue()) {
                Path summary = d.resolve(SUMMARY);
                if (Files.exists(summary) && !Files.isRegularFile(summary)) {
                    throw new ResultsFormatException(summary, "is not a regular file (a directory?), expected the run's"
                            + " summary");
                }
            }
            List<Path> complete = e.getValue().stream().filter(ResultsStore::isComplete).collect(Collectors.toList());
            if (complete.size() > 1) {
                throw new ResultsFormatException(complete.get(1), "run " + e.getKey() + " is also complete in "
                        + complete.get(0) + "; merge result folders of different runs only");
            }
            if (complete.size() == 1) {
                runs.add(new StoredRun(complete.get(0), read(complete.get(0))));
            } else {
                Path dir = e.getValue().get(0);
                incomplete.add(new IncompleteRun(dir, configurations.get(e.getKey()), seeds.get(e.getKey()),
                        describeIncomplete(e.getValue())));
            }
        }
        Comparator<Configuration> order = Configuration.order();
        runs.sort(Comparator.comparing((StoredRun r) -> r.result().configuration(), order)
                .thenComparingLong(r -> r.result().seed()));
        incomplete.sort(Comparator.comparing(IncompleteRun::configuration, order)
                .thenComparingLong(IncompleteRun::seed));
        return new ResultsScan(runs, incomplete);
    }

    /**
     * A run folder whose slug names no experiment the scan knows, but which holds a run (a summary or
     * an identity) of an experiment that is not the thesis's, has lost its definition: refused
     * rather than passed over.
     *
     * @throws ResultsFormatException naming {@value #EXPERIMENT}
     */
    private static void requireNoLostDefinition(Path dir) {
        Matcher m = SLUG.matcher(dir.getParent().getFileName().toString());
        if (!m.matches() || io.github.conaim.experiment.Experiments.thesis().find(m.group(1)).isPresent()) {
            return;
        }
        java.nio.file.LinkOption nofollow = java.nio.file.LinkOption.NOFOLLOW_LINKS;
        if (!Files.exists(dir.resolve(SUMMARY), nofollow) && !Files.exists(dir.resolve(RunIdentity.FILE), nofollow)) {
            return;
        }
        Path def = dir.resolve(EXPERIMENT);
        if (!Files.exists(def, nofollow)) {
            throw new ResultsFormatException(def, "missing: the run names the experiment " + m.group(1) + ", which is"
                    + " not the thesis's, and a run of one's own experiment stores its definition there");
        }
        String kind = RunCheck.kind(def);
        if (kind != null) {
            throw new ResultsFormatException(def, kind + ", expected the run's stored definition");
        }
        throw new ResultsFormatException(def, "does not define the experiment " + m.group(1) + " with the mode the"
                + " folder " + dir.getParent().getFileName() + " names");
    }

    private static String describeIncomplete(List<Path> dirs) {
        List<String> parts = new ArrayList<>();
        for (Path d : dirs) {
            List<String> names;
            try (Stream<Path> files = Files.list(d)) {
                names = files.map(p -> p.getFileName().toString()).sorted().collect(Collectors.toList());
            } catch (IOException e) {
                names = List.of("(cannot list: " + e.getMessage() + ")");
            }
            String files = names.isEmpty() ? "no files" : "files: " + String.join(", ", names);
            parts.add(dirs.size() == 1 ? files : d + " has " + files);
        }
        return "no " + SUMMARY + " (the run did not finish); " + String.join("; ", parts);
    }

    /** @return the configuration of the thesis's a folder name such as {@code EXP02-salience-sonar} names, if any */
    public static Optional<Configuration> parseSlug(String name) {
        return parseSlug(name, null);
    }

    /**
     * @param name   a folder name such as {@code EXP02-salience-sonar}
     * @param runDir a run folder under it, whose {@value #EXPERIMENT} defines an experiment that is
     *               not the thesis's, or null
     * @return the configuration it names, if any
     * @throws ResultsFormatException naming the stored definition that cannot be read
     */
    public static Optional<Configuration> parseSlug(String name, Path runDir) {
        Matcher m = SLUG.matcher(name);
        if (!m.matches()) {
            return Optional.empty();
        }
        Optional<Experiment> e = StoredDefinition.experimentOf(m.group(1), runDir);
        if (e.isEmpty()) {
            return Optional.empty();
        }
        try {
            Configuration c = new Configuration(e.get(), Configuration.parseMode(e.get(), m.group(2)));
            return c.slug().equals(name) ? Optional.of(c) : Optional.empty();
        } catch (IllegalArgumentException bad) {
            return Optional.empty();
        }
    }
}

package io.github.conaim.experiment.study;

import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.Profile;
import io.github.conaim.experiment.results.ResultsScan;
import io.github.conaim.experiment.results.RunResult;
import io.github.conaim.experiment.results.StoredRun;
import io.github.conaim.experiment.run.EpisodeMetrics;
import io.github.conaim.experiment.stats.Statistics;
import io.github.conaim.experiment.thesis.ThesisMeasure;
import io.github.conaim.experiment.thesis.ThesisReference;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.StateMode;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.Set;
import java.util.TreeSet;

/**
 * The runs of one or more parameter profiles scored against the thesis's table (§7.5, SPEC §7), as
 * the learning study's protocol (docs/study-protocol.md) scores a setting, over the full table:
 * <ul>
 *   <li><b>pairs in order</b>: within each of the table's 4 rows (EXP02, EXP05, EXP03, EXP06), each of
 *       the 6 pairs of its 4 cells is in the thesis's order when our means across seeds differ in the
 *       same direction as the thesis's values (a tie of ours is out of order): 0 to 24;</li>
 *   <li><b>RMS</b>: the root mean square of ln((ours + 1) / (thesis + 1)) over the 16 cells, ours being
 *       the mean across seeds (the non-attentive runs stand in two cells each, as in the thesis);</li>
 *   <li><b>C2</b>: EXP02-salience rotates towards the winner more than EXP02-sonar and
 *       EXP02-salience-sonar rotate and EXP01 turns, each by a one-sided Mann–Whitney U test
 *       (p &lt; {@link StudyAnalysis#ALPHA}) over the test runs pooled across seeds;</li>
 *   <li><b>C3</b>: the mean test reward of EXP02-salience is at least 0.8 times EXP02-sonar's (means
 *       over the pooled test runs).</li>
 * </ul>
 * C1 and C4 compare trained agents with untrained twins, which a reproduction does not run. A
 * measure whose configurations have no complete run is left out (pairs, cells) or not scored
 * (claims). {@link #closest} ranks the sets as the protocol ranks settings, restricted to what a
 * reproduction scores: claims C2–C3 held (more first), pairs in order (more first), RMS (lower first).
 */
public final class ProfileComparison {

    /** The thesis table's rows. */
    public static final List<Experiment> ROWS = List.of(Experiment.EXP02, Experiment.EXP05, Experiment.EXP03,
            Experiment.EXP06);
    /** The thesis table's columns: state mode names, then {@link ThesisReference#NON_ATTENTIVE}. */
    public static final List<String> COLUMNS = List.of(StateMode.SALIENCE.name(), StateMode.SONAR.name(),
            StateMode.SALIENCE_SONAR.name(), ThesisReference.NON_ATTENTIVE);
    /** Cells of the table. */
    public static final int CELLS = ROWS.size() * COLUMNS.size();
    /** Ordering pairs of the table: 6 per row. */
    public static final int PAIRS = ROWS.size() * COLUMNS.size() * (COLUMNS.size() - 1) / 2;
    /** C3's share of the sonar mode's test reward. */
    public static final double C3_SHARE = 0.8;

    /**
     * The runs of one profile, or of parameters that are no profile's.
     *
     * @param label   how the report names the set: the profile's label, or the folder's name
     * @param profile the profile, if the set is one's
     * @param sources the result folders it was read from, as given
     * @param scan    its runs
     */
    public record RunSet(String label, Optional<Profile> profile, List<String> sources, ResultsScan scan) {

        /** Copies the sources. */
        public RunSet {
            Objects.requireNonNull(label, "label");
            Objects.requireNonNull(profile, "profile");
            sources = List.copyOf(sources);
            Objects.requireNonNull(scan, "scan");
        }
    }

    /**
     * One cell of the thesis's table.
     *
     * @param row     the attentive experiment of its row
     * @param column  its column
     * @param measure what it counts and the thesis's value
     * @param seeds   the seeds of its complete runs, ascending
     * @param perSeed each seed's mean count over its test runs, in seed order
     * @param ci      their mean with its Student-t 95% interval (NaN without runs; no interval with one)
     */
    public record Cell(Experiment row, String column, ThesisMeasure measure, List<Long> seeds, double[] perSeed,
            Statistics.Estimate ci) {

        /** Copies the arrays. */
        public Cell {
            seeds = List.copyOf(seeds);
            perSeed = perSeed.clone();
        }

        @Override
        public double[] perSeed() {
            return perSeed.clone();
        }

        /** @return whether the cell's configuration has a complete run */
        public boolean measured() {
            return perSeed.length > 0;
        }

        /** @return our mean across seeds (NaN when not measured) */
        public double mean() {
            return ci.value();
        }

        /** @return the thesis's value */
        public double thesis() {
            return measure.thesisValue();
        }

        /** @return the configuration it measures */
        public Configuration configuration() {
            return measure.configuration();
        }
    }

    /**
     * How a configuration's agents fare in their test runs.
     *
     * @param configuration the configuration
     * @param testRuns      its test runs, pooled over seeds
     * @param medianActions the median actions per test run (two-peaked: the limit, or an early crash)
     * @param fullLength    test runs that reached their limit of actions without colliding
     * @param collisionRate the share of test runs that collided
     * @param seeds         the seeds of its complete runs
     * @param perSeedReward each seed's mean test reward
     * @param reward        their mean with its Student-t 95% interval
     */
    public record Survival(Configuration configuration, int testRuns, double medianActions, int fullLength,
            double collisionRate, List<Long> seeds, double[] perSeedReward, Statistics.Estimate reward) {

        /** Copies the arrays. */
        public Survival {
            seeds = List.copyOf(seeds);
            perSeedReward = perSeedReward.clone();
        }

        @Override
        public double[] perSeedReward() {
            return perSeedReward.clone();
        }
    }

    /**
     * The scores of one set against the thesis.
     *
     * @param pairsInOrder  pairs of the table in the thesis's order, 0..{@link #PAIRS}
     * @param pairsMeasured pairs whose two cells are both measured
     * @param rms           RMS of ln((ours + 1) / (thesis + 1)) over the measured cells (NaN with none)
     * @param cellsMeasured cells measured, 0..{@link #CELLS}
     * @param c2            whether C2 holds; empty when one of its configurations has no test run
     * @param c3            whether C3 holds; empty when one of its configurations has no test run
     */
    public record Verdict(int pairsInOrder, int pairsMeasured, double rms, int cellsMeasured, Optional<Boolean> c2,
            Optional<Boolean> c3) {

        /** @return how many of C2, C3 hold */
        public int claimsHeld() {
            return (c2.orElse(false) ? 1 : 0) + (c3.orElse(false) ? 1 : 0);
        }
    }

    /**
     * Where a set's runs come from.
     *
     * @param runs            complete runs
     * @param configurations  configurations with a complete run
     * @param incomplete      incomplete run folders
     * @param seeds           the seeds of the complete runs
     * @param episodes        their training episode counts
     * @param testProtocols   their test protocols, e.g. {@code 3 test runs of at most 3000 actions}
     * @param profileMismatch for a profile's set, each difference of runs' parameters from the
     *                        profile's ({@link Profile#differences}, e.g. {@code "learner: STANDARD vs CST"})
     *                        with the number of runs that have it, in the order first met
     */
    public record Provenance(int runs, int configurations, int incomplete, Set<Long> seeds, Set<Integer> episodes,
            Set<String> testProtocols, Map<String, Integer> profileMismatch) {

        /** Copies the collections. */
        public Provenance {
            seeds = java.util.Collections.unmodifiableSet(new TreeSet<>(seeds));
            episodes = java.util.Collections.unmodifiableSet(new TreeSet<>(episodes));
            testProtocols = java.util.Collections.unmodifiableSet(new LinkedHashSet<>(testProtocols));
            profileMismatch = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(profileMismatch));
        }
    }

    /**
     * A set and its scores.
     *
     * @param set        the runs
     * @param cells      the 16 cells, row by row in {@link #ROWS} order, columns in {@link #COLUMNS} order
     * @param survival   the test survival of every configuration with a complete run, in
     *                   {@link Configuration#all()} order
     * @param verdict    the scores against the thesis
     * @param provenance where its runs come from
     */
    public record Scored(RunSet set, List<Cell> cells, List<Survival> survival, Verdict verdict,
            Provenance provenance) {

        /** Copies the lists. */
        public Scored {
            cells = List.copyOf(cells);
            survival = List.copyOf(survival);
        }

        /** @return the cell of {@code row} and {@code column} */
        public Cell cell(Experiment row, String column) {
            return cells.stream().filter(c -> c.row() == row && c.column().equals(column)).findFirst()
                    .orElseThrow(() -> new IllegalArgumentException("no cell " + row + "/" + column));
        }

        /** @return the survival of {@code c}, if it has a complete run */
        public Optional<Survival> survival(Configuration c) {
            return survival.stream().filter(s -> s.configuration().equals(c)).findFirst();
        }
    }

    private ProfileComparison() {
    }

    /** @return the configuration of a cell: the row's experiment in the column's mode, or the row's baseline */
    public static Configuration configuration(Experiment row, String column) {
        return column.equals(ThesisReference.NON_ATTENTIVE) ? new Configuration(row.baseline(), StateMode.SONAR)
                : new Configuration(row, StateMode.valueOf(column));
    }

    /**
     * The profile of a result folder: the profile whose label is the folder's name; otherwise the
     * one profile whose parameters every complete run under it has ({@link Profile#differences}
     * empty); otherwise none (no run, no profile matching, or several matching the same parameters).
     *
     * @param folder the folder, as given
     * @param scan   its runs
     */
    public static Optional<Profile> recognise(Path folder, ResultsScan scan) {
        Path name = folder.toAbsolutePath().normalize().getFileName();
        if (name != null) {
            Optional<Profile> byName = Profile.ofLabel(name.toString());
            if (byName.isPresent()) {
                return byName;
            }
        }
        if (scan.runs().isEmpty()) {
            return Optional.empty();
        }
        List<Profile> matching = new ArrayList<>();
        for (Profile p : Profile.values()) {
            boolean all = true;
            for (StoredRun r : scan.runs()) {
                if (!p.differences(r.result().config(), r.result().configuration()).isEmpty()) {
                    all = false;
                    break;
                }
            }
            if (all) {
                matching.add(p);
            }
        }
        return matching.size() == 1 ? Optional.of(matching.get(0)) : Optional.empty();
    }

    /** @return the scores of {@code set} */
    public static Scored score(RunSet set) {
        var byConfiguration = set.scan().byConfiguration();
        List<Cell> cells = new ArrayList<>();
        for (Experiment row : ROWS) {
            for (String column : COLUMNS) {
                Configuration c = configuration(row, column);
                ThesisMeasure m = ThesisMeasure.of(c).orElseThrow(
                        () -> new IllegalStateException("the thesis table has no value for " + c));
                // a run without test runs has no count: it is left out of the cell
                List<StoredRun> runs = byConfiguration.getOrDefault(c, List.of()).stream()
                        .filter(r -> !r.result().test().isEmpty()).toList();
                double[] perSeed = runs.stream().mapToDouble(r -> m.measured(r.result())).toArray();
                cells.add(new Cell(row, column, m, seeds(runs), perSeed, Statistics.meanCi(perSeed)));
            }
        }
        List<Survival> survival = new ArrayList<>();
        for (var e : byConfiguration.entrySet()) {
            survival.add(survival(e.getKey(), e.getValue()));
        }
        Verdict v = verdict(cells, byConfiguration);
        return new Scored(set, cells, survival, v, provenance(set));
    }

    /**
     * @return the sets closest to the thesis by the rule of the class comment: one, or several tied
     *         on every score, in the given order
     */
    public static List<Scored> closest(List<Scored> scored) {
        Comparator<Scored> rule = Comparator.comparingInt((Scored s) -> s.verdict().claimsHeld()).reversed()
                .thenComparing(Comparator.comparingInt((Scored s) -> s.verdict().pairsInOrder()).reversed())
                .thenComparingDouble(s -> Double.isNaN(s.verdict().rms()) ? Double.POSITIVE_INFINITY
                        : s.verdict().rms());
        Scored best = scored.stream().min(rule).orElseThrow(() -> new IllegalArgumentException("no sets"));
        return scored.stream().filter(s -> rule.compare(s, best) == 0).toList();
    }

    private static List<Long> seeds(List<StoredRun> runs) {
        return runs.stream().map(r -> r.result().seed()).toList();
    }

    private static Survival survival(Configuration c, List<StoredRun> runs) {
        List<Double> steps = new ArrayList<>();
        int full = 0;
        int collided = 0;
        double[] reward = new double[runs.size()];
        for (int i = 0; i < runs.size(); i++) {
            RunResult r = runs.get(i).result();
            for (EpisodeMetrics m : r.test()) {
                steps.add((double) m.steps());
                collided += m.collided() ? 1 : 0;
                full += !m.collided() && m.steps() >= r.config().protocol().testMaxActions() ? 1 : 0;
            }
            reward[i] = r.testStats().meanReward();
        }
        double[] s = steps.stream().mapToDouble(Double::doubleValue).toArray();
        double[] finite = java.util.Arrays.stream(reward).filter(v -> !Double.isNaN(v)).toArray();
        return new Survival(c, s.length, Statistics.median(s), full, s.length == 0 ? Double.NaN
                : (double) collided / s.length, seeds(runs), reward, Statistics.meanCi(finite));
    }

    private static Verdict verdict(List<Cell> cells, java.util.Map<Configuration, List<StoredRun>> runs) {
        int inOrder = 0;
        int measuredPairs = 0;
        double squares = 0;
        int measuredCells = 0;
        for (Experiment row : ROWS) {
            List<Cell> of = cells.stream().filter(c -> c.row() == row).toList();
            for (int i = 0; i < of.size(); i++) {
                Cell a = of.get(i);
                if (a.measured()) {
                    double l = Math.log((a.mean() + 1) / (a.thesis() + 1));
                    squares += l * l;
                    measuredCells++;
                }
                for (int j = i + 1; j < of.size(); j++) {
                    Cell b = of.get(j);
                    if (!a.measured() || !b.measured()) {
                        continue;
                    }
                    measuredPairs++;
                    if (Math.signum(a.thesis() - b.thesis()) == Math.signum(a.mean() - b.mean())) {
                        inOrder++;
                    }
                }
            }
        }
        double rms = measuredCells == 0 ? Double.NaN : Math.sqrt(squares / measuredCells);
        Optional<double[]> sal = testCounts(runs, StudyAnalysis.SALIENCE);
        Optional<double[]> son = testCounts(runs, StudyAnalysis.SONAR);
        Optional<double[]> both = testCounts(runs, StudyAnalysis.BOTH);
        Optional<double[]> exp01 = testCounts(runs, StudyAnalysis.EXP01);
        Optional<Boolean> c2 = sal.isPresent() && son.isPresent() && both.isPresent() && exp01.isPresent()
                ? Optional.of(greater(sal.get(), son.get()) && greater(sal.get(), both.get())
                        && greater(sal.get(), exp01.get()))
                : Optional.empty();
        Optional<double[]> salReward = testRewards(runs, StudyAnalysis.SALIENCE);
        Optional<double[]> sonReward = testRewards(runs, StudyAnalysis.SONAR);
        Optional<Boolean> c3 = salReward.isPresent() && sonReward.isPresent()
                ? Optional.of(Statistics.mean(salReward.get()) >= C3_SHARE * Statistics.mean(sonReward.get()))
                : Optional.empty();
        return new Verdict(inOrder, measuredPairs, rms, measuredCells, c2, c3);
    }

    private static boolean greater(double[] a, double[] b) {
        return Statistics.mannWhitneyGreater(a, b) < StudyAnalysis.ALPHA;
    }

    /** The thesis's count in every test run of {@code c}, pooled over seeds; empty without test runs. */
    private static Optional<double[]> testCounts(java.util.Map<Configuration, List<StoredRun>> runs,
            Configuration c) {
        ThesisMeasure m = ThesisMeasure.of(c).orElseThrow();
        List<Action> actions = c.experiment().actions().asList();
        List<Double> out = new ArrayList<>();
        for (StoredRun r : runs.getOrDefault(c, List.of())) {
            for (EpisodeMetrics e : r.result().test()) {
                int k = 0;
                for (Action a : m.actions()) {
                    k += e.actionCount(actions.indexOf(a));
                }
                out.add((double) k);
            }
        }
        return out.isEmpty() ? Optional.empty() : Optional.of(out.stream().mapToDouble(Double::doubleValue).toArray());
    }

    /** The total reward of every test run of {@code c}, pooled over seeds; empty without test runs. */
    private static Optional<double[]> testRewards(java.util.Map<Configuration, List<StoredRun>> runs,
            Configuration c) {
        List<Double> out = new ArrayList<>();
        for (StoredRun r : runs.getOrDefault(c, List.of())) {
            for (EpisodeMetrics e : r.result().test()) {
                out.add(e.totalReward());
            }
        }
        return out.isEmpty() ? Optional.empty() : Optional.of(out.stream().mapToDouble(Double::doubleValue).toArray());
    }

    private static Provenance provenance(RunSet set) {
        Set<Long> seeds = new TreeSet<>();
        Set<Integer> episodes = new TreeSet<>();
        Set<String> protocols = new LinkedHashSet<>();
        Map<String, Integer> mismatch = new LinkedHashMap<>();
        for (StoredRun r : set.scan().runs()) {
            RunResult x = r.result();
            seeds.add(x.seed());
            episodes.add(x.train().size());
            protocols.add(x.test().size() + " test " + (x.test().size() == 1 ? "run" : "runs") + " of at most "
                    + x.config().protocol().testMaxActions() + " actions");
            if (set.profile().isPresent()) {
                for (String d : set.profile().get().differences(x.config(), x.configuration())) {
                    mismatch.merge(d, 1, Integer::sum);
                }
            }
        }
        return new Provenance(set.scan().runs().size(), set.scan().byConfiguration().size(),
                set.scan().incomplete().size(), seeds, episodes, protocols, mismatch);
    }
}

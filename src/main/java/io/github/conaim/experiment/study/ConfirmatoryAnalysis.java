package io.github.conaim.experiment.study;

import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.ConfigField;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.results.ResultsStore;
import io.github.conaim.experiment.run.EpisodeMetrics;
import io.github.conaim.experiment.run.MetricsCsv;
import io.github.conaim.experiment.stats.Statistics;
import io.github.conaim.experiment.thesis.ThesisMeasure;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.StateDiscretiser;
import io.github.conaim.learning.StateMode;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Predicate;

/**
 * The analysis of the confirmatory learning study (docs/study-2-protocol.md) over a finished
 * {@link Sweep}: every run's test scores against its untrained twin, the gate (C1 per
 * configuration on survival and area), the exploration score, and the pre-registered rule that
 * ranks the settings for a {@link Group} of configurations and picks a profile from them.
 *
 * <p>Scores of a test run: survival (actions before a collision or the limit), forward share
 * (MOVE_FORWARD actions over all), area (0.25 m cells visited), distance travelled (m) and
 * whether it collided. They tell the task from its cheap imitations: standing still and spinning
 * survive but cover no area; shimmying survives with a forward share near 0.
 */
public final class ConfirmatoryAnalysis {

    /** Significance level of the one-sided rank tests. */
    public static final double ALPHA = 0.05;
    /** The thesis's discount (§7.4); another γ is beyond the thesis. */
    public static final double THESIS_GAMMA = 0.9;
    /** The area target: trained area over the untrained twin's. */
    public static final double AREA_TARGET = 3.0;

    /** A set of configurations a profile is picked for. */
    public enum Group {
        /** The thesis's configurations: EXP01 over the sonars, EXP02/EXP03 over the thesis's three encoders. */
        THESIS(c -> c.thesis()),
        /** EXP01 over the sonars and EXP02/EXP03 over the attentional encoders beyond the thesis. */
        ATTENTIVE(c -> !c.experiment().attentive() || c.mode().beyondThesis());

        private final Predicate<Configuration> member;

        Group(Predicate<Configuration> member) {
            this.member = member;
        }

        /** @return whether the configuration belongs to the group */
        public boolean contains(Configuration c) {
            return member.test(c);
        }

        /** @return the forward-share target of a configuration: 0.5 for EXP01, 0.4 for an attentive agent */
        public static double forwardTarget(Configuration c) {
            return c.experiment().attentive() ? 0.4 : 0.5;
        }
    }

    /**
     * The test runs of one configuration in one setting: one value per test run, seeds in design
     * order, and one mean per seed.
     */
    public record Runs(double[] survival, double[] forwardShare, double[] area, double[] distance, double[] collided,
            double[] reward, double[] thesisCount, Map<String, double[]> perSeed) {
    }

    /**
     * One configuration of one setting against its twin.
     *
     * @param configuration the configuration
     * @param trained       the trained agent's test runs
     * @param untrained     the untrained twin's
     * @param pSurvival     one-sided Mann–Whitney p of trained survival over the twin's
     * @param pArea         the same for area
     * @param areaRatio     mean trained area over mean twin area
     */
    public record Cell(Configuration configuration, Runs trained, Runs untrained, double pSurvival, double pArea,
            double areaRatio) {

        /** @return C1: the trained agent beats its twin on survival and area, p &lt; {@link #ALPHA} */
        public boolean c1() {
            return pSurvival < ALPHA && pArea < ALPHA;
        }

        /** @return min(1, forward share/target) · min(1, area ratio/3): 1 when both targets are met */
        public double exploration() {
            double f = Statistics.mean(trained.forwardShare()) / Group.forwardTarget(configuration);
            double a = areaRatio / AREA_TARGET;
            return Math.min(1, f) * Math.min(1, Double.isNaN(a) ? 0 : a);
        }
    }

    /**
     * One setting and its scores.
     *
     * @param id       e.g. {@code t03-p0}
     * @param training the training setting
     * @param test     the test variant
     * @param params   its parameters
     * @param cells    by configuration, in design order
     * @param beyond   the beyond-thesis factors it uses (empty: a thesis setting)
     */
    public record SettingResult(String id, SweepDesign.Setting training, SweepDesign.Setting test,
            ExperimentConfig params, Map<Configuration, Cell> cells, List<String> beyond) {

        /** @return the cells of a group's configurations */
        public List<Cell> cells(Group g) {
            return cells.values().stream().filter(c -> g.contains(c.configuration())).toList();
        }

        /** @return how many of the group's configurations pass C1 */
        public int c1Count(Group g) {
            return (int) cells(g).stream().filter(Cell::c1).count();
        }

        /** @return whether every configuration of the group passes C1 */
        public boolean gate(Group g) {
            return !cells(g).isEmpty() && c1Count(g) == cells(g).size();
        }

        /** @return the mean exploration score of the group's configurations */
        public double exploration(Group g) {
            return cells(g).stream().mapToDouble(Cell::exploration).average().orElse(0);
        }

        /** @return the exploration tier: ⌊20 · exploration⌋ */
        public int explorationTier(Group g) {
            return (int) Math.floor(20 * exploration(g) + 1e-9);
        }

        /** @return the mean test collision rate of the group's configurations */
        public double collisionRate(Group g) {
            return cells(g).stream().mapToDouble(c -> Statistics.mean(c.trained().collided())).average().orElse(1);
        }

        /**
         * @return the pairs of the thesis's EXP02 row (Salience &gt; Sonar &gt; Salience + Sonar &gt;
         *         non-attentive, by the thesis's count) in order, 0..6; 0 when a cell is missing
         */
        public int orderPairs() {
            double[] v = new double[4];
            Configuration[] row = thesisRow();
            for (int i = 0; i < 4; i++) {
                Cell c = cells.get(row[i]);
                if (c == null) {
                    return 0;
                }
                v[i] = Statistics.mean(c.trained().thesisCount());
            }
            int n = 0;
            for (int i = 0; i < 4; i++) {
                for (int j = i + 1; j < 4; j++) {
                    n += v[i] > v[j] ? 1 : 0;
                }
            }
            return n;
        }

        /** @return the RMS of ln((ours + 1)/(thesis + 1)) over the EXP02 row, NaN when a cell is missing */
        public double rms() {
            double s = 0;
            for (Configuration c : thesisRow()) {
                Cell cell = cells.get(c);
                if (cell == null) {
                    return Double.NaN;
                }
                double l = Math.log((Statistics.mean(cell.trained().thesisCount()) + 1)
                        / (ThesisMeasure.of(c).orElseThrow().thesisValue() + 1));
                s += l * l;
            }
            return Math.sqrt(s / 4);
        }
    }

    private final Sweep sweep;
    private final List<SettingResult> results = new ArrayList<>();

    /**
     * Reads and scores every setting of a finished sweep with untrained twins.
     *
     * @throws IllegalArgumentException naming a missing run folder, or a design without twins
     */
    public ConfirmatoryAnalysis(Sweep sweep) {
        this.sweep = sweep;
        SweepDesign d = sweep.design();
        if (!d.untrainedTwins()) {
            throw new IllegalArgumentException(d.name() + ": the confirmatory analysis needs untrained twins"
                    + " (\"untrainedTwins\": true)");
        }
        for (SweepDesign.Setting s : d.settings()) {
            for (SweepDesign.Setting t : d.tests()) {
                results.add(score(s, t));
            }
        }
    }

    /** @return the sweep */
    public Sweep sweep() {
        return sweep;
    }

    /** @return every setting's result, in design order */
    public List<SettingResult> results() {
        return List.copyOf(results);
    }

    /**
     * The pre-registered ranking for a group: the settings allowed (thesis settings only, unless
     * {@code beyondAllowed}) first, ordered by configurations passing C1 (more first), exploration
     * tier (higher first), collision rate (lower first), the thesis's order pairs (more first),
     * RMS (lower first) and design order; then the others in the same order.
     */
    public List<SettingResult> ranked(Group g, boolean beyondAllowed) {
        Comparator<SettingResult> rule = Comparator.comparing((SettingResult r) -> !beyondAllowed && !r.beyond().isEmpty())
                .thenComparing(Comparator.comparingInt((SettingResult r) -> r.c1Count(g)).reversed())
                .thenComparing(Comparator.comparingInt((SettingResult r) -> r.explorationTier(g)).reversed())
                .thenComparingDouble(r -> r.collisionRate(g))
                .thenComparing(Comparator.comparingInt(SettingResult::orderPairs).reversed())
                .thenComparingDouble(r -> Double.isNaN(r.rms()) ? Double.MAX_VALUE : r.rms());
        List<SettingResult> out = new ArrayList<>(results);
        out.sort(rule); // stable: design order breaks the last ties
        return out;
    }

    /**
     * @return the first allowed setting of {@link #ranked}
     * @throws IllegalStateException when no setting is allowed
     */
    public SettingResult pick(Group g, boolean beyondAllowed) {
        SettingResult first = ranked(g, beyondAllowed).get(0);
        if (!beyondAllowed && !first.beyond().isEmpty()) {
            throw new IllegalStateException("no setting of " + sweep.design().name() + " is free of beyond-thesis factors");
        }
        return first;
    }

    /**
     * @return the fields of {@code p} beyond the thesis: a γ other than 0.9, a novelty term,
     *         absolute salience levels, a top-down map, the learner's factors of
     *         {@link #learnerBeyondThesis}
     */
    public static List<String> beyondThesis(ExperimentConfig p) {
        List<String> out = new ArrayList<>();
        if (p.learner().gamma() != THESIS_GAMMA) {
            out.add("gamma " + p.learner().gamma());
        }
        if (p.rewards().novelty() != 0) {
            out.add("rewardNovelty " + p.rewards().novelty());
        }
        if (p.learner().salienceScaling() != StateDiscretiser.SalienceScaling.MIN_MAX) {
            out.add("salienceScaling " + p.learner().salienceScaling());
        }
        if (ConfigField.TOP_DOWN_WEIGHT.get(p) != 0) {
            out.add("topDownWeight " + ConfigField.TOP_DOWN_WEIGHT.get(p));
        }
        out.addAll(learnerBeyondThesis(p));
        return out;
    }

    /**
     * @return the learner's factors beyond the thesis that {@code p} sets: a progress reward, an
     *         initial Q value other than 0, an exploration bonus, double Q-learning
     */
    public static List<String> learnerBeyondThesis(ExperimentConfig p) {
        List<String> out = new ArrayList<>();
        if (p.rewards().progress() != 0) {
            out.add("rewardProgress " + p.rewards().progress());
        }
        if (p.learner().standard().initialValue() != 0) {
            out.add("qInit " + p.learner().standard().initialValue());
        }
        if (p.learner().standard().explorationBonus() != 0) {
            out.add("explorationBonus " + p.learner().standard().explorationBonus());
        }
        if (p.learner().standard().doubleQ()) {
            out.add("doubleQ true");
        }
        return out;
    }

    private static Configuration[] thesisRow() {
        return new Configuration[] {new Configuration(Experiment.EXP02, StateMode.SALIENCE),
            new Configuration(Experiment.EXP02, StateMode.SONAR),
            new Configuration(Experiment.EXP02, StateMode.SALIENCE_SONAR),
            new Configuration(Experiment.EXP01, StateMode.SONAR)};
    }

    private SettingResult score(SweepDesign.Setting s, SweepDesign.Setting t) {
        String id = SweepDesign.id(s, t);
        Map<Configuration, Cell> cells = new LinkedHashMap<>();
        for (Configuration c : sweep.design().configurations()) {
            Runs a = runs(c, id, false);
            Runs b = runs(c, id, true);
            double twinArea = Statistics.mean(b.area());
            cells.put(c, new Cell(c, a, b, Statistics.mannWhitneyGreater(a.survival(), b.survival()),
                    Statistics.mannWhitneyGreater(a.area(), b.area()),
                    twinArea > 0 ? Statistics.mean(a.area()) / twinArea : Double.NaN));
        }
        ExperimentConfig p = sweep.design().params(s, t);
        return new SettingResult(id, s, t, p, cells, beyondThesis(p));
    }

    /** Reads the test runs of one configuration of a setting over the design's seeds. */
    Runs runs(Configuration c, String id, boolean twin) {
        List<double[]> rows = new ArrayList<>();
        Map<String, List<Double>> seedMeans = new LinkedHashMap<>();
        List<Action> actions = c.experiment().actions().asList();
        int forward = actions.indexOf(Action.MOVE_FORWARD);
        List<Action> counted = ThesisMeasure.of(c).map(ThesisMeasure::actions).orElse(List.of());
        for (long seed : sweep.design().seeds()) {
            Path dir = twin ? sweep.untrainedDir(id, c, seed) : sweep.runDir(id, c, seed);
            if (!ResultsStore.isComplete(dir)) {
                throw new IllegalArgumentException(dir + ": no complete run there; finish the sweep first");
            }
            List<double[]> mine = new ArrayList<>();
            for (EpisodeMetrics m : MetricsCsv.read(dir.resolve(ResultsStore.TEST)).rows()) {
                int total = 0;
                for (int n : m.actionCounts()) {
                    total += n;
                }
                int k = 0;
                for (Action a : counted) {
                    k += m.actionCounts()[actions.indexOf(a)];
                }
                mine.add(new double[] {m.steps(), total == 0 || forward < 0 ? 0 : (double) m.actionCounts()[forward] / total,
                    m.areaCells(), m.distance(), m.collided() ? 1 : 0, m.totalReward(), k});
            }
            rows.addAll(mine);
            for (int f = 0; f < FIELDS.length; f++) {
                double s = 0;
                for (double[] r : mine) {
                    s += r[f];
                }
                seedMeans.computeIfAbsent(FIELDS[f], x -> new ArrayList<>()).add(mine.isEmpty() ? Double.NaN : s / mine.size());
            }
        }
        double[][] cols = new double[FIELDS.length][rows.size()];
        for (int i = 0; i < rows.size(); i++) {
            for (int f = 0; f < FIELDS.length; f++) {
                cols[f][i] = rows.get(i)[f];
            }
        }
        Map<String, double[]> perSeed = new LinkedHashMap<>();
        seedMeans.forEach((k, v) -> perSeed.put(k, v.stream().mapToDouble(Double::doubleValue).toArray()));
        return new Runs(cols[0], cols[1], cols[2], cols[3], cols[4], cols[5], cols[6], perSeed);
    }

    /** The scores, in the order of {@link Runs}' components. */
    public static final String[] FIELDS = {"survival", "forwardShare", "area", "distance", "collided", "reward",
        "thesisCount"};
}

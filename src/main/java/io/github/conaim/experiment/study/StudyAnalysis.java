package io.github.conaim.experiment.study;

import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.results.ResultsStore;
import io.github.conaim.experiment.run.EpisodeMetrics;
import io.github.conaim.experiment.run.MetricsCsv;
import io.github.conaim.experiment.stats.Statistics;
import io.github.conaim.experiment.thesis.ThesisMeasure;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.StateMode;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The analysis of the learning study (docs/study-protocol.md) over a finished {@link Sweep}: the
 * scores of every run, the claims C1–C5 and the RMS log-ratio of every setting, the analytic task
 * check, and the pre-registered rule that ranks the settings and picks the calibrated profile.
 */
public final class StudyAnalysis {

    /** Significance level of the claims' one-sided rank tests. */
    public static final double ALPHA = 0.05;

    /** The study's four configurations. */
    public static final Configuration EXP01 = new Configuration(Experiment.EXP01, StateMode.SONAR);
    /** EXP02 over the salience map. */
    public static final Configuration SALIENCE = new Configuration(Experiment.EXP02, StateMode.SALIENCE);
    /** EXP02 over the sonars. */
    public static final Configuration SONAR = new Configuration(Experiment.EXP02, StateMode.SONAR);
    /** EXP02 over both. */
    public static final Configuration BOTH = new Configuration(Experiment.EXP02, StateMode.SALIENCE_SONAR);

    /** Scores of the test runs of one configuration in one setting, pooled over seeds. */
    public record Scores(Configuration configuration, double[] reward, double[] survival, double[] collided,
            double[] forwardShare, double[] thesisCount, double[] area, double[] seedMeanReward,
            double[] seedMeanSurvival, double[] trainGain) {

        /** @return the mean of the thesis's count (rotations, or EXP01's turns) */
        public double meanThesisCount() {
            return Statistics.mean(thesisCount);
        }
    }

    /**
     * One setting (a training setting with a test variant) and what it scored.
     *
     * @param id        e.g. {@code t07-p2}
     * @param training  the training setting
     * @param test      the test variant
     * @param trained   scores by configuration
     * @param untrained the untrained twins' scores by configuration
     * @param claims    C1..C4 held, by name
     * @param c5        pairs of the thesis's EXP02 row in order, 0..6
     * @param rms       RMS of ln((ours + 1)/(thesis + 1)) over the EXP02 row's 4 cells
     * @param taskCheck whether the analytic check finds avoiding optimal for both action sets
     * @param beyond    whether a beyond-thesis level is used (absolute salience levels, or a learner's
     *                  factor of {@link ConfirmatoryAnalysis#learnerBeyondThesis})
     * @param medianSurvival the median test survival over every test run of the four configurations
     */
    public record SettingResult(String id, SweepDesign.Setting training, SweepDesign.Setting test,
            Map<Configuration, Scores> trained, Map<Configuration, Scores> untrained, Map<String, Boolean> claims,
            int c5, double rms, boolean taskCheck, boolean beyond, double medianSurvival) {

        /** @return how many of C1..C4 hold */
        public int claimsHeld() {
            return (int) claims.values().stream().filter(b -> b).count();
        }
    }

    private final Sweep sweep;
    private final List<SettingResult> results = new ArrayList<>();

    /**
     * Reads and scores every setting of a finished sweep.
     *
     * @throws IllegalArgumentException naming a missing or bad run folder
     */
    public StudyAnalysis(Sweep sweep) {
        this.sweep = sweep;
        SweepDesign d = sweep.design();
        for (SweepDesign.Setting s : d.settings()) {
            for (SweepDesign.Setting t : d.tests()) {
                results.add(score(s, t));
            }
        }
    }

    /** @return every setting's result, in design order (training setting, then test variant) */
    public List<SettingResult> results() {
        return List.copyOf(results);
    }

    /** @return the sweep */
    public Sweep sweep() {
        return sweep;
    }

    /**
     * The pre-registered ranking: candidates (no beyond-thesis level, the task check passing)
     * first, ordered by claims C1–C4 held, C5 pairs, RMS, median survival, design order.
     *
     * @return every setting, candidates first in rank order, then the others in the same order
     */
    public List<SettingResult> ranked() {
        Comparator<SettingResult> byRule = Comparator.comparing((SettingResult r) -> !(r.taskCheck() && !r.beyond()))
                .thenComparing(Comparator.comparingInt(SettingResult::claimsHeld).reversed())
                .thenComparing(Comparator.comparingInt(SettingResult::c5).reversed())
                .thenComparingDouble(SettingResult::rms)
                .thenComparing(Comparator.comparingDouble(SettingResult::medianSurvival).reversed());
        List<SettingResult> out = new ArrayList<>(results);
        out.sort(byRule); // stable: equal settings stay in design order, the rule's last key
        return out;
    }

    /** @return the first candidate of {@link #ranked()}: the calibrated profile's setting */
    public SettingResult pick() {
        SettingResult first = ranked().get(0);
        if (!first.taskCheck() || first.beyond()) {
            throw new IllegalStateException("no setting is a candidate: every one fails the task check or uses a"
                    + " level beyond the thesis");
        }
        return first;
    }

    private SettingResult score(SweepDesign.Setting s, SweepDesign.Setting t) {
        String id = SweepDesign.id(s, t);
        Map<Configuration, Scores> trained = new LinkedHashMap<>();
        Map<Configuration, Scores> untrained = new LinkedHashMap<>();
        for (Configuration c : sweep.design().configurations()) {
            trained.put(c, scores(c, id, false));
            if (sweep.design().untrainedTwins()) {
                untrained.put(c, scores(c, id, true));
            }
        }
        Map<String, Boolean> claims = new LinkedHashMap<>();
        claims.put("C1", c1(trained, untrained));
        claims.put("C2", c2(trained));
        claims.put("C3", c3(trained));
        claims.put("C4", c4(trained, untrained));
        ExperimentConfig p = sweep.design().params(s, t);
        boolean task = TaskValue.of(p.effectiveFor(EXP01), ActionSet.NON_ATTENTIVE).taskIsOptimal()
                && TaskValue.of(p.effectiveFor(SALIENCE), ActionSet.GO_TO_SALIENCE).taskIsOptimal();
        boolean beyond = p.learner().salienceScaling() != io.github.conaim.learning.StateDiscretiser.SalienceScaling.MIN_MAX
                || !ConfirmatoryAnalysis.learnerBeyondThesis(p).isEmpty();
        List<Double> all = new ArrayList<>();
        for (Scores sc : trained.values()) {
            for (double v : sc.survival()) {
                all.add(v);
            }
        }
        double median = Statistics.median(all.stream().mapToDouble(Double::doubleValue).toArray());
        return new SettingResult(id, s, t, trained, untrained, claims, c5(trained), rms(trained), task, beyond, median);
    }

    private Scores scores(Configuration c, String id, boolean twin) {
        List<Double> reward = new ArrayList<>();
        List<Double> survival = new ArrayList<>();
        List<Double> collided = new ArrayList<>();
        List<Double> forward = new ArrayList<>();
        List<Double> count = new ArrayList<>();
        List<Double> area = new ArrayList<>();
        List<Double> seedReward = new ArrayList<>();
        List<Double> seedSurvival = new ArrayList<>();
        List<Double> gain = new ArrayList<>();
        ThesisMeasure measure = ThesisMeasure.of(c).orElseThrow();
        List<Action> actions = c.experiment().actions().asList();
        for (long seed : sweep.design().seeds()) {
            Path dir = twin ? sweep.untrainedDir(id, c, seed) : sweep.runDir(id, c, seed);
            if (!ResultsStore.isComplete(dir)) {
                throw new IllegalArgumentException(dir + ": no complete run there; finish the sweep first");
            }
            MetricsCsv.Table test = MetricsCsv.read(dir.resolve(ResultsStore.TEST));
            double sr = 0;
            double ss = 0;
            for (EpisodeMetrics m : test.rows()) {
                reward.add(m.totalReward());
                survival.add((double) m.steps());
                collided.add(m.collided() ? 1.0 : 0.0);
                int total = 0;
                int k = 0;
                for (int n : m.actionCounts()) {
                    total += n;
                }
                forward.add(total == 0 ? 0.0 : (double) m.actionCounts()[actions.indexOf(Action.MOVE_FORWARD)] / total);
                for (Action a : measure.actions()) {
                    k += m.actionCounts()[actions.indexOf(a)];
                }
                count.add((double) k);
                area.add((double) m.areaCells());
                sr += m.totalReward();
                ss += m.steps();
            }
            seedReward.add(sr / test.rows().size());
            seedSurvival.add(ss / test.rows().size());
            if (!twin && Files.exists(dir.resolve(ResultsStore.TRAIN))) {
                List<EpisodeMetrics> tr = MetricsCsv.read(dir.resolve(ResultsStore.TRAIN)).rows();
                int w = Math.min(100, tr.size() / 2);
                if (w > 0) {
                    double first = 0;
                    double last = 0;
                    for (int i = 0; i < w; i++) {
                        first += tr.get(i).totalReward();
                        last += tr.get(tr.size() - 1 - i).totalReward();
                    }
                    gain.add((last - first) / w);
                }
            }
        }
        return new Scores(c, arr(reward), arr(survival), arr(collided), arr(forward), arr(count), arr(area),
                arr(seedReward), arr(seedSurvival), arr(gain));
    }

    private static double[] arr(List<Double> v) {
        return v.stream().mapToDouble(Double::doubleValue).toArray();
    }

    private static boolean greater(double[] a, double[] b) {
        return Statistics.mannWhitneyGreater(a, b) < ALPHA;
    }

    /** C1: every configuration's trained runs outlive and outscore their untrained twins. */
    static boolean c1(Map<Configuration, Scores> trained, Map<Configuration, Scores> untrained) {
        if (untrained.isEmpty()) {
            return false;
        }
        for (Configuration c : trained.keySet()) {
            Scores a = trained.get(c);
            Scores b = untrained.get(c);
            if (!greater(a.survival(), b.survival()) || !greater(a.reward(), b.reward())) {
                return false;
            }
        }
        return true;
    }

    /** C2: the salience mode rotates more than the other modes and than the non-attentive agent turns. */
    static boolean c2(Map<Configuration, Scores> t) {
        double[] sal = t.get(SALIENCE).thesisCount();
        return greater(sal, t.get(SONAR).thesisCount()) && greater(sal, t.get(BOTH).thesisCount())
                && greater(sal, t.get(EXP01).thesisCount());
    }

    /** C3: salience-space test reward is at least 80% of sonar-space test reward. */
    static boolean c3(Map<Configuration, Scores> t) {
        return Statistics.mean(t.get(SALIENCE).reward()) >= 0.8 * Statistics.mean(t.get(SONAR).reward());
    }

    /** C4: the non-attentive agent explores. */
    static boolean c4(Map<Configuration, Scores> t, Map<Configuration, Scores> u) {
        Scores e = t.get(EXP01);
        return Statistics.mean(e.forwardShare()) > 0.5 && Statistics.median(e.survival()) >= 1000
                && !u.isEmpty() && greater(e.area(), u.get(EXP01).area());
    }

    /** C5: how many of the 6 pairs of Salience > Sonar > Salience+Sonar > non-attentive are in order. */
    static int c5(Map<Configuration, Scores> t) {
        double[] v = {t.get(SALIENCE).meanThesisCount(), t.get(SONAR).meanThesisCount(), t.get(BOTH).meanThesisCount(),
            t.get(EXP01).meanThesisCount()};
        int n = 0;
        for (int i = 0; i < 4; i++) {
            for (int j = i + 1; j < 4; j++) {
                if (v[i] > v[j]) {
                    n++;
                }
            }
        }
        return n;
    }

    /** RMS of ln((ours + 1)/(thesis + 1)) over the EXP02 row. */
    static double rms(Map<Configuration, Scores> t) {
        double s = 0;
        Configuration[] cs = {SALIENCE, SONAR, BOTH, EXP01};
        for (Configuration c : cs) {
            double thesis = ThesisMeasure.of(c).orElseThrow().thesisValue();
            double l = Math.log((t.get(c).meanThesisCount() + 1) / (thesis + 1));
            s += l * l;
        }
        return Math.sqrt(s / cs.length);
    }
}

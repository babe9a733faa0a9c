package io.github.conaim.experiment.study;

import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.ConfigField;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.results.ResultsStore;
import io.github.conaim.experiment.run.EpisodeMetrics;
import io.github.conaim.experiment.run.MetricsCsv;
import io.github.conaim.sim.scene.Scene;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.function.Predicate;

/**
 * The task analysis of a finished {@link Sweep} with untrained twins: every (setting, test
 * variant, configuration) cell scored per seed by the {@link TaskScore} against its twin and the
 * reflex explorer, and the pre-registered rule that picks the best cell of a {@link Group}
 * (docs/studies/4-task/protocol.md):
 * <ol>
 *   <li>only greedy test variants (test ε = 0) are candidates; others are reported, never picked;</li>
 *   <li>higher median task score over seeds first;</li>
 *   <li>then the larger share of seeds scoring ≥ {@link TaskScore#GOOD};</li>
 *   <li>then the lower collision rate;</li>
 *   <li>then the higher pooled forward share;</li>
 *   <li>then design order (settings, then configurations).</li>
 * </ol>
 */
public final class TaskAnalysis {

    /** A set of configurations a pick is made for. */
    public enum Group {
        /** Attentive configurations in the static scene (EXP02, EXP03 and their like). */
        ATTENTIVE_STATIC(c -> c.experiment().attentive() && c.experiment().scene().equals("static")),
        /** Non-attentive configurations in the static scene (EXP01 and its like). */
        NON_ATTENTIVE_STATIC(c -> !c.experiment().attentive() && c.experiment().scene().equals("static")),
        /** Attentive configurations in the dynamic scene (EXP05, EXP06). */
        ATTENTIVE_DYNAMIC(c -> c.experiment().attentive() && c.experiment().scene().equals("dynamic")),
        /** Non-attentive configurations in the dynamic scene (EXP04). */
        NON_ATTENTIVE_DYNAMIC(c -> !c.experiment().attentive() && c.experiment().scene().equals("dynamic"));

        private final Predicate<Configuration> member;

        Group(Predicate<Configuration> member) {
            this.member = member;
        }

        /** @return whether the configuration belongs to the group */
        public boolean contains(Configuration c) {
            return member.test(c);
        }
    }

    /**
     * One configuration under one setting and test variant, scored per seed.
     *
     * @param id            the setting's id, e.g. {@code t03-p0}
     * @param training      the training setting
     * @param test          the test variant
     * @param configuration the configuration
     * @param params        the parameters
     * @param summary       the task scores over the design's seeds
     * @param order         its place in design order
     */
    public record Cell(String id, SweepDesign.Setting training, SweepDesign.Setting test, Configuration configuration,
            ExperimentConfig params, TaskScore.Summary summary, int order) {

        /** @return whether the cell may be picked: a greedy test */
        public boolean candidate() {
            return ConfigField.TEST_EPSILON.get(params) == 0.0;
        }
    }

    /** The rule of the class comment. */
    public static final Comparator<Cell> RULE = Comparator
            .comparingDouble((Cell c) -> -orMin(c.summary().median()))
            .thenComparingDouble(c -> -c.summary().shareAtLeast(TaskScore.GOOD))
            .thenComparingDouble(c -> c.summary().collisionRate())
            .thenComparingDouble(c -> -c.summary().forwardShare())
            .thenComparingInt(Cell::order);

    private final Sweep sweep;
    private final List<Cell> cells = new ArrayList<>();

    /**
     * Reads and scores every cell of a finished sweep.
     *
     * @param sweep      the sweep
     * @param references where the references come from (the reflex explorer's runs are made here)
     * @throws IllegalArgumentException for a design without twins, or a missing run or twin
     */
    public TaskAnalysis(Sweep sweep, TaskReferences references) {
        this.sweep = sweep;
        SweepDesign d = sweep.design();
        if (!d.untrainedTwins()) {
            throw new IllegalArgumentException(d.name() + ": the task analysis needs untrained twins"
                    + " (\"untrainedTwins\": true)");
        }
        Map<String, Scene> scenes = new HashMap<>();
        int order = 0;
        for (SweepDesign.Setting s : d.settings()) {
            for (SweepDesign.Setting t : d.tests()) {
                String id = SweepDesign.id(s, t);
                ExperimentConfig p = d.params(s, t);
                for (Configuration c : d.configurations()) {
                    Scene scene = scenes.computeIfAbsent(c.experiment().scene(), k -> c.experiment().loadScene());
                    List<TaskScore> seeds = new ArrayList<>();
                    for (long seed : d.seeds()) {
                        List<EpisodeMetrics> mine = read(sweep.runDir(id, c, seed));
                        List<EpisodeMetrics> twin = read(sweep.untrainedDir(id, c, seed));
                        seeds.add(TaskScore.of(seed, mine, c.experiment().actions(), twin,
                                references.reflex(p, scene, seed)));
                    }
                    cells.add(new Cell(id, s, t, c, p, new TaskScore.Summary(seeds), order++));
                }
            }
        }
    }

    private static List<EpisodeMetrics> read(Path dir) {
        if (!ResultsStore.isComplete(dir)) {
            throw new IllegalArgumentException(dir + ": no complete run there; finish the sweep first");
        }
        return MetricsCsv.read(dir.resolve(ResultsStore.TEST)).rows();
    }

    /** @return the sweep */
    public Sweep sweep() {
        return sweep;
    }

    /** @return every cell, in design order */
    public List<Cell> cells() {
        return List.copyOf(cells);
    }

    /** @return the group's cells ranked by {@link #RULE}, candidates first */
    public List<Cell> ranked(Group g) {
        List<Cell> out = new ArrayList<>(cells.stream().filter(c -> g.contains(c.configuration())).toList());
        out.sort(Comparator.comparing((Cell c) -> !c.candidate()).thenComparing(RULE));
        return out;
    }

    /** @return the group's pick, empty when the design has no candidate of the group */
    public Optional<Cell> pick(Group g) {
        return ranked(g).stream().filter(Cell::candidate).findFirst();
    }

    /** @return the picks of every group that has a candidate, by group */
    public Map<Group, Cell> picks() {
        Map<Group, Cell> out = new LinkedHashMap<>();
        for (Group g : Group.values()) {
            pick(g).ifPresent(c -> out.put(g, c));
        }
        return out;
    }

    private static double orMin(double v) {
        return Double.isNaN(v) ? -Double.MAX_VALUE : v;
    }
}

package io.github.conaim.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.run.EpisodeMetrics;
import io.github.conaim.experiment.run.ExperimentRun;
import io.github.conaim.experiment.run.GreedyTestRuns;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.StateMode;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneLoader;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.ToDoubleFunction;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The spec profile at reduced scale: 60 training episodes of EXP01 (sonar) and EXP02 (salience)
 * in the static scene, seeds 1..5 (the default seed count), every other parameter at its SPEC
 * default (3 greedy test runs of at most 3000 actions). The trained agent is compared with the
 * untrained one, the same agent with a fresh table (every choice a tie broken at random), tested
 * from the same start poses. Means are over the 15 test runs of the five seeds.
 *
 * <p>Two further claims (the salience agent outlives an untrained one; it rotates more than the
 * non-attentive agent turns) do not hold with this profile, at this scale or at 1000 episodes; the
 * learning study (docs/sensitivity.md) finds C1 and C2 in none of its settings.
 */
class SpecProfileReducedScaleTest {

    static final int EPISODES = 60;
    static final long[] SEEDS = {1, 2, 3, 4, 5};
    static final Configuration EXP01 = new Configuration(Experiment.EXP01, StateMode.SONAR);
    static final Configuration EXP02 = new Configuration(Experiment.EXP02, StateMode.SALIENCE);

    /** The runs of one configuration and seed. */
    record Runs(ExperimentRun.Output trained, List<EpisodeMetrics> replayed, List<EpisodeMetrics> untrained) {
    }

    static final Map<String, Runs> RUNS = new LinkedHashMap<>();
    static Path tmp;

    @BeforeAll
    static void run() throws IOException {
        tmp = Files.createTempDirectory("conaim-reduced");
        Scene scene = new SceneLoader().loadStandard("static");
        ExperimentConfig p = ExperimentConfig.builder().episodes(EPISODES).build();
        for (Configuration c : List.of(EXP01, EXP02)) {
            for (long seed : SEEDS) {
                Path cp = tmp.resolve(c.slug() + "-" + seed);
                ExperimentRun.Output o = new ExperimentRun(c, p, scene, seed, cp).run();
                RUNS.put(c.slug() + "/" + seed, new Runs(o, GreedyTestRuns.run(c, p, scene, seed, cp),
                        GreedyTestRuns.run(c, p, scene, seed, null)));
            }
        }
    }

    @AfterAll
    static void clean() throws IOException {
        try (var files = Files.walk(tmp)) {
            for (Path f : files.sorted(java.util.Comparator.reverseOrder()).toList()) {
                Files.deleteIfExists(f);
            }
        }
    }

    private static List<EpisodeMetrics> trained(Configuration c) {
        List<EpisodeMetrics> rows = new ArrayList<>();
        for (long s : SEEDS) {
            rows.addAll(RUNS.get(c.slug() + "/" + s).trained().test());
        }
        return rows;
    }

    private static List<EpisodeMetrics> untrained(Configuration c) {
        List<EpisodeMetrics> rows = new ArrayList<>();
        for (long s : SEEDS) {
            rows.addAll(RUNS.get(c.slug() + "/" + s).untrained());
        }
        return rows;
    }

    private static double mean(List<EpisodeMetrics> rows, ToDoubleFunction<EpisodeMetrics> f) {
        return rows.stream().mapToDouble(f).average().orElseThrow();
    }

    private static double count(List<EpisodeMetrics> rows, Configuration c, Action... actions) {
        double s = 0;
        for (Action a : actions) {
            int i = c.experiment().actions().indexOf(a);
            s += mean(rows, m -> m.actionCount(i));
        }
        return s;
    }

    private static String summary(String what, List<EpisodeMetrics> t, List<EpisodeMetrics> u) {
        return String.format("%s: trained steps %.1f reward %.1f, untrained steps %.1f reward %.1f", what,
                mean(t, EpisodeMetrics::steps), mean(t, EpisodeMetrics::totalReward), mean(u, EpisodeMetrics::steps),
                mean(u, EpisodeMetrics::totalReward));
    }

    @Test
    void theBaselineIsMeasuredExactlyAsTheRunnerTests() {
        // on the final checkpoint's table the tester gives the runner's own test rows, bit for bit
        for (Map.Entry<String, Runs> e : RUNS.entrySet()) {
            assertEquals(e.getValue().trained().test(), e.getValue().replayed(), e.getKey());
            assertEquals(3, e.getValue().untrained().size());
        }
    }

    @Test
    void learningOverTheSonarsSurvivesLongerAndEarnsMoreThanAnUntrainedAgent() {
        List<EpisodeMetrics> t = trained(EXP01);
        List<EpisodeMetrics> u = untrained(EXP01);
        String s = summary("EXP01-sonar", t, u);
        assertTrue(mean(t, EpisodeMetrics::steps) > mean(u, EpisodeMetrics::steps), s);
        assertTrue(mean(t, EpisodeMetrics::totalReward) > mean(u, EpisodeMetrics::totalReward), s);
    }

    @Test
    void learningOverSalienceFavoursTheMostRewardedAction() {
        // eq. 7.3: forward earns 1, a rotation 0.5, nothing 0. An untrained agent picks each of the
        // 3 actions a third of the time; one that learned anything picks forward more, and earns
        // more per action.
        List<EpisodeMetrics> t = trained(EXP02);
        List<EpisodeMetrics> u = untrained(EXP02);
        double tForward = count(t, EXP02, Action.MOVE_FORWARD) / mean(t, EpisodeMetrics::steps);
        double uForward = count(u, EXP02, Action.MOVE_FORWARD) / mean(u, EpisodeMetrics::steps);
        double tRate = mean(t, EpisodeMetrics::totalReward) / mean(t, EpisodeMetrics::steps);
        double uRate = mean(u, EpisodeMetrics::totalReward) / mean(u, EpisodeMetrics::steps);
        String s = String.format("forward share %.3f vs %.3f untrained; reward per action %.3f vs %.3f",
                tForward, uForward, tRate, uRate);
        assertTrue(tForward > uForward, s);
        assertTrue(tRate > uRate, s);
    }
}

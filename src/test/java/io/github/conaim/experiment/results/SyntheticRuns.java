package io.github.conaim.experiment.results;


import io.github.conaim.experiment.run.AttentionSample;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.run.EpisodeMetrics;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.results.RunResult;
import io.github.conaim.experiment.run.TimedPose;
import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;

/** Builds runs from given numbers, as the runner would, without simulating anything. */
public final class SyntheticRuns {

    private SyntheticRuns() {
    }

    /**
     * A run whose test run k has exactly {@code testCounts[k]} of each action; training is a noisy
     * rising curve drawn from the seed.
     */
    public static RunResult run(Configuration c, long seed, int episodes, int[][] testCounts) {
        return run(c, seed, episodes, testCounts, 40);
    }

    public static RunResult run(Configuration c, long seed, int episodes, int[][] testCounts, int attentionSamples) {
        ExperimentConfig config = ExperimentConfig.builder().episodes(episodes).testRuns(testCounts.length).windowSize(10)
                .build();
        SplittableRandom rng = new SplittableRandom(seed);
        int actions = c.experiment().actions().size();
        List<EpisodeMetrics> train = new ArrayList<>();
        double slope = 2 + Configuration.all().indexOf(c) % 4;
        for (int e = 0; e < episodes; e++) {
            int steps = 20 + (int) (e * slope + rng.nextInt(15));
            int[] counts = new int[actions];
            for (int s = 0; s < steps; s++) {
                counts[s % 3 == 0 ? rng.nextInt(actions) : 0]++;
            }
            double reward = counts[0] + 0.5 * (steps - counts[0] - counts[actions - 1]);
            train.add(new EpisodeMetrics(EpisodeMetrics.TRAIN, e, reward, steps, rng.nextInt(4) != 0,
                    steps * 0.04 + rng.nextDouble(), 1 + steps / 5, 1 + steps / 3, counts));
        }
        List<EpisodeMetrics> test = new ArrayList<>();
        List<List<TimedPose>> trajectories = new ArrayList<>();
        for (int k = 0; k < testCounts.length; k++) {
            int steps = 0;
            for (int n : testCounts[k]) {
                steps += n;
            }
            test.add(new EpisodeMetrics(EpisodeMetrics.TEST, k, steps * 0.7, steps, k == 1, steps * 0.03, 30 + k,
                    12 + k, testCounts[k]));
            List<TimedPose> poses = new ArrayList<>();
            for (int i = 0; i <= 60; i++) {
                double a = i / 60.0 * Math.PI * (1.5 + k * 0.3);
                poses.add(TimedPose.of(i * 100L, 2.5 + (1.2 + 0.4 * k) * Math.cos(a),
                        2.0 + (0.8 + 0.3 * k) * Math.sin(a) + 0.1 * rng.nextDouble(), a + Math.PI / 2));
            }
            trajectories.add(poses);
        }
        List<AttentionSample> attention = new ArrayList<>();
        if (c.experiment().attentive()) {
            for (int i = 0; i < attentionSamples; i++) {
                double[] s = new double[AttentionSample.SIZE];
                double centre = 3.5 + 3 * Math.sin(i / 25.0);
                int best = 0;
                for (int j = 0; j < s.length; j++) {
                    s[j] = Math.max(0, 1 - Math.abs(j - centre) / 2) * (0.5 + 0.5 * rng.nextDouble());
                    if (s[j] > s[best]) {
                        best = j;
                    }
                }
                attention.add(new AttentionSample(i * 100L, s, i % 17 < 3 ? AttentionSample.NO_WINNER : best));
            }
        }
        return new RunResult(c, seed, config, RunResult.actionNames(c.experiment().actions()), train, test,
                trajectories, attention, 12.5 + seed, 1000L * episodes + 7);
    }
}

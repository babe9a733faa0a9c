package io.github.conaim.experiment.run;

import io.github.conaim.agent.Episode;
import io.github.conaim.agent.EpisodicAgent;
import io.github.conaim.agent.LearningAgent;
import io.github.conaim.core.SimulatedClock;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.Seeds;
import io.github.conaim.learning.LearnerCodelet;
import io.github.conaim.robot.Pose;
import io.github.conaim.robot.PoseSensor;
import io.github.conaim.robot.SimulatedBody;
import io.github.conaim.sensory.TimedMap;
import io.github.conaim.sim.SimOutsideCommunication;
import io.github.conaim.sim.scene.Scene;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.function.Function;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * One run of one configuration with one seed (SPEC §6): training episodes from random
 * collision-free start poses with a linearly decaying ε, then test runs with the parameters' test ε
 * (the probability of a random action; 0, greedy, by default) on a frozen or learning table. Both
 * are the spec's ({@link ExperimentConfig#agentSpec}: {@link io.github.conaim.agent.AgentSpec.Exploration});
 * the run tells the agent its number of training episodes
 * ({@link LearningAgent#exploreForTraining(int)}) and when testing begins
 * ({@link LearningAgent#exploreForTesting()}).
 * Deterministic: the same configuration, parameters, scene and seed give bit-identical metrics,
 * whether the run goes straight through or resumes from a checkpoint.
 */
public final class ExperimentRun {

    private static final Logger LOG = LoggerFactory.getLogger(ExperimentRun.class);

    private final Configuration configuration;
    private final ExperimentConfig params;
    private final Scene scene;
    private final long seed;
    private final Path checkpointDir;
    private RunProgress progress = RunProgress.NONE;
    private Function<? super Scene, ? extends SimulatedBody> bodies = SimOutsideCommunication::of;
    private Checkpoint.Identity identity;

    /**
     * @param configuration the experiment and state mode
     * @param params        the parameters
     * @param scene         the scene, usually {@code configuration.experiment().loadScene()}; its
     *                      world steps {@code params.protocol().cyclePeriodMs()} per cycle
     *                      (see {@link io.github.conaim.experiment.Protocol#runScene})
     * @param seed          the run's seed
     * @param checkpointDir where checkpoints go (and are resumed from); null for none
     */
    public ExperimentRun(Configuration configuration, ExperimentConfig params, Scene scene, long seed,
            Path checkpointDir) {
        this.configuration = configuration;
        this.params = Objects.requireNonNull(params, "params");
        io.github.conaim.experiment.QTableBudget.require(this.params, List.of(configuration), 1);
        this.scene = this.params.protocol().runScene(scene);
        this.seed = seed;
        this.checkpointDir = checkpointDir;
    }

    /**
     * Runs on another body than the dyn4j Pioneer of the scene (the default,
     * {@link SimOutsideCommunication#of}): any {@link SimulatedBody} with the capabilities the
     * configuration needs and a pose for the metrics.
     *
     * @param factory makes the body from the run's scene (its cycle period already the run's)
     * @return this run
     */
    public ExperimentRun withBody(Function<? super Scene, ? extends SimulatedBody> factory) {
        this.bodies = Objects.requireNonNull(factory, "factory");
        return this;
    }

    /**
     * @param progress told of each finished episode
     * @return this run
     */
    public ExperimentRun withProgress(RunProgress progress) {
        this.progress = progress;
        return this;
    }

    /** What a run produced. */
    public record Output(Configuration configuration, long seed, ExperimentConfig params, List<String> actionNames,
            List<EpisodeMetrics> train, List<EpisodeMetrics> test, List<List<TimedPose>> testTrajectories,
            List<AttentionSample> attentionTrace, long totalCycles, int resumedFromEpisode, long cyclesRun) {

        /** A run whose cycles all ran in this process. */
        public Output(Configuration configuration, long seed, ExperimentConfig params, List<String> actionNames,
                List<EpisodeMetrics> train, List<EpisodeMetrics> test, List<List<TimedPose>> testTrajectories,
                List<AttentionSample> attentionTrace, long totalCycles, int resumedFromEpisode) {
            this(configuration, seed, params, actionNames, train, test, testTrajectories, attentionTrace, totalCycles,
                    resumedFromEpisode, totalCycles);
        }
    }

    /**
     * Trains and tests, resuming from the checkpoint in the checkpoint folder when there is one.
     *
     * @throws IllegalArgumentException when the checkpoint was made with other parameters
     */
    public Output run() {
        SimulatedBody body = Objects.requireNonNull(bodies.apply(scene), "body");
        if (!(body instanceof PoseSensor)) {
            throw new IllegalArgumentException("the body " + body.getClass().getName() + " has no pose (PoseSensor),"
                    + " which the run's metrics need");
        }
        LearningAgent agent = LearningAgent.build(params.agentSpec(configuration), body, Seeds.derive(seed, "learner", 0));
        LearnerCodelet learner = agent.learner();
        SimulatedClock clock = (SimulatedClock) agent.mind().getClock();
        List<String> actionNames = new ArrayList<>();
        for (int a = 0; a < configuration.experiment().actions().size(); a++) {
            actionNames.add(configuration.experiment().actions().get(a).name());
        }
        List<EpisodeMetrics> train = new ArrayList<>();
        long[] cycles = {0};
        int first = 0;
        if (checkpointDir != null) {
            first = resume(agent, clock, train, cycles);
        }
        int resumedFrom = first;
        long cyclesBefore = cycles[0];

        learner.setLearning(true);
        agent.exploreForTraining(params.episodes());
        for (int k = first; k < params.episodes(); k++) {
            Pose start = body.resetRandom(Seeds.derive(seed, "train", k));
            train.add(episode(agent, body, EpisodeMetrics.TRAIN, k, start, params.protocol().maxActions(), cycles, null, null));
            progress.episodeDone(EpisodeMetrics.TRAIN, k + 1, params.episodes(), recentMean(train));
            if (checkpointDir != null && ((k + 1) % params.protocol().checkpointEvery() == 0 || k + 1 == params.episodes())) {
                checkpoint(agent, clock, k + 1, cycles[0], actionNames, train);
            }
        }

        learner.setLearning(params.protocol().testLearning());
        agent.exploreForTesting();
        List<EpisodeMetrics> test = new ArrayList<>();
        List<List<TimedPose>> trajectories = new ArrayList<>();
        List<AttentionSample> trace = new ArrayList<>();
        for (int k = 0; k < params.testRuns(); k++) {
            Pose start = body.resetRandom(Seeds.derive(seed, "test", k));
            List<TimedPose> path = new ArrayList<>();
            test.add(episode(agent, body, EpisodeMetrics.TEST, k, start, params.protocol().testMaxActions(), cycles, path,
                    k == 0 && agent.attention() != null ? trace : null));
            trajectories.add(path);
            progress.episodeDone(EpisodeMetrics.TEST, k + 1, params.testRuns(), recentMean(test));
        }
        return new Output(configuration, seed, params, List.copyOf(actionNames), List.copyOf(train),
                List.copyOf(test), trajectories, trace, cycles[0], resumedFrom, cycles[0] - cyclesBefore);
    }

    private static List<String> actionNames(Configuration configuration) {
        List<String> names = new ArrayList<>();
        for (int a = 0; a < configuration.experiment().actions().size(); a++) {
            names.add(configuration.experiment().actions().get(a).name());
        }
        return names;
    }

    private double recentMean(List<EpisodeMetrics> rows) {
        int from = Math.max(0, rows.size() - params.protocol().windowSize());
        double s = 0;
        for (int i = from; i < rows.size(); i++) {
            s += rows.get(i).totalReward();
        }
        return rows.isEmpty() ? 0 : s / (rows.size() - from);
    }

    /** One episode by the {@link Episode} protocol, with the metrics of this run. */
    private EpisodeMetrics episode(LearningAgent agent, SimulatedBody body, String phase, int k, Pose start,
            int maxActions, long[] cycles, List<TimedPose> path, List<AttentionSample> trace) {
        LearnerCodelet learner = agent.learner();
        EpisodeTracker tracker = new EpisodeTracker(false);
        tracker.pose(start);
        if (path != null) {
            path.add(new TimedPose(0, start));
        }
        Episode e = Episode.begin(agent, body, k, maxActions, new Episode.Observer() {
            private final long t0 = agent.mind().getClock().millis();

            @Override
            public void afterMind(EpisodicAgent a, int t) {
                tracker.state(learner.getLastState());
                if (trace != null) {
                    TimedMap s = agent.attention().salience();
                    trace.add(new AttentionSample(agent.mind().getClock().millis() - t0 - params.protocol().cyclePeriodMs(),
                            s == null ? new double[8] : s.toArray(), agent.attention().winner()));
                }
            }

            @Override
            public void afterBody(SimulatedBody b, int t) {
                Pose p = ((PoseSensor) b).getGroundTruth().getData();
                tracker.pose(p);
                if (path != null) {
                    path.add(new TimedPose((long) (t + 1) * params.protocol().cyclePeriodMs(), p));
                }
            }
        });
        while (e.cycle()) {
            // one action per cycle
        }
        Episode.Outcome o = e.outcome();
        cycles[0] += o.cycles();
        return new EpisodeMetrics(phase, k, o.reward(), o.steps(), o.collided(), tracker.distance(),
                tracker.areaCells(), tracker.visitedStates(), o.actionCounts());
    }

    private void checkpoint(LearningAgent agent, SimulatedClock clock, int next, long cycles, List<String> names,
            List<EpisodeMetrics> train) {
        try {
            Checkpoint.write(checkpointDir, next, agent.q().getRandomState(), clock.millis(), cycles,
                    params.toJson(), identity(), f -> agent.q().storeQ(f), MetricsCsv.format(names, train));
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write a checkpoint in " + checkpointDir + ": " + e.getMessage(), e);
        }
    }

    /** @return whose checkpoints this run writes and resumes: its seed, configuration and scene */
    private Checkpoint.Identity identity() {
        if (identity == null) {
            identity = Checkpoint.Identity.of(seed, configuration, scene);
        }
        return identity;
    }

    private int resume(LearningAgent agent, SimulatedClock clock, List<EpisodeMetrics> train, long[] cycles) {
        Checkpoint c = Checkpoint.read(checkpointDir, identity());
        if (c == null) {
            return 0;
        }
        Path marker = checkpointDir.resolve(Checkpoint.MARKER);
        List<String> diff = ExperimentConfig.parse(c.configJson(), marker + " (config)").trainingDifferences(params);
        if (!diff.isEmpty()) {
            throw new IllegalArgumentException(marker + ": the checkpoint was made with other parameters (checkpoint vs"
                    + " now: " + String.join("; ", diff) + "); resume with the same ones or use a fresh output folder");
        }
        try {
            agent.q().recoverQ(checkpointDir.resolve(c.qFile()));
        } catch (IOException e) {
            throw new IllegalArgumentException(checkpointDir + ": cannot resume: " + e.getMessage(), e);
        }
        agent.q().setRandomState(c.learnerState());
        clock.reset(c.clockMs());
        cycles[0] = c.totalCycles();
        Path metrics = checkpointDir.resolve(c.metricsFile());
        MetricsCsv.Table t = MetricsCsv.read(metrics); // episodes 0, 1, ... in order, finite numbers
        if (t.rows().size() != c.nextEpisode()) {
            throw new IllegalArgumentException(metrics + ": holds " + t.rows().size()
                    + " episodes, the checkpoint says " + c.nextEpisode());
        }
        if (!t.actionNames().equals(actionNames(configuration))) {
            throw new IllegalArgumentException(metrics + ": line 1: action columns " + t.actionNames() + ", expected "
                    + actionNames(configuration));
        }
        long steps = 0;
        for (EpisodeMetrics m : t.rows()) {
            if (!m.phase().equals(EpisodeMetrics.TRAIN)) {
                throw new IllegalArgumentException(metrics + ": episode " + m.episode() + ": column 'phase' is '"
                        + m.phase() + "', expected '" + EpisodeMetrics.TRAIN + "'");
            }
            steps += m.steps();
        }
        // every action is a cycle, and an episode may end with one more (the learner's final update)
        if (c.totalCycles() < steps || c.totalCycles() > steps + c.nextEpisode()) {
            throw new IllegalArgumentException(marker + ": field 'totalCycles' is " + c.totalCycles() + ", but the "
                    + steps + " steps of " + metrics.getFileName() + " make " + steps + " to " + (steps + c.nextEpisode()));
        }
        if (c.clockMs() != c.totalCycles() * params.protocol().cyclePeriodMs()) {
            throw new IllegalArgumentException(marker + ": field 'clockMs' is " + c.clockMs() + ", but "
                    + c.totalCycles() + " cycles of " + params.protocol().cyclePeriodMs() + " ms make " + c.totalCycles()
                    * params.protocol().cyclePeriodMs());
        }
        train.addAll(t.rows());
        LOG.info("{} seed {}: resuming at episode {}", configuration.slug(), seed, c.nextEpisode());
        return c.nextEpisode();
    }
}

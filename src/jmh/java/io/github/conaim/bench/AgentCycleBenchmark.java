package io.github.conaim.bench;

import io.github.conaim.agent.Episode;
import io.github.conaim.agent.EpisodicAgent;
import io.github.conaim.agent.LearningAgent;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.run.EpisodeMetrics;
import io.github.conaim.experiment.run.EpisodeTracker;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.Profile;
import io.github.conaim.experiment.Seeds;
import io.github.conaim.learning.LearnerCodelet;
import io.github.conaim.learning.LinearEpsilonSchedule;
import io.github.conaim.learning.StateMode;
import io.github.conaim.robot.Pose;
import io.github.conaim.robot.SimulatedBody;
import io.github.conaim.sim.SimOutsideCommunication;
import io.github.conaim.sim.scene.SceneLoader;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.Locale;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.TearDown;
import org.openjdk.jmh.annotations.Warmup;

/**
 * One training cycle of the EXP02-salience agent under the {@code spec} profile, as
 * {@code conaim run EXP02 --mode salience --profile spec} runs it: the mind's step (ground truth,
 * sonar and laser sensing, the attention pathway, the state discretiser, the learner, the three
 * behaviours, the motor), the body's step (4 physics sub-steps and the sensing for the next cycle)
 * and the run's per-cycle metrics (states and poses tracked as {@code ExperimentRun} does). Episodes
 * end on a collision or at 700 actions, with the learner's final cycle; the benchmark then opens the
 * next training episode from its seeded random start, so a measurement crosses episode boundaries
 * as a run does. Episodes go round the run's 1000 with its linearly decaying ε; the Q-table keeps
 * learning across rounds. Throughput, cycles per second.
 *
 * <p>The machine may be shared, so each iteration also prints the cycles per CPU-second of the
 * benchmark thread ({@code ThreadMXBean}). {@link #main} is a JMH-free harness that prints only
 * that figure; {@code scripts/bench-agent-cycle} compares two commits with both.
 *
 * <pre>mvn -q -Pbench -DskipTests package &amp;&amp; java -jar target/benchmarks.jar AgentCycle -f 1 -wi 3 -i 5
 * java -cp target/benchmarks.jar io.github.conaim.bench.AgentCycleBenchmark 5 200000</pre>
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.Throughput)
@OutputTimeUnit(TimeUnit.SECONDS)
@Warmup(iterations = 3, time = 2)
@Measurement(iterations = 5, time = 2)
@Fork(1)
public class AgentCycleBenchmark {

    private static final long SEED = 1;
    /*
     * The spec profile's training values (SPEC §6), written out rather than read from
     * ExperimentConfig, whose accessors changed, so that the benchmark compiles against older
     * commits too (scripts/bench-agent-cycle).
     */
    private static final int EPISODES = 1000;
    private static final int MAX_ACTIONS = 700;
    private static final double EPSILON_START = 0.95;
    private static final double EPSILON_END = 0.0;
    /** Cycles run by {@link #setUpAndWarm} before the measured iterations. */
    public static final int WARM_UP_CYCLES = 300_000;
    private static final ThreadMXBean THREADS = ManagementFactory.getThreadMXBean();

    private ExperimentConfig params;
    private SimOutsideCommunication body;
    private LearningAgent agent;
    private LearnerCodelet learner;
    private Episode episode;
    private EpisodeTracker tracker;
    private int k = -1;
    private long cycles;
    private long episodes;
    private double checksum;

    private long iterationCpu0;
    private long iterationCycles0;

    /**
     * Builds the agent and runs {@value #WARM_UP_CYCLES} cycles before JMH's own warm-up: on a
     * loaded machine the JIT needs several seconds for this many codelets, more than short warm-up
     * iterations ({@code -w 1s}) give it.
     */
    @Setup(Level.Trial)
    public void setUpAndWarm() {
        setUp();
        for (int i = 0; i < WARM_UP_CYCLES; i++) {
            cycle();
        }
    }

    /** Builds the body and the agent as {@code ExperimentRun.run} does and opens the first episode. */
    public void setUp() {
        Configuration c = new Configuration(Experiment.EXP02, StateMode.SALIENCE);
        params = Profile.SPEC.config();
        body = SimOutsideCommunication.of(params.protocol().runScene(new SceneLoader().loadStandard(c.experiment().scene())));
        agent = LearningAgent.build(params.agentSpec(c), body, Seeds.derive(SEED, "learner", 0));
        learner = agent.learner();
        learner.setLearning(true);
        learner.setEpsilonSchedule(new LinearEpsilonSchedule(EPSILON_START, EPSILON_END, EPISODES));
        nextEpisode();
    }

    private void nextEpisode() {
        k = (k + 1) % EPISODES;
        Pose start = body.resetRandom(Seeds.derive(SEED, "train", k));
        EpisodeTracker t = new EpisodeTracker(false);
        t.pose(start);
        tracker = t;
        episode = Episode.begin(agent, body, k, MAX_ACTIONS, new Episode.Observer() {
            @Override
            public void afterMind(EpisodicAgent a, int step) {
                t.state(learner.getLastState());
            }

            @Override
            public void afterBody(SimulatedBody b, int step) {
                t.pose(body.getGroundTruth().getData());
            }
        });
    }

    /**
     * One cycle; at an episode's end its metrics are made (as the run stores them) and the next
     * episode opened. The learner's final cycle of an episode counts as part of the cycle that ended it.
     *
     * @return a value depending on the run, for the blackhole
     */
    @Benchmark
    public double cycle() {
        cycles++;
        if (!episode.cycle()) {
            Episode.Outcome o = episode.outcome();
            EpisodeMetrics m = new EpisodeMetrics(EpisodeMetrics.TRAIN, k, o.reward(), o.steps(), o.collided(),
                    tracker.distance(), tracker.areaCells(), tracker.visitedStates(), o.actionCounts());
            checksum += m.totalReward() + m.distance();
            episodes++;
            nextEpisode();
        }
        return checksum;
    }

    @Setup(Level.Iteration)
    public void startIteration() {
        iterationCpu0 = THREADS.getCurrentThreadCpuTime();
        iterationCycles0 = cycles;
    }

    /** Prints the iteration's cycles per CPU-second of this thread. */
    @TearDown(Level.Iteration)
    public void endIteration() {
        long cpu = THREADS.getCurrentThreadCpuTime() - iterationCpu0;
        long n = cycles - iterationCycles0;
        System.out.printf(Locale.ROOT, "%n  [cpu] %d cycles in %.3f CPU-s: %.0f cycles per CPU-second (%.2f µs/cycle),"
                + " %d episodes so far%n", n, cpu / 1e9, n / (cpu / 1e9), cpu / 1e3 / n, episodes);
    }

    /**
     * The JMH-free harness: rounds of a fixed number of cycles, each timed by the thread's CPU
     * clock. Prints every round and the median as {@code cycles/cpu-s median N}.
     *
     * @param args [rounds, default 10] [cycles per round, default 200000] [warm-up rounds, default 3]
     */
    public static void main(String[] args) {
        int rounds = args.length > 0 ? Integer.parseInt(args[0]) : 10;
        int perRound = args.length > 1 ? Integer.parseInt(args[1]) : 200_000;
        int warmup = args.length > 2 ? Integer.parseInt(args[2]) : 3;
        AgentCycleBenchmark b = new AgentCycleBenchmark();
        b.setUp();
        CpuTimeHarness.Rates r = CpuTimeHarness.measure(rounds, perRound, warmup, b::cycle);
        System.out.printf(Locale.ROOT, "cycles/cpu-s median %.0f (min %.0f, max %.0f; %d episodes, checksum %s)%n",
                r.median(), r.min(), r.max(), b.episodes, b.checksum);
    }
}

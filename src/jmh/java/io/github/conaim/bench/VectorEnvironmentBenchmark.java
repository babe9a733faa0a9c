package io.github.conaim.bench;

import io.github.conaim.agent.AgentSpec;
import io.github.conaim.agent.LearningAgent;
import io.github.conaim.agent.VectorEnvironment;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.StateMode;
import io.github.conaim.sim.SimOutsideCommunication;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneLoader;
import java.util.SplittableRandom;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OperationsPerInvocation;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.TearDown;
import org.openjdk.jmh.annotations.Warmup;

/**
 * A {@link VectorEnvironment} of {@value #ENVIRONMENTS} EXP02-salience environments in
 * {@code static.json} (the thesis's spec, 700 actions per episode), each on its own simulated
 * world, stepped with seeded random actions and auto-reset; on 1 and on 2 threads. Throughput in
 * environment steps per second (one invocation is one vector step, {@value #ENVIRONMENTS}
 * environment steps); the ratio of the two is the pool's speed-up.
 *
 * <pre>mvn -q -Pbench -DskipTests package &amp;&amp; java -jar target/benchmarks.jar VectorEnvironment -f 1 -wi 3 -i 5</pre>
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.Throughput)
@OutputTimeUnit(TimeUnit.SECONDS)
@Warmup(iterations = 3, time = 2)
@Measurement(iterations = 5, time = 2)
@Fork(1)
public class VectorEnvironmentBenchmark {

    /** How many environments the vector steps. */
    public static final int ENVIRONMENTS = 4;

    @Param({"1", "2"})
    public int threads;

    private VectorEnvironment vector;
    private io.github.conaim.agent.VectorBatch batch;
    private SplittableRandom random;
    private int[] actions;

    @Setup(Level.Trial)
    public void setUp() {
        Scene scene = new SceneLoader().loadStandard("static");
        AgentSpec spec = AgentSpec.thesis(true, StateMode.SALIENCE, ActionSet.GO_TO_SALIENCE);
        vector = VectorEnvironment.of(ENVIRONMENTS, threads,
                i -> LearningAgent.builder(spec, SimOutsideCommunication.of(scene)).buildEnvironment(700));
        vector.reset(1);
        batch = vector.newBatch();
        random = new SplittableRandom(1);
        actions = new int[ENVIRONMENTS];
    }

    @TearDown(Level.Trial)
    public void tearDown() {
        vector.close();
    }

    @Benchmark
    @OperationsPerInvocation(ENVIRONMENTS)
    public double step() {
        for (int i = 0; i < ENVIRONMENTS; i++) {
            actions[i] = random.nextInt(3);
        }
        return vector.step(actions).reward(0);
    }

    /** The same steps written into a batch the caller keeps ({@code VectorEnvironment.stepInto}). */
    @Benchmark
    @OperationsPerInvocation(ENVIRONMENTS)
    public double stepInto() {
        for (int i = 0; i < ENVIRONMENTS; i++) {
            actions[i] = random.nextInt(3);
        }
        vector.stepInto(actions, batch);
        return batch.rewards()[0];
    }
}

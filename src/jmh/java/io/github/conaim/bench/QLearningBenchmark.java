package io.github.conaim.bench;

import io.github.conaim.learning.QLearning;
import java.util.SplittableRandom;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

/**
 * One learner step as the Learner Codelet makes it: one ε-greedy selection plus one Q update, on
 * a 5^8-state table (SPEC §6, issue 5: target ≤ 50 ns/op).
 *
 * <p>{@code states=visited}: the trajectory walks 4096 distinct states, about what one training
 * run visits, so the rows stay in cache as they do in a real run. {@code states=uniform}: every
 * step jumps to a uniformly random state of the 390 625, the cache-miss worst case. Q rows are
 * filled with values on a 0.5 grid, so greedy choices meet ties as after real learning; ε = 0.5.
 *
 * <p>Run: {@code mvn -q -Pbench -DskipTests package && java -jar target/benchmarks.jar QLearning -f 1 -wi 3 -i 5}
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
@Warmup(iterations = 3, time = 2)
@Measurement(iterations = 5, time = 2)
public class QLearningBenchmark {

    private static final int STATES = 390_625; // 5^8
    private static final int TRAJECTORY = 1 << 16;

    @Param({"3", "4"})
    int actions;

    @Param({"visited", "uniform"})
    String states;

    private QLearning q;
    private int[] trajectory;
    private int step;

    @Setup
    public void setUp() {
        SplittableRandom r = new SplittableRandom(2020);
        q = new QLearning(STATES, actions, 1L);
        q.setEpsilon(0.5);
        int[] pool;
        if (states.equals("visited")) {
            pool = new int[4096];
            for (int i = 0; i < pool.length; i++) {
                pool[i] = r.nextInt(STATES);
            }
        } else {
            pool = null;
        }
        trajectory = new int[TRAJECTORY];
        for (int i = 0; i < TRAJECTORY; i++) {
            trajectory[i] = pool != null ? pool[r.nextInt(pool.length)] : r.nextInt(STATES);
        }
        for (int s : trajectory) {
            for (int a = 0; a < actions; a++) {
                q.setQ(0.5 * r.nextInt(4), s, a);
            }
        }
    }

    @Benchmark
    public int selectAndUpdate() {
        int i = step;
        int s = trajectory[i];
        int next = trajectory[(i + 1) & (TRAJECTORY - 1)];
        step = (i + 1) & (TRAJECTORY - 1);
        int a = q.getAction(s);
        q.update(s, a, 0.5, next);
        return a;
    }
}

package io.github.conaim.bench;

import io.github.conaim.learning.CstOptions;
import io.github.conaim.learning.CstQLearning;
import io.github.conaim.learning.LearnerSemantics;
import io.github.conaim.learning.QLearning;
import io.github.conaim.learning.TabularLearner;
import java.util.List;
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
 * a 5^8-state table (SPEC §6; target ≤ 50 ns/op).
 *
 * <p>{@code states=visited}: the trajectory walks 4096 distinct states, about what one training
 * run visits, so the rows stay in cache as they do in a real run. {@code states=uniform}: every
 * step jumps to a uniformly random state of the 390 625, the cache-miss worst case. Q rows are
 * filled with values on a 0.5 grid, so greedy choices meet ties as after real learning; ε = 0.5.
 *
 * <p>{@code semantics=STANDARD}: {@link QLearning#getAction(int)} then the transition update.
 * {@code semantics=CST}: {@link CstQLearning#getAction(int)} (sticky exploration, first-maximum
 * ties in name-hash order) then CST's late {@link CstQLearning#update(int, int, double)}, with the
 * default {@link CstOptions} (empty table, so the rows of the trajectory are recorded by setup).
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

    @Param({"STANDARD", "CST"})
    LearnerSemantics semantics;

    private QLearning q;
    private CstQLearning cst;
    private int[] trajectory;
    private int step;

    @Setup
    public void setUp() {
        SplittableRandom r = new SplittableRandom(2020);
        List<String> names = List.of("MOVE_FORWARD", "TURN_LEFT", "TURN_RIGHT", "DO_NOTHING").subList(0, actions);
        TabularLearner learner = TabularLearner.create(semantics, CstOptions.DEFAULTS, STATES, actions, 1L, names);
        learner.setEpsilon(0.5);
        q = learner instanceof QLearning ? (QLearning) learner : null;
        cst = learner instanceof CstQLearning ? (CstQLearning) learner : null;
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
                learner.setQ(0.5 * r.nextInt(4), s, a);
            }
        }
    }

    @Benchmark
    public int selectAndUpdate() {
        int i = step;
        int s = trajectory[i];
        int next = trajectory[(i + 1) & (TRAJECTORY - 1)];
        step = (i + 1) & (TRAJECTORY - 1);
        if (cst != null) {
            int a = cst.getAction(s); // the late update of s's pair happens with the next state's call
            cst.update(s, a, 0.5);
            return a;
        }
        int a = q.getAction(s);
        q.update(s, a, 0.5, next);
        return a;
    }
}

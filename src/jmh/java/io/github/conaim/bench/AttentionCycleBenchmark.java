package io.github.conaim.bench;

import io.github.conaim.robot.codelets.GetLaserCodelet;
import io.github.conaim.robot.codelets.GetSonarCodelet;
import io.github.conaim.attention.pioneer.AttentionParameters;
import io.github.conaim.attention.pioneer.AttentionPathway;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import java.util.Locale;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;

/**
 * One full attentional cycle of the Pioneer pathway on a stepped mind: two sensor buffers (with
 * their snapshot copies), direction F1, distance F2, combined map, salience map and decision
 * making with the attentional map, over fixed 8 + 180 inputs. Two input sets alternate so that
 * F1 sees changes every cycle; the mind's clock advances 100 ms per cycle, so winners fire, run
 * their IOR course and leave as they would in an experiment.
 *
 * <p>Run: {@code mvn -q -Pbench -DskipTests package && java -jar target/benchmarks.jar AttentionCycle -f 1 -wi 3 -i 5}
 * (wall time), or {@link #main} for the benchmark thread's CPU time, which a loaded machine
 * disturbs less: {@code java -cp target/benchmarks.jar io.github.conaim.bench.AttentionCycleBenchmark}.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
public class AttentionCycleBenchmark {

    private Mind mind;
    private AttentionPathway pathway;
    private MemoryObject sonar;
    private MemoryObject laser;
    private final double[][] sonars = new double[2][8];
    private final double[][] lasers = new double[2][180];
    private int phase;

    @Setup
    public void setUp() {
        mind = Mind.stepped(Mind.DEFAULT_CYCLE_PERIOD_MS);
        sonar = mind.createMemoryObject(GetSonarCodelet.OUTPUT);
        laser = mind.createMemoryObject(GetLaserCodelet.OUTPUT);
        pathway = AttentionPathway.install(mind, sonar, laser, AttentionParameters.DEFAULTS);
        for (int i = 0; i < 8; i++) {
            sonars[0][i] = 0.3 + 0.08 * i;
            sonars[1][i] = i % 3 == 0 ? sonars[0][i] - 0.05 : sonars[0][i];
        }
        for (int i = 0; i < 180; i++) {
            lasers[0][i] = 2.0 + 6.0 * Math.abs(Math.sin(i * Math.PI / 60));
            lasers[1][i] = i >= 60 && i < 90 ? lasers[0][i] - 0.3 : lasers[0][i] + (i % 7 == 0 ? 0.1 : 0.0);
        }
    }

    @Benchmark
    public int cycle() {
        phase ^= 1;
        // the body hands over its arrays; the buffers copy them, as with a real sensing codelet
        sonar.setI(sonars[phase]);
        laser.setI(lasers[phase]);
        mind.step();
        return pathway.winner();
    }

    /**
     * The JMH-free harness: rounds of a fixed number of cycles, each timed by the thread's CPU
     * clock. Prints every round and the median as {@code cycles/cpu-s median N}.
     *
     * @param args [rounds, default 10] [cycles per round, default 500000] [warm-up rounds, default 3]
     */
    public static void main(String[] args) {
        int rounds = args.length > 0 ? Integer.parseInt(args[0]) : 10;
        int perRound = args.length > 1 ? Integer.parseInt(args[1]) : 500_000;
        int warmup = args.length > 2 ? Integer.parseInt(args[2]) : 3;
        AttentionCycleBenchmark b = new AttentionCycleBenchmark();
        b.setUp();
        long[] checksum = {0};
        CpuTimeHarness.Rates r = CpuTimeHarness.measure(rounds, perRound, warmup, () -> checksum[0] += b.cycle());
        System.out.printf(Locale.ROOT, "cycles/cpu-s median %.0f (min %.0f, max %.0f; checksum %d)%n", r.median(),
                r.min(), r.max(), checksum[0]);
    }
}

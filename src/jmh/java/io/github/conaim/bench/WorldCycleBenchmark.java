package io.github.conaim.bench;

import io.github.conaim.sim.SensingMode;
import io.github.conaim.sim.WorldBenchmark;
import io.github.conaim.sim.scene.SceneLoader;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

/**
 * One cognitive cycle of the world in {@code static.json}: 4 physics sub-steps of 25 ms plus the
 * attentive robot's sensing (8 sonar cones × 5 rays, 180 laser rays), the robot roaming under the
 * Braitenberg controller. {@code CACHED} is the dedicated sensing path; {@code DYN4J} is the
 * baseline casting every ray with {@code World.raycastClosest}. Throughput, cycles per second.
 *
 * <pre>mvn -q -Pbench -DskipTests package &amp;&amp; java -jar target/benchmarks.jar World -f 1 -wi 3 -i 5</pre>
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.Throughput)
@OutputTimeUnit(TimeUnit.SECONDS)
@Warmup(iterations = 3, time = 2)
@Measurement(iterations = 5, time = 2)
@Fork(1)
public class WorldCycleBenchmark {

    @Param({"CACHED", "DYN4J"})
    public SensingMode sensing;

    private WorldBenchmark bench;

    @Setup
    public void setUp() {
        bench = new WorldBenchmark(new SceneLoader().loadStandard("static"), sensing, 7);
    }

    @Benchmark
    public double cycle() {
        bench.cycle();
        return bench.checksum();
    }
}

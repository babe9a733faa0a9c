package io.github.conaim.bench;

import io.github.conaim.core.Codelet;
import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.MemoryContainer;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import io.github.conaim.core.SimulatedClock;
import java.util.SplittableRandom;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import org.openjdk.jmh.infra.Blackhole;

/**
 * The core's hot paths: a container's choice under MAX, and one stepped cognitive cycle.
 *
 * <pre>
 * mvn -q -Pbench -DskipTests package &amp;&amp; java -jar target/benchmarks.jar Core -f 1 -wi 3 -i 5
 * </pre>
 */
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 5, time = 1)
@Fork(1)
public class CoreBenchmark {

    /** A container of n memories with distinct evaluations, as the wheels container of a mind. */
    @State(Scope.Thread)
    public static class Container {
        @Param({"2", "8", "64"})
        public int memories;

        public MemoryContainer container;
        public final double[] payload = {1.0, -1.0};

        @Setup(Level.Trial)
        public void setUp() {
            container = new MemoryContainer("WHEELS", new SimulatedClock());
            container.setPolicy(MemoryContainer.Policy.MAX);
            SplittableRandom rng = new SplittableRandom(1);
            for (int i = 0; i < memories; i++) {
                container.setI(new double[] {i, -i}, rng.nextDouble(), "behaviour-" + i);
            }
        }
    }

    /** A stepped mind of 20 codelets that each read one memory and write another. */
    @State(Scope.Thread)
    public static class SteppedMind {
        public static final int CODELETS = 20;

        public Mind mind;

        @Setup(Level.Trial)
        public void setUp() {
            mind = Mind.stepped(100);
            CyclePhase[] phases = CyclePhase.values();
            MemoryObject previous = mind.createMemoryObject("M0", 0);
            for (int i = 0; i < CODELETS; i++) {
                MemoryObject in = previous;
                MemoryObject out = mind.createMemoryObject("M" + (i + 1), 0);
                mind.insertCodelet(new Trivial(in, out), phases[i % phases.length]);
                previous = out;
            }
        }
    }

    /** The same mind with codelets that do nothing: the scheduling overhead alone. */
    @State(Scope.Thread)
    public static class EmptyMind {
        public Mind mind;

        @Setup(Level.Trial)
        public void setUp() {
            mind = Mind.stepped(100);
            CyclePhase[] phases = CyclePhase.values();
            for (int i = 0; i < SteppedMind.CODELETS; i++) {
                mind.insertCodelet(new Empty(), phases[i % phases.length]);
            }
        }
    }

    /** Does nothing at all. */
    static final class Empty extends Codelet {
        @Override
        public void accessMemoryObjects() { }

        @Override
        public void calculateActivation() { }

        @Override
        public void proc() { }
    }

    /** Reads its input and writes its output: the least a codelet does. */
    static final class Trivial extends Codelet {
        private final MemoryObject in;
        private final MemoryObject out;

        Trivial(MemoryObject in, MemoryObject out) {
            this.in = in;
            this.out = out;
        }

        @Override
        public void accessMemoryObjects() { }

        @Override
        public void calculateActivation() { }

        @Override
        public void proc() {
            out.setI(in.getI());
        }
    }

    @Benchmark
    public Object containerGetIMax(Container s) {
        return s.container.getI();
    }

    /**
     * A behaviour's write into its own slot followed by the reader's choice: the pair every cycle of a
     * wheels container makes.
     */
    @Benchmark
    public Object containerSetIIndexThenGetIMax(Container s) {
        int slot = s.memories / 2;
        s.container.setI(s.payload, slot);
        return s.container.getI();
    }

    @Benchmark
    public void steppedCycle20EmptyCodelets(EmptyMind s, Blackhole bh) {
        s.mind.step();
        bh.consume(s.mind.getCycleCount());
    }

    @Benchmark
    public void steppedCycle20Codelets(SteppedMind s, Blackhole bh) {
        s.mind.step();
        bh.consume(s.mind.getCycleCount());
    }
}

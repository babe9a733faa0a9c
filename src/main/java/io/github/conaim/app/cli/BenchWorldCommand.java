package io.github.conaim.app.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.github.conaim.sim.Pioneer;
import io.github.conaim.sim.RangeSensing;
import io.github.conaim.sim.SensingMode;
import io.github.conaim.sim.WorldBenchmark;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneLoader;
import java.lang.management.ManagementFactory;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * {@code conaim bench world}: cycles per second of one cognitive cycle of the world (4 physics
 * sub-steps plus sensing: 8 sonar cones × 5 rays and 180 laser rays), with the cached sensing path
 * against a baseline that casts every ray with dyn4j's {@code World.raycastClosest}, measured in
 * alternating rounds in the same JVM.
 */
@Command(name = "world", mixinStandardHelpOptions = true,
        description = "Benchmark one cognitive cycle of the world (4 physics sub-steps + 8x5 sonar rays + 180 laser"
                + " rays) with the cached sensing path against dyn4j's World.raycastClosest one ray at a time;"
                + " prints JSON.")
final class BenchWorldCommand implements Callable<Integer> {

    static final double TARGET_CYCLES_PER_SECOND = 50_000;
    static final double TARGET_RATIO = 3.0;

    @picocli.CommandLine.Spec
    picocli.CommandLine.Model.CommandSpec spec;

    @Option(names = "--seconds", defaultValue = "10", paramLabel = "S",
            description = "Total measuring time, split evenly between the two paths (default ${DEFAULT-VALUE}).")
    double seconds;

    @Option(names = "--scene", defaultValue = "static", paramLabel = "SCENE",
            description = "A scene file, or a standard scene by name: " + SceneLoader.STANDARD_NAMES
                    + " (default ${DEFAULT-VALUE}).")
    String scene;

    @Option(names = "--rounds", converter = Counts.Rounds.class, defaultValue = "5", paramLabel = "N", description = "Alternating rounds per path (default ${DEFAULT-VALUE}).")
    int rounds;

    @Option(names = "--seed", defaultValue = ConaimCli.DEFAULT_SEED, paramLabel = "N", description = "Seed of the start pose (default ${DEFAULT-VALUE}).")
    long seed;

    @Override
    public Integer call() throws Exception {
        if (!(seconds > 0) || !Double.isFinite(seconds)) {
            throw new InputException("--seconds: must be a positive number, got " + seconds);
        }
        if (rounds < 1) {
            throw new InputException("--rounds: must be >= 1, got " + rounds);
        }
        Scene s = new SceneLoader().resolve(scene);
        WorldBenchmark cached = new WorldBenchmark(s, SensingMode.CACHED, seed);
        WorldBenchmark baseline = new WorldBenchmark(s, SensingMode.DYN4J, seed);
        double maxDiff = agreement(cached, 2000);
        // Warm-up (JIT), not counted.
        double warm = Math.min(2.0, seconds * 0.1);
        cached.measure(warm / 2);
        baseline.measure(warm / 2);
        double slice = seconds / (2.0 * rounds);
        WorldBenchmark.Result c = null;
        WorldBenchmark.Result b = null;
        for (int r = 0; r < rounds; r++) {
            WorldBenchmark.Result rc = cached.measure(slice);
            WorldBenchmark.Result rb = baseline.measure(slice);
            c = c == null ? rc : c.plus(rc);
            b = b == null ? rb : b.plus(rb);
        }
        ObjectMapper mapper = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);
        ObjectNode out = mapper.createObjectNode();
        out.put("benchmark", "one cognitive cycle: 4 physics sub-steps of 25 ms + sensing (8 sonar cones x 5 rays, 180 laser rays)");
        out.put("scene", s.source());
        out.put("seconds", seconds);
        out.put("rounds", rounds);
        result(out.putObject("cached"), c, "cached geometry culling + closed-form segments/circles + dyn4j narrow phase for polygons");
        result(out.putObject("baseline"), b, "dyn4j World.raycastClosest, one call per ray");
        double ratio = c.cyclesPerSecond() / b.cyclesPerSecond();
        double cpuRatio = c.cyclesPerCpuSecond() / b.cyclesPerCpuSecond();
        out.put("ratio", ratio);
        out.put("cpuRatio", cpuRatio);
        out.put("maxReadingDifferenceMetres", maxDiff);
        ObjectNode target = out.putObject("target");
        target.put("cyclesPerSecond", TARGET_CYCLES_PER_SECOND);
        target.put("ratio", TARGET_RATIO);
        target.put("met", c.cyclesPerSecond() >= TARGET_CYCLES_PER_SECOND && ratio >= TARGET_RATIO);
        target.put("metByCpuTime", c.cyclesPerCpuSecond() >= TARGET_CYCLES_PER_SECOND && cpuRatio >= TARGET_RATIO);
        ObjectNode machine = out.putObject("machine");
        machine.put("availableProcessors", Runtime.getRuntime().availableProcessors());
        machine.put("systemLoadAverage", ManagementFactory.getOperatingSystemMXBean().getSystemLoadAverage());
        machine.put("java", System.getProperty("java.vm.name") + " " + System.getProperty("java.version"));
        machine.put("note", "single-threaded; on a shared machine compare cyclesPerCpuSecond and cpuRatio");
        spec.commandLine().getOut().println(mapper.writeValueAsString(out));
        spec.commandLine().getOut().flush();
        return ConaimCli.EXIT_OK;
    }

    /** Runs {@code cycles} cycles and compares both sensing paths at every pose reached. */
    private static double agreement(WorldBenchmark bench, int cycles) {
        Pioneer a = bench.world().attentive();
        RangeSensing fast = bench.world().sensing();
        RangeSensing ref = bench.world().referenceSensing();
        double[] s1 = new double[8];
        double[] s2 = new double[8];
        double[] l1 = new double[180];
        double[] l2 = new double[180];
        double worst = 0;
        for (int i = 0; i < cycles; i++) {
            bench.cycle();
            fast.sense(a, s1, l1);
            ref.sense(a, s2, l2);
            for (int k = 0; k < s1.length; k++) {
                worst = Math.max(worst, Math.abs(s1[k] - s2[k]));
            }
            for (int k = 0; k < l1.length; k++) {
                worst = Math.max(worst, Math.abs(l1[k] - l2[k]));
            }
        }
        return worst;
    }

    private static void result(ObjectNode n, WorldBenchmark.Result r, String method) {
        n.put("method", method);
        n.put("cycles", r.cycles());
        n.put("wallSeconds", r.wallSeconds());
        n.put("cyclesPerSecond", r.cyclesPerSecond());
        n.put("nsPerCycle", r.nsPerCycle());
        n.put("cpuSeconds", r.cpuSeconds());
        n.put("cyclesPerCpuSecond", r.cyclesPerCpuSecond());
    }
}

package io.github.conaim.bench;

import java.io.BufferedWriter;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.SplittableRandom;

/**
 * Writes a synthetic sensor log for measuring {@code conaim attention}'s throughput: a robot
 * standing in a 6 m × 4 m room while an object circles it at 0.4–1.5 m, with seeded Gaussian
 * noise on every reading. Deterministic for a given seed.
 *
 * <p>Run: {@code java -cp target/benchmarks.jar io.github.conaim.bench.GenerateReplayLog OUT.jsonl [lines] [seed]}
 */
public final class GenerateReplayLog {

    private GenerateReplayLog() {
    }

    public static void main(String[] args) throws IOException {
        if (args.length < 1) {
            System.err.println("usage: GenerateReplayLog OUT.jsonl [lines=100000] [seed=1]");
            System.exit(2);
        }
        Path out = Path.of(args[0]);
        int lines = args.length > 1 ? Integer.parseInt(args[1]) : 100_000;
        long seed = args.length > 2 ? Long.parseLong(args[2]) : 1L;
        SplittableRandom rng = new SplittableRandom(seed);
        double[] sonarHeadings = {90, 50, 30, 10, -10, -30, -50, -90};
        StringBuilder sb = new StringBuilder(4096);
        try (BufferedWriter w = Files.newBufferedWriter(out, StandardCharsets.UTF_8)) {
            for (int n = 0; n < lines; n++) {
                double objectHeading = 90 * Math.sin(n * 0.01);          // degrees, sweeps left-right
                double objectRange = 0.95 + 0.55 * Math.sin(n * 0.037);   // m
                sb.setLength(0);
                sb.append("{\"t\":").append(100L * n).append(",\"sonar\":[");
                for (int i = 0; i < 8; i++) {
                    double d = Math.abs(sonarHeadings[i] - objectHeading) <= 15 ? objectRange : 1.0;
                    d = Math.min(1.0, Math.max(0.0, d + 0.005 * rng.nextGaussian()));
                    sb.append(i == 0 ? "" : ",").append(d);
                }
                sb.append("],\"laser\":[");
                for (int i = 0; i < 180; i++) {
                    double heading = 90 - (i + 0.5);
                    double rad = Math.toRadians(heading);
                    // walls 3 m ahead and 2 m to each side
                    double wall = Math.min(Math.abs(3.0 / Math.max(1e-9, Math.cos(rad))),
                            Math.abs(2.0 / Math.max(1e-9, Math.abs(Math.sin(rad)))));
                    double d = Math.abs(heading - objectHeading) <= 8 ? Math.min(wall, objectRange) : wall;
                    d = Math.min(10.0, Math.max(0.0, d + 0.01 * rng.nextGaussian()));
                    sb.append(i == 0 ? "" : ",").append(d);
                }
                sb.append("]}\n");
                w.write(sb.toString());
            }
        }
    }
}

package io.github.conaim.app.cli;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * The deterministic generator of {@code src/test/resources/replay/obstacle-approach.jsonl}, a
 * scene simple enough to work the pathway out by hand:
 * <ul>
 *   <li>t = 0, 100, ..., 7000 ms (71 lines); the robot stands still;</li>
 *   <li>sonars all read 1 m (nothing in range); the laser reads 10 m except laser slice 3
 *       (0-based rays 66..87), an obstacle at 5 m;</li>
 *   <li>from t = 6100 on, an object appears at 0.8 m on sonar 2 and at 8 m over laser slice 2
 *       (rays 44..65), then stays.</li>
 * </ul>
 * Run {@link #main} to regenerate the resource; {@code AttentionCommandTest} checks that the
 * committed file is exactly what this generator writes.
 */
final class ReplayLogFixture {

    static final String RESOURCE = "/replay/obstacle-approach.jsonl";
    static final long PERIOD_MS = 100;
    static final long LAST_MS = 7000;
    static final long APPEARS_MS = 6100;

    private ReplayLogFixture() {
    }

    static List<String> lines() {
        List<String> out = new ArrayList<>();
        for (long t = 0; t <= LAST_MS; t += PERIOD_MS) {
            double[] sonar = new double[8];
            double[] laser = new double[180];
            Arrays.fill(sonar, 1.0);
            Arrays.fill(laser, 10.0);
            Arrays.fill(laser, 66, 88, 5.0);
            if (t >= APPEARS_MS) {
                sonar[2] = 0.8;
                Arrays.fill(laser, 44, 66, 8.0);
            }
            out.add("{\"t\":" + t + ",\"sonar\":" + json(sonar) + ",\"laser\":" + json(laser) + "}");
        }
        return out;
    }

    private static String json(double[] a) {
        StringBuilder sb = new StringBuilder("[");
        for (int i = 0; i < a.length; i++) {
            if (i > 0) {
                sb.append(',');
            }
            sb.append(a[i]);
        }
        return sb.append(']').toString();
    }

    /** @param args the resource file to write (default: the path under src/test/resources) */
    public static void main(String[] args) throws IOException {
        Path target = Path.of(args.length > 0 ? args[0] : "src/test/resources" + RESOURCE);
        Files.write(target, lines(), StandardCharsets.UTF_8);
    }
}

package io.github.conaim.app.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.net.URISyntaxException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/**
 * {@code conaim attention} end to end over the scene of {@link ReplayLogFixture}. The expected
 * values are worked out from SPEC §4–§5 in the comments; normalised laser readings are 1 (10 m),
 * 0.5 (5 m, slice 3) and, from t = 6100, 0.8 (8 m, slice 2).
 */
class AttentionCommandTest {

    private static final ObjectMapper JSON = new ObjectMapper();
    private static final double EPS = 1e-12;

    @TempDir
    Path dir;

    private String err;
    private String out;

    private int run(String... args) {
        CommandLine cl = ConaimCli.commandLine();
        StringWriter e = new StringWriter();
        StringWriter o = new StringWriter();
        cl.setErr(new PrintWriter(e, true));
        cl.setOut(new PrintWriter(o, true));
        int code = cl.execute(args);
        err = e.toString();
        out = o.toString();
        return code;
    }

    private static Path resource() throws URISyntaxException {
        return Path.of(AttentionCommandTest.class.getResource(ReplayLogFixture.RESOURCE).toURI());
    }

    private static List<JsonNode> read(Path p) throws IOException {
        List<JsonNode> out = new ArrayList<>();
        for (String l : Files.readAllLines(p, StandardCharsets.UTF_8)) {
            out.add(JSON.readTree(l));
        }
        return out;
    }

    private static double[] doubles(JsonNode a) {
        double[] d = new double[a.size()];
        for (int i = 0; i < d.length; i++) {
            d[i] = a.get(i).doubleValue();
        }
        return d;
    }

    private static long[][] winners(JsonNode line) {
        JsonNode w = line.get("winners");
        long[][] out = new long[w.size()][];
        for (int i = 0; i < out.length; i++) {
            out[i] = new long[] {w.get(i).get(0).longValue(), w.get(i).get(1).longValue()};
        }
        return out;
    }

    private static double[] filled(double v) {
        double[] a = new double[8];
        Arrays.fill(a, v);
        return a;
    }

    private static double k(double x) {
        return x > 0 ? Math.exp(-x / 1000) - Math.exp(-x / 100) : 0;
    }

    private static JsonNode at(List<JsonNode> lines, long t) {
        return lines.get((int) (t / ReplayLogFixture.PERIOD_MS));
    }

    @Test
    void theCommittedLogIsWhatTheGeneratorWrites() throws Exception {
        assertEquals(ReplayLogFixture.lines(), Files.readAllLines(resource(), StandardCharsets.UTF_8));
    }

    @Test
    void everyLineKeepsTheCycleOrderAndTheDefinitionsOfItsFields() throws Exception {
        Path outDir = dir.resolve("out");
        assertEquals(0, run("attention", resource().toString(), "--out", outDir.toString()), err);
        String name = resource().getFileName().toString().replace(".jsonl", "");
        Path out = outDir.resolve(name + AttentionCommand.SUFFIX);
        assertEquals("wrote " + out, this.out.trim());
        assertEquals("", err.lines().filter(l -> l.contains("deprecated")).findAny().orElse(""));
        List<JsonNode> lines = read(out);
        assertEquals(71, lines.size());
        assertFalse(Files.exists(outDir.resolve(name + AttentionCommand.SUFFIX + ".partial")));
        assertTrue(err.contains("71 lines"), err);
        assertTrue(err.contains("lines/s"), err);
        double[] previousM = filled(1.0); // M before the first cycle
        for (int i = 0; i < lines.size(); i++) {
            JsonNode l = lines.get(i);
            assertEquals(100L * i, l.get("t").longValue());
            double[] f1 = doubles(l.get("direction"));
            double[] f2 = doubles(l.get("distance"));
            double[] c = doubles(l.get("combined"));
            double[] m = doubles(l.get("attentional"));
            double[] s = doubles(l.get("salience"));
            int argmax = 0;
            for (int n = 0; n < 8; n++) {
                assertEquals(f1[n] + f2[n], c[n], EPS, "C = F1 + F2 at line " + i);     // weights 1
                assertEquals(c[n] * previousM[n], s[n], EPS, "L(t) = C(t)·M(t-1) at line " + i);
                if (s[n] > s[argmax]) {
                    argmax = n;
                }
            }
            assertEquals(s[argmax] > 0 ? argmax : -1, l.get("winner").intValue(), "line " + i);
            previousM = m;
        }
    }

    @Test
    void agreementRunWorkedByHand() throws Exception {
        Path out = dir.resolve("agreement.jsonl");
        assertEquals(0, run("attention", "--input", resource().toString(), "--output", out.toString()), err);
        List<JsonNode> lines = read(out);

        // t = 0: no previous reading, F1 = 0; mean of the normalised laser = (158 + 22·0.5)/180 = 169/180
        double far = 11 / 180.0;
        double near = 79 / 180.0;
        double[] f2 = {far, far, far, near, far, far, far, far};
        JsonNode first = lines.get(0);
        assertArrayEquals(new double[8], doubles(first.get("direction")), 0.0);
        assertArrayEquals(f2, doubles(first.get("distance")), EPS);
        assertArrayEquals(f2, doubles(first.get("salience")), EPS); // M(−1) = 1
        assertArrayEquals(filled(1.0), doubles(first.get("attentional")), 0.0); // the new winner has Δ = 0
        assertEquals(3, first.get("winner").intValue());
        assertArrayEquals(new long[][] {{3, 0}}, winners(first));

        // nothing moves until 6000: every sign is 0, so F1 = 8/8 = 180/180 = 1
        for (long t = 100; t <= 6000; t += 100) {
            assertArrayEquals(filled(1.0), doubles(at(lines, t).get("direction")), EPS, "t=" + t);
            assertArrayEquals(f2, doubles(at(lines, t).get("distance")), EPS, "t=" + t);
        }

        // excitation of winner 3 at t = 2300: Δ − pre = 300, spread e^−2 to the neighbours
        double[] m2300 = doubles(at(lines, 2300).get("attentional"));
        assertEquals(1 + k(300), m2300[3], EPS);
        assertEquals(1 + k(300) * Math.exp(-2), m2300[2], EPS);
        assertEquals(1 + k(300) * Math.exp(-2), m2300[4], EPS);

        // t = 4100: L uses M(4000) = 1 + k(2000), still exciting: 3 stays the winner, nothing recorded
        assertEquals((1 + near) * (1 + k(2000)), doubles(at(lines, 4100).get("salience"))[3], EPS);
        assertArrayEquals(new long[][] {{3, 0}}, winners(at(lines, 4100)));
        // t = 4200: L uses M(4100) = 1 − k(100) at 3; index 7, four away, is barely inhibited (e^−32): 7 wins
        double[] l4200 = doubles(at(lines, 4200).get("salience"));
        assertEquals((1 + near) * (1 - k(100)), l4200[3], EPS);
        assertEquals((1 + far) * (1 - k(100) * Math.exp(-32)), l4200[7], EPS);
        assertEquals(7, at(lines, 4200).get("winner").intValue());
        assertArrayEquals(new long[][] {{3, 0}, {7, 4200}}, winners(at(lines, 4200)));
        // 3 comes back once (1 + 79/180)(1 − k) > 1 + 11/180, i.e. k < 0.2626: k(1300) = 0.2725, k(1400) = 0.2466
        assertTrue(k(1300) > 1 - (1 + far) / (1 + near));
        assertTrue(k(1400) < 1 - (1 + far) / (1 + near));
        assertEquals(7, at(lines, 5400).get("winner").intValue()); // L(5400) uses M(5300): k(1300)
        assertArrayEquals(new long[][] {{3, 0}, {7, 4200}}, winners(at(lines, 5400)));
        assertEquals(3, at(lines, 5500).get("winner").intValue()); // L(5500) uses M(5400): k(1400)
        assertArrayEquals(new long[][] {{3, 0}, {7, 4200}, {3, 5500}}, winners(at(lines, 5500)));
        for (long t = 100; t < 4200; t += 100) {
            assertArrayEquals(new long[][] {{3, 0}}, winners(at(lines, t)), "t=" + t);
        }

        // t = 6100: sonar 2 approaches (−1, alone: 1/8; the others 7/8), slice 2 approaches (22/180; the rest 158/180)
        double[] f1 = filled(158 / 180.0);
        f1[2] = 1 / 8.0;
        assertArrayEquals(f1, doubles(at(lines, 6100).get("direction")), EPS);
        double mean = (136 + 22 * 0.5 + 22 * 0.8) / 180;
        double[] f2b = filled(1 - mean);
        f2b[2] = mean - 0.8;
        f2b[3] = mean - 0.5;
        assertArrayEquals(f2b, doubles(at(lines, 6100).get("distance")), EPS);
        assertArrayEquals(filled(1.0), doubles(at(lines, 6200).get("direction")), EPS); // still again
    }

    @Test
    void rarityRunWorkedByHand() throws Exception {
        Path out = dir.resolve("rarity.jsonl");
        assertEquals(0, run("attention", "--input", resource().toString(), "--output", out.toString(),
                "--direction-scores", "RARITY"), err);
        List<JsonNode> lines = read(out);
        // still scene: 1 − 8/8 = 0, so C = F2 and 3 (79/180 against 11/180) stays the winner even inhibited:
        // (79/180)(1 − 0.697) > (11/180)(1 + 0.697·e^−2)
        for (long t = 100; t <= 6000; t += 100) {
            assertArrayEquals(new double[8], doubles(at(lines, t).get("direction")), EPS, "t=" + t);
            assertEquals(3, at(lines, t).get("winner").intValue(), "t=" + t);
            assertArrayEquals(new long[][] {{3, 0}}, winners(at(lines, t)), "t=" + t);
        }
        // t = 6100: the rare change scores high: 1 − 1/8 = 7/8 for sonar 2, 1 − 22/180 = 158/180 over slice 2
        double[] f1 = filled(Math.max(1 / 8.0, 22 / 180.0));
        f1[2] = Math.max(7 / 8.0, 158 / 180.0);
        assertArrayEquals(f1, doubles(at(lines, 6100).get("direction")), EPS);
        // L[2] = (158/180 + 0.114)(1 − k(2000)e^−2) ≈ 0.97 beats L[3] = (1/8 + 0.414)(1 − k(2000)) ≈ 0.47
        assertEquals(2, at(lines, 6100).get("winner").intValue());
        assertArrayEquals(new long[][] {{3, 0}, {2, 6100}}, winners(at(lines, 6100)));
    }

    @Test
    void theOldSpellingDirectionScoreStillWorksWithAWarning() throws Exception {
        Path now = dir.resolve("now");
        Path old = dir.resolve("old");
        assertEquals(0, run("attention", resource().toString(), "--out", now.toString(), "--direction-scores", "RARITY"), err);
        assertFalse(err.contains("deprecated"), err);
        assertEquals(0, run("attention", resource().toString(), "--out", old.toString(), "--direction-score", "RARITY"), err);
        assertTrue(err.contains("conaim: warning: attention --direction-score is deprecated; use --direction-scores"), err);
        String name = resource().getFileName().toString().replace(".jsonl", "-attention.jsonl");
        String rarity = Files.readString(now.resolve(name));
        assertEquals(rarity, Files.readString(old.resolve(name)), "the same score either way");
        assertEquals(0, run("attention", resource().toString(), "--out", dir.resolve("agreement").toString()), err);
        assertNotEquals(rarity, Files.readString(dir.resolve("agreement").resolve(name)), "the score is taken");
        assertEquals(2, run("attention", resource().toString(), "--out", dir.toString(), "--direction-scores", "RARITY",
                "--direction-score", "AGREEMENT"));
        assertTrue(err.contains("not both"), err);
    }

    @Test
    void aMalformedLineStopsWithExit2ItsNumberAndKeepsTheLinesBefore() throws Exception {
        List<String> log = new ArrayList<>(ReplayLogFixture.lines().subList(0, 6));
        log.set(3, log.get(3).replaceFirst("\\[10\\.0,", "[")); // line 4: 179 laser readings
        Path in = dir.resolve("bad.jsonl");
        Files.write(in, log, StandardCharsets.UTF_8);
        Path out = dir.resolve("out.jsonl");
        Files.writeString(out, "an earlier result\n");
        assertEquals(2, run("attention", "--input", in.toString(), "--output", out.toString()));
        assertTrue(err.contains("line 4"), err);
        assertTrue(err.contains("field \"laser\" has 179 values, expected 180"), err);
        assertTrue(err.contains("out.jsonl.partial"), err);
        assertFalse(err.contains("at io.github"), err); // no stack trace
        assertEquals("an earlier result\n", Files.readString(out)); // untouched
        List<JsonNode> kept = read(dir.resolve("out.jsonl.partial"));
        assertEquals(3, kept.size());
        assertEquals(200, kept.get(2).get("t").longValue());
    }

    @Test
    void timeGoingBackwardsAndNaNAreBadInput() throws Exception {
        List<String> log = new ArrayList<>(ReplayLogFixture.lines().subList(0, 3));
        log.set(2, log.get(2).replace("\"t\":200", "\"t\":50"));
        Path in = dir.resolve("back.jsonl");
        Files.write(in, log, StandardCharsets.UTF_8);
        assertEquals(2, run("attention", "--input", in.toString(), "--output", dir.resolve("o.jsonl").toString()));
        assertTrue(err.contains("line 3: field \"t\" is 50, going backwards from the previous line's 100"), err);

        log = new ArrayList<>(ReplayLogFixture.lines().subList(0, 2));
        log.set(0, log.get(0).replaceFirst("\"sonar\":\\[1\\.0", "\"sonar\":[NaN"));
        Files.write(in, log, StandardCharsets.UTF_8);
        assertEquals(2, run("attention", "--input", in.toString(), "--output", dir.resolve("o.jsonl").toString()));
        assertTrue(err.contains("line 1: sonar[0] is NaN"), err);
        assertTrue(Files.readString(dir.resolve("o.jsonl.partial")).isEmpty());
    }

    @Test
    void badArgumentsExitWith2() throws Exception {
        assertEquals(2, run("attention", "--input", dir.resolve("missing.jsonl").toString(), "--output",
                dir.resolve("o.jsonl").toString()));
        assertTrue(err.contains("no such file"), err);
        assertEquals(2, run("attention", "--input", resource().toString(), "--output", dir.resolve("o.jsonl").toString(),
                "--direction-scores", "BOGUS"));
        assertEquals(2, run("attention", "--out", dir.toString()));
        assertTrue(err.contains("missing the sensor log FILE"), err);
        assertEquals(2, run("attention", resource().toString(), "--input", resource().toString(), "--out",
                dir.toString()));
        assertEquals(2, run("attention", resource().toString(), "--out", dir.toString(), "--output",
                dir.resolve("o.jsonl").toString()));
    }

    @Test
    void theDeprecatedInputAndOutputStillWorkWithAWarning() throws Exception {
        Path o = dir.resolve("o.jsonl");
        assertEquals(0, run("attention", "--input", resource().toString(), "--output", o.toString()), err);
        assertEquals(71, Files.readAllLines(o).size());
        assertTrue(err.contains("conaim: warning: --input FILE is deprecated; use the positional FILE"), err);
        assertTrue(err.contains("conaim: warning: --output FILE is deprecated; use --out DIR"), err);
        assertEquals("wrote " + o, out.trim());
    }

    @Test
    void aSuccessfulRunReplacesAnEarlierResultAndAnEmptyLogGivesAnEmptyResult() throws Exception {
        Path in = dir.resolve("empty.jsonl");
        Files.writeString(in, "");
        Path out = dir.resolve("o.jsonl");
        Files.writeString(out, "old\n");
        assertEquals(0, run("attention", "--input", in.toString(), "--output", out.toString()), err);
        assertEquals("", Files.readString(out));
        assertTrue(err.contains("0 lines"), err);
    }
}

package io.github.conaim.app.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.github.conaim.core.io.Digests;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.EnumMap;
import java.util.Iterator;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;
import java.util.TreeMap;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Fuzzes every reader of the command line with generated bad input: mutations (truncation, byte
 * flips, type swaps, extreme numbers, nulls, deep nesting, duplicate and unknown keys, bytes that
 * are not UTF-8) of the real scenes in {@code scenes/}, of configurations, of sensor logs, and of
 * the checkpoints and result folders a small run produces, of sweep designs, of experiment definitions, of Piagetian results, of
 * the checkpoint {@code demo --results} drives, and cases built from what a hostile user tried:
 * checkpoints moved to another run's folder, resumes with changed parameters, oversized and special
 * files, and symbolic links that lead an output onto an input; each run in process through the CLI.
 * Every case must end in exit 0 with a well-formed result, or in exit 2 with one line naming the
 * input; never a stack trace or an exception's class name, and never a changed input.
 *
 * <p>Seeded and deterministic. {@code -Dconaim.fuzz.cases=N} (the Maven profile {@code fuzz})
 * runs N cases instead of the default {@value #DEFAULT_CASES}; {@code -Dconaim.fuzz.seed=S} another
 * sequence; {@code -Dconaim.fuzz.stats=true} (set by the profile) prints the outcomes and the time
 * each kind of case took, which the default suite keeps quiet.
 */
class FuzzTest {

    static final int DEFAULT_CASES = 2000;
    private static final ObjectMapper JSON = new ObjectMapper();
    private static final Pattern TRACE = Pattern.compile("(\\bat io\\.github|\\bat java\\.|\\b[A-Z][A-Za-z]*(Exception|Error)\\b"
            + "|\\bjava\\.lang\\.|\\bcom\\.fasterxml)");

    enum Kind { SCENE, CONFIG, LOG, CHECKPOINT, RESULTS, DESIGN, DEFINITION, PIAGET, DEMO, SCENARIO }

    @TempDir
    static Path tmp;

    /** A small complete run (2 episodes of at most 30 actions, checkpoint every episode, 1 test run). */
    private static Path baseRun;
    private static Path smallConfig;
    private static String baseTrain;
    /** A small Piagetian results folder (SOUND, one seed, 3 episodes, 1 test episode). */
    private static Path basePiaget;

    @BeforeAll
    static void makeBaseRun() throws IOException {
        smallConfig = tmp.resolve("small.json");
        Files.writeString(smallConfig, "{\"maxActions\": 30, \"testMaxActions\": 30, \"checkpointEvery\": 1}");
        baseRun = tmp.resolve("base");
        CliRun r = CliRun.of("run", "EXP02", "--mode", "salience", "--seed", "3", "--episodes", "2", "--test-runs", "1",
                "--config", smallConfig.toString(), "--out", baseRun.toString(), "--no-progress");
        assertEquals(0, r.exit(), r.err());
        baseTrain = Files.readString(baseRun.resolve("EXP02-salience/seed-3/train.csv"));
        basePiaget = tmp.resolve("piaget");
        CliRun p = CliRun.of("piaget", "run", "sound", "--seeds", "1", "--episodes", "3", "--test-episodes", "1",
                "--out", basePiaget.toString());
        assertEquals(0, p.exit(), p.err());
    }

    @Test
    void everyReaderSurvivesGeneratedBadInput() throws IOException {
        int cases = Integer.getInteger("conaim.fuzz.cases", DEFAULT_CASES);
        long seed = Long.getLong("conaim.fuzz.seed", 20200L);
        Map<Kind, Map<String, Integer>> outcomes = new EnumMap<>(Kind.class);
        Map<Kind, Long> nanos = new EnumMap<>(Kind.class);
        List<String> failures = new ArrayList<>();
        long t0 = System.nanoTime();
        for (int i = 0; i < cases; i++) {
            SplittableRandom rnd = new SplittableRandom(seed * 1_000_003L + i);
            Kind kind = pick(rnd, i);
            Path dir = tmp.resolve("case-" + i);
            Files.createDirectories(dir);
            String outcome;
            long c0 = System.nanoTime();
            try {
                outcome = switch (kind) {
                    case SCENE -> scene(rnd, dir);
                    case CONFIG -> config(rnd, dir);
                    case LOG -> log(rnd, dir);
                    case CHECKPOINT -> checkpoint(rnd, dir);
                    case RESULTS -> results(rnd, dir);
                    case DESIGN -> design(rnd, dir);
                    case DEFINITION -> definition(rnd, dir);
                    case PIAGET -> piaget(rnd, dir);
                    case DEMO -> demo(rnd, dir);
                    case SCENARIO -> scenario(rnd, dir);
                };
            } catch (AssertionError e) {
                failures.add("case " + i + " (" + kind + "): " + e.getMessage());
                outcome = "FAILED";
            }
            outcomes.computeIfAbsent(kind, k -> new TreeMap<>()).merge(outcome, 1, Integer::sum);
            nanos.merge(kind, System.nanoTime() - c0, Long::sum);
            deleteTree(dir);
            if (failures.size() >= 10) {
                break;
            }
        }
        double s = (System.nanoTime() - t0) / 1e9;
        if (Boolean.getBoolean("conaim.fuzz.stats")) {
            System.out.printf("fuzz: %d cases in %.1f s: %s; seconds by kind %s%n", cases, s, outcomes,
                    nanos.entrySet().stream().map(e -> e.getKey() + "=" + Math.round(e.getValue() / 1e8) / 10.0).toList());
        }
        if (!failures.isEmpty()) {
            fail(failures.size() + " failing cases:\n" + String.join("\n", failures));
        }
    }

    /**
     * A complete run's stored identity and parameters, mutated ({@code identity.json},
     * {@code config.json}, {@code summary.json}), then the same {@code run} again: it reports the run
     * complete only when the mutation left the same JSON, and else refuses in one line naming the
     * file or the folder; nothing is changed.
     */
    @Test
    void generatedEditsOfAStoredIdentityAreRefusedOrTheSameJson() throws IOException {
        long seed = Long.getLong("conaim.fuzz.seed", 20200L);
        List<String> names = List.of("identity.json", "config.json", "summary.json");
        Map<String, Integer> outcomes = new TreeMap<>();
        for (int i = 0; i < 30; i++) {
            SplittableRandom rnd = new SplittableRandom(seed * 7919L + i);
            Path dir = tmp.resolve("identity-" + i);
            copyTree(baseRun, dir);
            Path run = dir.resolve("EXP02-salience/seed-3");
            String name = names.get(rnd.nextInt(names.size()));
            Path victim = run.resolve(name);
            byte[] was = Files.readAllBytes(victim);
            byte[] now = mutateJson(rnd, was);
            Files.write(victim, now);
            boolean same;
            try {
                same = JSON.readTree(was).equals(JSON.readTree(now))
                        && !new String(now, StandardCharsets.UTF_8).matches("(?s).*\\S\\s*[\\]}]\\s*\\S.*");
            } catch (IOException e) {
                same = false;
            }
            Map<Path, String> before = hashes(dir);
            CliRun r = cli("run", "EXP02", "--mode", "salience", "--seed", "3", "--episodes", "2", "--test-runs", "1",
                    "--config", smallConfig.toString(), "--out", dir.toString(), "--no-progress");
            assertUnchanged(before, dir, r);
            String outcome = r.exit() == 0 ? "exit 0" : exit2(r, name, "EXP02-salience/seed-3");
            if (r.exit() == 0) {
                assertTrue(r.out().contains("already complete"), r.out());
                // the summary's figures are for people (readers recompute them): only its identity and counts
                // must be the run's
                JsonNode a = JSON.readTree(was);
                JsonNode b = JSON.readTree(now);
                boolean identity = name.equals("summary.json") && List.of("slug", "seed", "episodes", "testRuns")
                        .stream().allMatch(f -> a.get(f).equals(b.get(f)));
                // a parameter left out is its default: the same parameters
                boolean params = name.equals("config.json") && io.github.conaim.experiment.ExperimentConfig.parse(
                        a.toString(), "was").differences(io.github.conaim.experiment.ExperimentConfig.parse(b.toString(),
                        "now")).isEmpty();
                assertTrue(same || identity || params || a.equals(b), "accepted only the same parameters: "
                        + new String(now, StandardCharsets.UTF_8));
            }
            outcomes.merge(name + " " + outcome, 1, Integer::sum);
            deleteTree(dir);
        }
        if (Boolean.getBoolean("conaim.fuzz.stats")) {
            System.out.println("fuzz identities: " + outcomes);
        }
    }

    /**
     * The CST-style classes built with generated arguments: each either builds or throws one
     * IllegalArgumentException naming the class; built ones, stepped on a generated image, publish
     * or fail the step with a message naming the codelet, never a JDK exception's text.
     */
    @Test
    void theCstStyleClassesCheckGeneratedArguments() {
        long seed = Long.getLong("conaim.fuzz.seed", 20200L);
        int[] ints = {-1, 0, 1, 2, 3, 4, 16, 46341, Integer.MAX_VALUE};
        float[] floats = {0f, -1f, 1f, 255f, Float.NaN, Float.POSITIVE_INFINITY};
        Map<String, Integer> outcomes = new TreeMap<>();
        for (int i = 0; i < 300; i++) {
            SplittableRandom rnd = new SplittableRandom(seed * 104729L + i);
            int which = rnd.nextInt(4);
            // each argument valid most of the time, so that whole codelets are built and stepped too
            boolean bad = rnd.nextInt(3) == 0;
            String name = bad && rnd.nextInt(4) == 0 ? null : "FM";
            int timeWin = bad && rnd.nextBoolean() ? ints[rnd.nextInt(ints.length)] : 5;
            int mapDim = bad && rnd.nextBoolean() ? ints[rnd.nextInt(5) + 1] : 16;
            float sat = bad && rnd.nextBoolean() ? floats[rnd.nextInt(floats.length)] : 255f;
            int res = bad && rnd.nextBoolean() ? ints[rnd.nextInt(ints.length)] : 4 << rnd.nextInt(3);
            int ratio = bad && rnd.nextBoolean() ? ints[rnd.nextInt(6)] : 1 << rnd.nextInt(3);
            int qdn = bad && rnd.nextBoolean() ? ints[rnd.nextInt(5)] : 1 + rnd.nextInt(3);
            int qd = bad && rnd.nextBoolean() ? ints[rnd.nextInt(5)] : 0;
            io.github.conaim.core.Codelet c;
            try {
                c = switch (which) {
                    case 0 -> new io.github.conaim.cst.attention.BottomUpFM(0, name, timeWin, mapDim, sat, res, ratio,
                            qdn, qd, false, false);
                    case 1 -> new io.github.conaim.cst.attention.TopDownFM(0, name, timeWin, mapDim,
                            new java.util.concurrent.CopyOnWriteArrayList<>(java.util.Collections.nCopies(
                                    Math.max(0, Math.min(qdn, 4)), rnd.nextBoolean() ? 1f : Float.NaN)),
                            sat, res, ratio, qdn, false);
                    case 2 -> new io.github.conaim.cst.attention.CFM(new java.util.concurrent.CopyOnWriteArrayList<>(
                            java.util.Arrays.asList(name, "B")), timeWin, mapDim, false, false);
                    default -> new io.github.conaim.cst.sensory.SensorBufferCodelet(name, rnd.nextBoolean() ? "BUF" : null,
                            timeWin);
                };
            } catch (IllegalArgumentException e) {
                String m = e.getMessage();
                assertTrue(m != null && !m.contains("\n") && !TRACE.matcher(m).find()
                        && m.matches("(BottomUpFM|TopDownFM|CFM|SensorBufferCodelet).*"), "case " + i + ": " + m);
                outcomes.merge(which + " refused", 1, Integer::sum);
                continue;
            } catch (RuntimeException e) {
                throw new AssertionError("case " + i + ": " + e, e);
            }
            if (c instanceof io.github.conaim.cst.attention.BottomUpFM b && res <= 64) {
                io.github.conaim.core.Mind mind = io.github.conaim.core.Mind.stepped(100);
                int n = rnd.nextInt(res * res * qdn * 2 + 2);
                java.util.concurrent.CopyOnWriteArrayList<Float> image = new java.util.concurrent.CopyOnWriteArrayList<>();
                for (int k = 0; k < n; k++) {
                    image.add((float) rnd.nextInt(256));
                }
                b.addInput(mind.createMemoryObject("SOURCE", image));
                b.addOutput(mind.createMemoryObject("FM"));
                b.setStrict(rnd.nextBoolean());
                mind.insertCodelet(b);
                try {
                    mind.step();
                    outcomes.merge(which + " stepped", 1, Integer::sum);
                } catch (RuntimeException e) {
                    String m = String.valueOf(e.getMessage());
                    assertTrue(m.contains("BottomUpFM[FM]") && !m.contains("Index"), "case " + i + ": " + m);
                    outcomes.merge(which + " step refused", 1, Integer::sum);
                }
            } else {
                outcomes.merge(which + " built", 1, Integer::sum);
            }
        }
        if (Boolean.getBoolean("conaim.fuzz.stats")) {
            System.out.println("fuzz CST classes: " + outcomes);
        }
    }

    /**
     * Runs the command line in process: on this thread's one command line ({@link CliRun#reusing}),
     * or with {@code -Dconaim.fuzz.fresh=true} on a new one per case, as a user's process would
     * (the same seed gives the same outcomes either way).
     */
    private static CliRun cli(String... args) {
        return FRESH ? CliRun.of(args) : CliRun.reusing(args);
    }

    private static final boolean FRESH = Boolean.getBoolean("conaim.fuzz.fresh");

    /**
     * Cheap readers more often than the ones that run something (per mille): at the default count
     * the kinds that train, resume or draw a report's figures (checkpoint, results, Piagetian,
     * demo, scenarios; 50 to 500 ms a case) get about as many cases as at 600 cases with the
     * earlier shares, and the readers that parse and refuse (scenes, configurations, logs, designs;
     * 10 to 30 ms a case) the rest.
     */
    private static Kind pick(SplittableRandom rnd, int i) {
        int r = rnd.nextInt(1000);
        return r < 300 ? Kind.SCENE : r < 540 ? Kind.CONFIG : r < 740 ? Kind.LOG : r < 758 ? Kind.CHECKPOINT
                : r < 772 ? Kind.RESULTS : r < 902 ? Kind.DESIGN : r < 962 ? Kind.DEFINITION : r < 974 ? Kind.PIAGET : r < 982 ? Kind.DEMO
                : Kind.SCENARIO;
    }

    /** The scenes of {@code scenes/}, read once: each case mutates a copy. */
    private static List<Map.Entry<String, byte[]>> scenes() throws IOException {
        if (SCENES.isEmpty()) {
            try (Stream<Path> s = Files.list(Path.of("scenes"))) {
                for (Path p : s.filter(p -> p.toString().endsWith(".json")).sorted().toList()) {
                    SCENES.add(Map.entry(p.getFileName().toString(), Files.readAllBytes(p)));
                }
            }
        }
        return SCENES;
    }

    private static final List<Map.Entry<String, byte[]>> SCENES = new ArrayList<>();

    // ------------------------------------------------------------------ the kinds

    private static String scene(SplittableRandom rnd, Path dir) throws IOException {
        List<Map.Entry<String, byte[]>> scenes = scenes();
        Map.Entry<String, byte[]> src = scenes.get(rnd.nextInt(scenes.size()));
        Path f = dir.resolve(src.getKey());
        Files.write(f, mutateJson(rnd, src.getValue()));
        Map<Path, String> before = hashes(dir);
        CliRun r = cli("sense", f.toString(), "--pose", "0,0,0");
        assertUnchanged(before, dir, r);
        if (r.exit() == 0) {
            JsonNode out = JSON.readTree(r.out());
            assertEquals(8, out.get("sonar").size(), r.out());
            assertEquals(180, out.get("laser").size(), r.out());
            for (JsonNode v : out.get("laser")) {
                assertTrue(Double.isFinite(v.asDouble()) && v.asDouble() >= 0, "laser reading " + v);
            }
            return "exit 0";
        }
        return exit2(r, f.getFileName().toString(), "--pose");
    }

    private static String config(SplittableRandom rnd, Path dir) throws IOException {
        byte[] base = ("{\"episodes\": 100, \"alpha\": 0.5, \"gamma\": 0.9, \"tau\": 5, \"lambda\": 0.2,"
                + " \"rewardForward\": 1.0, \"cyclePeriodMs\": 100, \"directionScore\": \"AGREEMENT\","
                + " \"forwardWheels\": [4.0, 4.0], \"rotateLatch\": \"ON_SELECTION\", \"learner\": \"STANDARD\","
                + " \"testEpsilon\": 0.0, \"maxActions\": 700}").getBytes(StandardCharsets.UTF_8);
        Path f = dir.resolve("config.json");
        Files.write(f, mutateJson(rnd, base));
        Map<Path, String> before = hashes(dir);
        CliRun r = cli("reproduce", "--list-jobs", "--profile", "spec", "--only", "EXP02", "--seeds", "1", "--config", f.toString(), "--out",
                dir.resolve("out").toString());
        assertUnchanged(before, dir, r);
        if (r.exit() == 0) {
            // EXP02's three state modes, one seed each
            assertEquals(3, r.out().lines().filter(l -> l.startsWith("scripts/conaim run EXP02 ")).count(), r.out());
            return "exit 0";
        }
        return exit2(r, f.getFileName().toString());
    }

    private static String log(SplittableRandom rnd, Path dir) throws IOException {
        StringBuilder sb = new StringBuilder();
        int lines = 1 + rnd.nextInt(4);
        for (int k = 0; k < lines; k++) {
            sb.append(logLine(k * 100L, rnd)).append('\n');
        }
        byte[] bytes = sb.toString().getBytes(StandardCharsets.UTF_8);
        int op = rnd.nextInt(10);
        if (op < 6) { // mutate one line as JSON
            String[] ls = sb.toString().split("\n");
            int k = rnd.nextInt(ls.length);
            ls[k] = new String(mutateJson(rnd, ls[k].getBytes(StandardCharsets.UTF_8)), StandardCharsets.UTF_8)
                    .replace("\n", " ").replace("\r", " ");
            bytes = (String.join("\n", ls) + "\n" + (rnd.nextBoolean() ? "\n \n" : "")).getBytes(StandardCharsets.UTF_8);
        } else {
            bytes = mutateBytes(rnd, bytes);
        }
        Path f = dir.resolve("log.jsonl");
        Files.write(f, bytes);
        Map<Path, String> before = hashes(dir);
        Path out = dir.resolve("out");
        CliRun r = cli("attention", f.toString(), "--out", out.toString());
        assertUnchanged(before, dir, r);
        if (r.exit() == 0) {
            long in = new String(bytes, StandardCharsets.UTF_8).lines().filter(l -> !l.isBlank()).count();
            List<String> outLines = Files.readAllLines(out.resolve("log-attention.jsonl"));
            assertEquals(in, outLines.size(), "one output line per input line");
            for (String l : outLines) {
                int w = JSON.readTree(l).get("winner").asInt(-9);
                assertTrue(w >= -1 && w < 8, l);
            }
            return "exit 0";
        }
        return exit2(r, f.getFileName().toString());
    }

    private static String checkpoint(SplittableRandom rnd, Path dir) throws IOException {
        Path out = dir.resolve("r");
        copyTree(baseRun, out);
        Path run = out.resolve("EXP02-salience/seed-3");
        Files.delete(run.resolve("summary.json")); // an interrupted run: resuming reads the checkpoint
        Path cp = run.resolve("checkpoint");
        List<Path> files;
        try (Stream<Path> s = Files.list(cp)) {
            files = s.sorted().toList();
        }
        String name = mutateOne(rnd, files);
        Map<Path, String> before = hashes(cp);
        CliRun r = cli("run", "EXP02", "--mode", "salience", "--seed", "3", "--episodes", "2", "--test-runs", "1",
                "--config", smallConfig.toString(), "--out", out.toString(), "--resume", "--no-progress");
        if (r.exit() == 0) {
            assertEquals(baseTrain, Files.readString(run.resolve("train.csv")), "a resumed run must equal the straight one");
            return "exit 0";
        }
        assertUnchanged(before, cp, r);
        return exit2(r, name, "checkpoint");
    }

    /**
     * Mutates one of {@code files}, chosen by {@code rnd}, as its kind asks: JSON, CSV, or raw bytes.
     *
     * @return the mutated file's name
     */
    private static String mutateOne(SplittableRandom rnd, List<Path> files) throws IOException {
        Path victim = files.get(rnd.nextInt(files.size()));
        byte[] b = Files.readAllBytes(victim);
        String name = victim.getFileName().toString();
        Files.write(victim, name.endsWith(".json") ? mutateJson(rnd, b) : name.endsWith(".csv") ? mutateCsv(rnd, b)
                : mutateBytes(rnd, b));
        return name;
    }

    private static String results(SplittableRandom rnd, Path dir) throws IOException {
        Path in = dir.resolve("r");
        copyTree(baseRun, in);
        Path run = in.resolve("EXP02-salience/seed-3");
        List<Path> files;
        try (Stream<Path> s = Files.list(run)) {
            files = s.filter(Files::isRegularFile).sorted().toList();
        }
        Path victim = files.get(rnd.nextInt(files.size()));
        byte[] b = Files.readAllBytes(victim);
        String name = victim.getFileName().toString();
        Files.write(victim, name.endsWith(".json") ? mutateJson(rnd, b) : mutateCsv(rnd, b));
        Map<Path, String> before = hashes(in);
        Path md = dir.resolve("report/r.md");
        CliRun r = cli("report", in.toString(), "--report", md.toString());
        assertUnchanged(before, in, r);
        if (r.exit() == 0) {
            assertTrue(Files.readString(md).contains("EXP02"), "the report names the run");
            return "exit 0";
        }
        return exit2(r, name, "EXP02-salience");
    }

    static final String DESIGN = """
            {"name": "fuzz", "base": {"episodes": 3, "maxActions": 30, "testRuns": 2, "testMaxActions": 25},
             "configurations": ["EXP01-sonar", "EXP02-salience"], "seeds": [1, 2], "untrainedTwins": true,
             "factors": [
               {"name": "collision", "levels": {"0": {"rewardCollision": 0}, "-10": {"rewardCollision": -10}}},
               {"name": "turns", "levels": {"spec": {}, "inplace": {"turnLeftWheels": [-4, 4], "turnRightWheels": [4, -4]}}},
               {"name": "latch", "levels": {"sel": {}, "every": {"rotateLatch": "EVERY_CYCLE"}}}],
             "design": {"type": "fractional", "generators": {"latch": ["collision", "turns"]}},
             "testFactors": [{"name": "eps", "levels": {"0": {}, "0.05": {"testEpsilon": 0.05}}}]}
            """;

    /** A mutated design, expanded and counted ({@code sweep --status}): nothing runs. */
    private static String design(SplittableRandom rnd, Path dir) throws IOException {
        Path f = dir.resolve("design.json");
        Files.write(f, mutateJson(rnd, DESIGN.getBytes(StandardCharsets.UTF_8)));
        return sweepStatus(f, dir, f);
    }

    /** {@code sweep DESIGN --status}: exit 0 counting the jobs, or exit 2 naming {@code named}; nothing written. */
    private static String sweepStatus(Path design, Path dir, Path named) throws IOException {
        Map<Path, String> before = hashes(dir);
        Path out = dir.resolve("out");
        CliRun r = cli("sweep", design.toString(), "--out", out.toString(), "--status");
        assertUnchanged(before, dir, r);
        assertTrue(!Files.exists(out), "--status writes nothing");
        if (r.exit() == 0) {
            assertTrue(r.out().contains(" complete; a job trains one configuration "), r.out());
            return "exit 0";
        }
        return exit2(r, named.getFileName().toString());
    }

    static final String DEFINITION = """
            {"name": "TOUCH01", "scene": "static", "attentive": false, "modes": ["sonar-nearest", "sonar"],
             "actions": ["MOVE_FORWARD", "TURN_LEFT", "TURN_RIGHT", "DO_NOTHING"], "senses": ["sonar", "touch"],
             "baseline": "EXP01"}
            """;

    /** A mutated experiment definition, named by a design that is expanded and counted: nothing runs. */
    private static String definition(SplittableRandom rnd, Path dir) throws IOException {
        Path def = dir.resolve("def.json");
        Files.write(def, mutateJson(rnd, DEFINITION.getBytes(StandardCharsets.UTF_8)));
        Path f = dir.resolve("design.json");
        Files.writeString(f, "{\"name\": \"own\", \"base\": {\"episodes\": 3, \"maxActions\": 30, \"testRuns\": 1,"
                + " \"testMaxActions\": 25}, \"experiments\": [\"def.json\"], \"configurations\": [\"EXP01-sonar\"],"
                + " \"seeds\": [1], \"factors\": [{\"name\": \"c\", \"levels\": {\"a\": {}, \"b\": {\"rewardCollision\": -1}}}]}");
        return sweepStatus(f, dir, def);
    }

    /** A mutated file of a Piagetian results folder, then {@code piaget report}. */
    private static String piaget(SplittableRandom rnd, Path dir) throws IOException {
        Path in = dir.resolve("p");
        copyTree(basePiaget, in);
        List<Path> files;
        try (Stream<Path> s = Files.walk(in)) {
            files = s.filter(Files::isRegularFile).sorted().toList();
        }
        String name = mutateOne(rnd, files);
        Map<Path, String> before = hashes(in);
        Path md = dir.resolve("piaget.md");
        CliRun r = cli("piaget", "report", in.toString(), "--report", md.toString());
        assertUnchanged(before, in, r);
        if (r.exit() == 0) {
            assertTrue(Files.readString(md).contains("SOUND"), "the report names the experiment");
            return "exit 0";
        }
        return exit2(r, name, in.toString());
    }

    /** A mutated file of the checkpoint that {@code demo --results} drives. */
    private static String demo(SplittableRandom rnd, Path dir) throws IOException {
        Path in = dir.resolve("r");
        copyTree(baseRun, in);
        Path cp = in.resolve("EXP02-salience/seed-3/checkpoint");
        List<Path> files;
        try (Stream<Path> s = Files.list(cp)) {
            files = s.sorted().toList();
        }
        String name = mutateOne(rnd, files);
        Map<Path, String> before = hashes(in);
        Path png = dir.resolve("d.png");
        CliRun r = cli("demo", "EXP02", "--mode", "salience", "--seed", "3", "--results", in.toString(),
                "--frames", "3", "--width", "200", "--png", png.toString(), "--no-progress");
        assertUnchanged(before, in, r);
        if (r.exit() == 0) {
            assertTrue(Files.size(png) > 0, "the frame is drawn");
            return "exit 0";
        }
        return exit2(r, name, "checkpoint");
    }

    /**
     * What a hostile user tried: a checkpoint moved to another seed's or mode's folder, a resume
     * with other parameters, an oversized or special input file, an output folder that is a link
     * into a run folder holding the input. Each must be refused; none may change an input.
     */
    private static String scenario(SplittableRandom rnd, Path dir) throws IOException {
        Path out = dir.resolve("r");
        copyTree(baseRun, out);
        Path run = out.resolve("EXP02-salience/seed-3");
        String config = smallConfig.toString();
        switch (rnd.nextInt(6)) {
            case 0, 1 -> { // a transplanted checkpoint
                boolean mode = rnd.nextBoolean();
                Path to = out.resolve(mode ? "EXP02-sonar/seed-3" : "EXP02-salience/seed-" + (4 + rnd.nextInt(5)));
                copyTree(run.resolve("checkpoint"), to.resolve("checkpoint"));
                Map<Path, String> before = hashes(out);
                CliRun r = cli("run", "EXP02", "--mode", mode ? "sonar" : "salience", "--seed",
                        to.getFileName().toString().substring(5), "--episodes", "2", "--test-runs", "1", "--config",
                        config, "--out", out.toString(), "--resume", "--no-progress");
                assertUnchanged(before, out, r);
                exit2(r, "checkpoint");
                assertTrue(r.err().contains(mode ? "field 'configuration'" : "field 'seed'"), r.err());
                return "exit 2";
            }
            case 2 -> { // a resume with other parameters
                Files.delete(run.resolve("summary.json"));
                Path other = dir.resolve("other.json");
                Files.writeString(other, "{\"maxActions\": 31, \"testMaxActions\": 30, \"checkpointEvery\": 1}");
                Map<Path, String> before = hashes(out);
                CliRun r = cli("run", "EXP02", "--mode", "salience", "--seed", "3", "--episodes", "2",
                        "--test-runs", "1", "--config", other.toString(), "--out", out.toString(), "--resume",
                        "--no-progress");
                assertUnchanged(before, out, r);
                return exit2(r, "maxActions");
            }
            case 3 -> { // an oversized input, sparse
                Path big = dir.resolve(rnd.nextBoolean() ? "big.json" : "scene.json");
                try (java.nio.channels.SeekableByteChannel ch = Files.newByteChannel(big,
                        java.nio.file.StandardOpenOption.CREATE_NEW, java.nio.file.StandardOpenOption.WRITE,
                        java.nio.file.StandardOpenOption.SPARSE)) {
                    ch.position((1L << 26) + rnd.nextInt(1 << 30));
                    ch.write(java.nio.ByteBuffer.wrap(new byte[] {'}'}));
                }
                CliRun r = big.getFileName().toString().equals("scene.json")
                        ? cli("sense", big.toString(), "--pose", "0,0,0")
                        : cli("run", "EXP02", "--config", big.toString(), "--out", dir.resolve("o").toString(),
                                "--no-progress");
                return exit2(r, big.getFileName().toString());
            }
            case 4 -> { // a device where a file goes
                CliRun r = rnd.nextBoolean() ? cli("sweep", "/dev/zero", "--out", dir.resolve("o").toString(),
                        "--status") : cli("run", "EXP01", "--config", "/dev/null", "--out",
                                dir.resolve("o").toString(), "--no-progress");
                return exit2(r, "/dev/");
            }
            default -> { // a linked --out whose run folder holds the input
                Path input = run.resolve(rnd.nextBoolean() ? "config.json" : "train.csv");
                Files.writeString(input, "{\"maxActions\": 30, \"testMaxActions\": 30}");
                Files.delete(run.resolve("summary.json"));
                Path link = dir.resolve("link");
                Files.createSymbolicLink(link, out);
                Map<Path, String> before = hashes(out);
                CliRun r = cli("run", "EXP02", "--mode", "salience", "--seed", "3", "--episodes", "1",
                        "--test-runs", "0", "--config", input.toString(), "--out", link.toString(), "--no-progress");
                assertUnchanged(before, out, r);
                return exit2(r, "--out");
            }
        }
    }

    /** A valid log line: readings in range, two decimals. */
    private static String logLine(long t, SplittableRandom rnd) {
        StringBuilder sb = new StringBuilder("{\"t\":").append(t).append(",\"sonar\":[");
        for (int i = 0; i < 8; i++) {
            sb.append(i > 0 ? "," : "").append(Math.round(rnd.nextDouble(0, 3) * 100) / 100.0);
        }
        sb.append("],\"laser\":[");
        for (int i = 0; i < 180; i++) {
            sb.append(i > 0 ? "," : "").append(Math.round(rnd.nextDouble(0, 20) * 100) / 100.0);
        }
        return sb.append("]}").toString();
    }

    // ------------------------------------------------------------------ checks

    /** Exit 2, one line, no trace, naming one of {@code names}; @return the outcome label */
    private static String exit2(CliRun r, String... names) {
        assertEquals(2, r.exit(), "exit " + r.exit() + ": " + r.err());
        List<String> lines = r.err().lines().filter(l -> !l.startsWith("conaim: warning:")).toList();
        assertEquals(1, lines.size(), "one line: " + r.err());
        assertTrue(!TRACE.matcher(r.err()).find(), "no stack trace or exception name: " + r.err());
        boolean named = false;
        for (String n : names) {
            named |= r.err().contains(n);
        }
        assertTrue(named, "names the input (" + String.join(" or ", names) + "): " + r.err());
        return "exit 2";
    }

    private static void assertUnchanged(Map<Path, String> before, Path dir, CliRun r) throws IOException {
        Map<Path, String> after = hashes(dir);
        after.keySet().removeIf(p -> !before.containsKey(p)); // outputs may appear
        assertEquals(before, after, "the inputs are unchanged (exit " + r.exit() + ": " + r.err() + ")");
    }

    private static Map<Path, String> hashes(Path dir) throws IOException {
        Map<Path, String> m = new TreeMap<>();
        try (Stream<Path> s = Files.walk(dir)) {
            for (Path p : s.filter(Files::isRegularFile).toList()) {
                if (!p.getFileName().toString().equals("run.lock")) {
                    m.put(dir.relativize(p), Digests.sha256(p));
                }
            }
        }
        return m;
    }

    // ------------------------------------------------------------------ mutations

    private static final String[] EXTREMES = {"1e308", "-1e308", "1e-308", "4.9e-324", "0", "-0.0", "-1", "1e20",
        "2147483648", "-2147483649", "9223372036854775807", "9223372036854775808", "1.7976931348623157E309", "NaN",
        "Infinity", "-Infinity", "0.5", "3", "1e6", "12.0000001"};

    /** One of: a tree mutation (type swap, extreme number, null, deep nesting, removal, duplicate or unknown key), or bytes. */
    static byte[] mutateJson(SplittableRandom rnd, byte[] json) {
        int op = rnd.nextInt(12);
        if (op >= 9) {
            return mutateBytes(rnd, json);
        }
        JsonNode root;
        try {
            root = JSON.readTree(json);
        } catch (IOException e) {
            return mutateBytes(rnd, json);
        }
        List<JsonNode[]> slots = new ArrayList<>(); // {parent, child}
        collect(root, slots);
        if (slots.isEmpty()) {
            return mutateBytes(rnd, json);
        }
        JsonNode[] slot = slots.get(rnd.nextInt(slots.size()));
        String raw = null;
        JsonNode replacement = switch (op) {
            case 0 -> JsonNodeFactory.instance.nullNode();
            case 1 -> {
                raw = EXTREMES[rnd.nextInt(EXTREMES.length)];
                yield JsonNodeFactory.instance.textNode("\u0000RAW\u0000");
            }
            case 2 -> swapType(rnd, slot[1]);
            case 3 -> {
                int depth = rnd.nextInt(4) == 0 ? 1500 + rnd.nextInt(2000) : 2 + rnd.nextInt(50);
                StringBuilder sb = new StringBuilder();
                sb.append("[".repeat(depth)).append(slot[1].toString()).append("]".repeat(depth));
                raw = sb.toString();
                yield JsonNodeFactory.instance.textNode("\u0000RAW\u0000");
            }
            case 4 -> null; // remove
            case 5 -> slot[1].deepCopy(); // duplicate key (objects) or element (arrays)
            case 6 -> JsonNodeFactory.instance.numberNode(rnd.nextDouble() * Math.pow(10, rnd.nextInt(-5, 12))
                    * (rnd.nextBoolean() ? -1 : 1));
            case 7 -> JsonNodeFactory.instance.textNode("NaN");
            default -> JsonNodeFactory.instance.numberNode(rnd.nextInt(-3, 30));
        };
        String text = replace(root, slot, replacement, op == 5, rnd);
        if (raw != null) {
            text = text.replace("\"\\u0000RAW\\u0000\"", raw);
        }
        if (op == 8 && rnd.nextBoolean() && root.isObject()) {
            text = text.replaceFirst("\\{", "{\"unknownField\": 1, ");
        }
        return text.getBytes(StandardCharsets.UTF_8);
    }

    private static void collect(JsonNode n, List<JsonNode[]> out) {
        if (n.isContainerNode()) {
            for (JsonNode c : n) {
                out.add(new JsonNode[] {n, c});
                collect(c, out);
            }
        }
    }

    private static JsonNode swapType(SplittableRandom rnd, JsonNode n) {
        JsonNodeFactory f = JsonNodeFactory.instance;
        return switch (rnd.nextInt(6)) {
            case 0 -> f.textNode(n.isTextual() ? "1" : n.toString());
            case 1 -> f.booleanNode(rnd.nextBoolean());
            case 2 -> f.arrayNode().add(n.deepCopy());
            case 3 -> f.objectNode().set("x", n.deepCopy());
            case 4 -> n.isNumber() ? f.numberNode(n.asLong()) : f.numberNode(1.5);
            default -> f.arrayNode();
        };
    }

    /** Replaces (or removes, or duplicates) {@code slot[1]} inside {@code root}; @return the JSON text */
    private static String replace(JsonNode root, JsonNode[] slot, JsonNode with, boolean duplicate, SplittableRandom rnd) {
        JsonNode parent = slot[0];
        if (parent instanceof ObjectNode o) {
            String key = null;
            for (Iterator<Map.Entry<String, JsonNode>> it = o.fields(); it.hasNext();) {
                Map.Entry<String, JsonNode> e = it.next();
                if (e.getValue() == slot[1]) {
                    key = e.getKey();
                }
            }
            if (duplicate) {
                String text = root.toString();
                String entry = JSON.valueToTree(key).toString() + ":" + slot[1].toString();
                int at = text.indexOf(entry);
                return at < 0 ? text : text.substring(0, at) + entry + "," + text.substring(at);
            }
            if (with == null) {
                o.remove(key);
            } else {
                o.set(key, with);
            }
        } else if (parent instanceof ArrayNode a) {
            for (int i = 0; i < a.size(); i++) {
                if (a.get(i) == slot[1]) {
                    if (duplicate) {
                        a.insert(i, slot[1].deepCopy());
                    } else if (with == null) {
                        a.remove(i);
                    } else {
                        a.set(i, with);
                    }
                    break;
                }
            }
        }
        return root.toString();
    }

    /** Truncation, a flipped byte, bytes that are not UTF-8, a NUL, or a duplicated or dropped stretch. */
    static byte[] mutateBytes(SplittableRandom rnd, byte[] b) {
        if (b.length == 0) {
            return new byte[] {(byte) 0xff};
        }
        byte[] c = b.clone();
        switch (rnd.nextInt(5)) {
            case 0 -> {
                return java.util.Arrays.copyOf(b, rnd.nextInt(b.length));
            }
            case 1 -> c[rnd.nextInt(c.length)] ^= (byte) (1 << rnd.nextInt(8));
            case 2 -> c[rnd.nextInt(c.length)] = (byte) (0x80 + rnd.nextInt(0x80));
            case 3 -> c[rnd.nextInt(c.length)] = 0;
            default -> {
                int from = rnd.nextInt(b.length);
                int to = Math.min(b.length, from + 1 + rnd.nextInt(40));
                byte[] d = new byte[b.length + (to - from)];
                System.arraycopy(b, 0, d, 0, to);
                System.arraycopy(b, from, d, to, b.length - from);
                return d;
            }
        }
        return c;
    }

    /** A cell replaced by an extreme, NaN, empty or text value; a row duplicated, dropped or renumbered; or bytes. */
    static byte[] mutateCsv(SplittableRandom rnd, byte[] csv) {
        List<String> lines = new ArrayList<>(new String(csv, StandardCharsets.UTF_8).lines().toList());
        if (lines.size() < 2 || rnd.nextInt(4) == 0) {
            return mutateBytes(rnd, csv);
        }
        int k = 1 + rnd.nextInt(lines.size() - 1);
        switch (rnd.nextInt(5)) {
            case 0 -> lines.add(k, lines.get(k));
            case 1 -> lines.remove(k);
            case 2 -> {
                String[] f = lines.get(k).split(",", -1);
                if (f.length > 1) {
                    f[1] = Integer.toString(rnd.nextInt(-2, 5));
                }
                lines.set(k, String.join(",", f));
            }
            default -> {
                String[] f = lines.get(k).split(",", -1);
                String[] values = {"NaN", "Infinity", "", "x", "1e308", "-1", "2147483648", "true", "0.1"};
                f[rnd.nextInt(f.length)] = values[rnd.nextInt(values.length)];
                lines.set(k, String.join(",", f));
            }
        }
        return (String.join("\n", lines) + "\n").getBytes(StandardCharsets.UTF_8);
    }

    // ------------------------------------------------------------------ files

    private static void copyTree(Path from, Path to) throws IOException {
        try (Stream<Path> s = Files.walk(from)) {
            for (Path p : s.toList()) {
                Path q = to.resolve(from.relativize(p).toString());
                if (Files.isDirectory(p)) {
                    Files.createDirectories(q);
                } else {
                    Files.copy(p, q);
                }
            }
        }
    }

    private static void deleteTree(Path dir) {
        try (Stream<Path> s = Files.walk(dir)) {
            for (Path p : s.sorted(Comparator.reverseOrder()).toList()) {
                Files.deleteIfExists(p);
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}

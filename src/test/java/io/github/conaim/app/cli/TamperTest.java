package io.github.conaim.app.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.github.conaim.experiment.results.ResultsStore;
import io.github.conaim.experiment.study.ProfileComparison;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.stream.Stream;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Edits each stored file of a complete run, an interrupted run and a sweep in five ways (deleted,
 * emptied, re-indented, a field changed, swapped with another run's) and asks every command that
 * reads the folder. Each case expects a refusal (exit 2, one line naming the file), or is accepted
 * for the reason its table gives (and {@code docs/results.md} documents): a re-indented JSON file
 * is the same JSON; a folder without {@code summary.json} is an interrupted run; a complete run
 * needs no checkpoint; the test metrics and trajectories have no second copy to be checked against.
 */
class TamperTest {

    private static final ObjectMapper JSON = new ObjectMapper();
    /** Two training episodes of at most 30 actions, one short test run. */
    private static final String PARAMS = "{\"episodes\": 2, \"maxActions\": 30, \"testRuns\": 1, \"testMaxActions\": 20,"
            + " \"checkpointEvery\": 1}";
    private static final String DESIGN = "{\"name\": \"tamper\", \"base\": {\"episodes\": 2, \"maxActions\": 30,"
            + " \"testRuns\": 1, \"testMaxActions\": 20}, \"configurations\": [\"EXP01-sonar\"], \"seeds\": [1, 2],"
            + " \"factors\": [{\"name\": \"collision\", \"levels\": {\"0\": {\"rewardCollision\": 0}}}],"
            + " \"design\": {\"type\": \"full\"}}";

    @TempDir
    static Path fixture;

    static Path params;
    static Path complete;
    static Path other;
    static Path design;
    static Path sweep;

    @BeforeAll
    static void runs() throws IOException {
        params = fixture.resolve("params.json");
        Files.writeString(params, PARAMS);
        Path otherParams = fixture.resolve("other.json");
        Files.writeString(otherParams, PARAMS.replace("\"episodes\": 2", "\"episodes\": 3"));
        ok(CliRun.of("run", "EXP01", "--mode", "sonar", "--seed", "1", "--config", params.toString(), "--out",
                fixture.resolve("a").toString(), "--no-progress"));
        ok(CliRun.of("run", "EXP01", "--mode", "sonar", "--seed", "2", "--config", otherParams.toString(), "--out",
                fixture.resolve("b").toString(), "--no-progress"));
        complete = fixture.resolve("a/EXP01-sonar/seed-1");
        other = fixture.resolve("b/EXP01-sonar/seed-2");
        design = fixture.resolve("design.json");
        Files.writeString(design, DESIGN);
        sweep = fixture.resolve("sweep");
        ok(CliRun.of("sweep", design.toString(), "--out", sweep.toString(), "--jobs", "1"));
    }

    private static void ok(CliRun r) {
        assertEquals(0, r.exit(), r.err());
    }

    enum Edit { DELETED, EMPTIED, REINDENTED, FIELD_CHANGED, SWAPPED }

    /** What a command does with an edited folder: refuses it, or accepts it for a documented reason. */
    record Expect(boolean refused, String reason) {
        static final Expect REFUSED = new Expect(true, "");

        static Expect accepted(String reason) {
            return new Expect(false, reason);
        }
    }

    private static final Expect SAME_JSON = Expect.accepted("a re-indented JSON file is the same JSON");
    private static final Expect NO_COPY = Expect.accepted("the test metrics and trajectories have no second copy to"
            + " compare with (their counts are checked, their values are the run's word)");

    // ------------------------------------------------------------------ complete run

    @Test
    void everyEditOfACompleteRunIsRefusedByRunAndReport() throws IOException {
        List<String> files = List.of("summary.json", "config.json", "identity.json", "train.csv", "test.csv",
                "test-trajectory-0.csv", "checkpoint/checkpoint.json", "checkpoint/digest-000002.json",
                "checkpoint/qtable-000002.bin", "checkpoint/train-000002.csv");
        List<String> failures = new ArrayList<>();
        int cases = 0;
        for (String f : files) {
            for (Edit e : Edit.values()) {
                if (e == Edit.REINDENTED && !f.endsWith(".json")) {
                    continue;
                }
                Path out = fixture.resolve("t-" + cases++);
                Path dir = out.resolve("EXP01-sonar/seed-1");
                copy(complete, dir);
                edit(dir, f, e, other);
                CliRun run = CliRun.of("run", "EXP01", "--mode", "sonar", "--seed", "1", "--config", params.toString(), "--out",
                        out.toString(), "--no-progress");
                check(failures, "run", f, e, run.exit() == 2, run.err(), expectRun(f, e));
                Optional<String> why = reportRefusal(out);
                check(failures, "report", f, e, why.isPresent(), why.orElse(""), expectReport(f, e));
                deleteTree(out);
            }
        }
        assertTrue(failures.isEmpty(), String.join("\n", failures));
        assertEquals(45, cases); // ten files, five edits each, re-indenting only the JSON ones
    }

    private static Expect expectRun(String f, Edit e) {
        if (e == Edit.REINDENTED && !f.equals("checkpoint/checkpoint.json")) {
            return SAME_JSON; // a checkpoint's manifest is digested as bytes: re-indented, it is refused
        }
        if (f.equals("checkpoint/checkpoint.json") && e == Edit.DELETED) {
            return Expect.accepted("a complete run needs no checkpoint (a sweep's have none)");
        }
        if ((f.equals("test.csv") || f.equals("test-trajectory-0.csv")) && e != Edit.DELETED && e != Edit.EMPTIED) {
            return NO_COPY;
        }
        if (f.equals("test.csv") || f.equals("test-trajectory-0.csv")) {
            return Expect.accepted("run checks a complete run's identity, not its metrics, which report reads");
        }
        return Expect.REFUSED;
    }

    private static Expect expectReport(String f, Edit e) {
        if (f.equals("summary.json") && e == Edit.DELETED) {
            return Expect.accepted("a folder without summary.json is an interrupted run, which report lists");
        }
        if (f.equals("test.csv") || f.equals("test-trajectory-0.csv")) {
            return e == Edit.DELETED || e == Edit.EMPTIED ? Expect.REFUSED : NO_COPY;
        }
        return expectRun(f, e);
    }

    // ------------------------------------------------------------------ interrupted run

    @Test
    void everyEditOfAnInterruptedRunIsRefusedByItsResume() throws IOException {
        List<String> files = List.of("checkpoint.json", "digest-000001.json", "qtable-000001.bin", "train-000001.csv");
        List<String> failures = new ArrayList<>();
        Path base = fixture.resolve("interrupted-base");
        Path otherBase = fixture.resolve("interrupted-other");
        interrupted(complete, base);
        interrupted(other, otherBase);
        int k = 0;
        for (String f : files) {
            for (Edit e : Edit.values()) {
                if (e == Edit.REINDENTED && !f.endsWith(".json")) {
                    continue;
                }
                Path out = fixture.resolve("i-" + k++);
                Path dir = out.resolve("EXP01-sonar/seed-1");
                copy(base, dir);
                edit(dir.resolve("checkpoint"), f, e, otherBase.resolve("checkpoint"));
                CliRun run = CliRun.of("run", "EXP01", "--mode", "sonar", "--seed", "1", "--config", params.toString(), "--out",
                        out.toString(), "--resume", "--no-progress");
                Expect want = f.equals("checkpoint.json") && e == Edit.DELETED
                        ? Expect.accepted("without checkpoint.json there is no checkpoint: the run trains from the start")
                        : Expect.REFUSED;
                check(failures, "run --resume", f, e, run.exit() == 2, run.err(), want);
                deleteTree(out);
            }
        }
        assertTrue(failures.isEmpty(), String.join("\n", failures));
    }

    /** A run stopped after its first episode: its folder keeps the checkpoint of episode 1 alone. */
    private static void interrupted(Path from, Path to) throws IOException {
        Files.createDirectories(to.resolve("checkpoint"));
        // the checkpoint of episode 1 is the one a run with checkpointEvery 1 stopped after it leaves
        Path cp = from.resolve("checkpoint");
        Path marker = cp.resolve("checkpoint.json");
        JsonNode n = JSON.readTree(marker.toFile());
        assertEquals(n.get("nextEpisode").asInt(), from == complete ? 2 : 3);
        // make one by running the first episode alone into a fresh folder
        Path tmp = fixture.resolve("one-" + from.getFileName());
        Path oneEpisode = fixture.resolve("one-" + from.getFileName() + ".json");
        Files.writeString(oneEpisode, PARAMS.replace("\"episodes\": 2", "\"episodes\": 1"));
        long seed = from == complete ? 1 : 2;
        ok(CliRun.of("run", "EXP01", "--mode", "sonar", "--seed", Long.toString(seed), "--config", oneEpisode.toString(), "--out",
                tmp.toString(), "--no-progress"));
        Path src = tmp.resolve("EXP01-sonar/seed-" + seed + "/checkpoint");
        try (Stream<Path> s = Files.list(src)) {
            for (Path p : s.toList()) {
                Files.copy(p, to.resolve("checkpoint").resolve(p.getFileName()));
            }
        }
    }

    // ------------------------------------------------------------------ sweep

    @Test
    void everyEditOfASweepsRunIsRefusedBySweepAndReport() throws IOException {
        List<String> files = List.of("summary.json", "config.json", "identity.json", "train.csv", "test.csv",
                "test-trajectory-0.csv");
        String run = "runs/t0-p0/EXP01-sonar/seed-1";
        String otherRun = "runs/t0-p0/EXP01-sonar/seed-2";
        List<String> failures = new ArrayList<>();
        int k = 0;
        for (String f : files) {
            for (Edit e : Edit.values()) {
                if (e == Edit.REINDENTED && !f.endsWith(".json")) {
                    continue;
                }
                Path out = fixture.resolve("s-" + k++);
                copy(sweep, out);
                edit(out.resolve(run), f, e, out.resolve(otherRun));
                CliRun status = CliRun.of("sweep", design.toString(), "--out", out.toString(), "--status");
                Expect want = f.equals("summary.json") && e == Edit.DELETED
                        ? Expect.accepted("a run without summary.json is not complete: the sweep makes it again")
                        : f.equals("train.csv") || f.equals("test.csv") || f.equals("test-trajectory-0.csv")
                        ? Expect.accepted("a sweep checks its runs' identities; their metrics are read by its report")
                        : e == Edit.REINDENTED ? SAME_JSON
                        : f.equals("config.json") && e == Edit.SWAPPED
                        ? Expect.accepted("both runs of the setting have the same parameters: the file is the same")
                        : Expect.REFUSED;
                check(failures, "sweep --status", f, e, status.exit() == 2, status.err(), want);
                Optional<String> why = reportRefusal(out.resolve("runs/t0-p0"));
                Expect rep = f.equals("summary.json") && e == Edit.DELETED
                        ? Expect.accepted("a folder without summary.json is an interrupted run, which report lists")
                        : e == Edit.REINDENTED ? SAME_JSON
                        : f.equals("identity.json") && e == Edit.DELETED
                        ? Expect.accepted("report, given runs/ alone, cannot see the sweep's training: the folder reads"
                                + " as one made before identities, and report names it")
                        : f.equals("config.json") && e != Edit.DELETED && e != Edit.EMPTIED
                        ? Expect.accepted("a sweep's run keeps no checkpoint to compare its parameters with;"
                                + " sweep --report does")
                        : (f.equals("test.csv") || f.equals("test-trajectory-0.csv") || f.equals("train.csv"))
                                && e != Edit.DELETED && e != Edit.EMPTIED ? NO_COPY
                        : Expect.REFUSED;
                check(failures, "report", f, e, why.isPresent(), why.orElse(""), rep);
                deleteTree(out);
            }
        }
        assertTrue(failures.isEmpty(), String.join("\n", failures));
    }

    // ------------------------------------------------------------------ helpers

    /** What {@code report} checks before it draws: the scan and the identity of every complete run. */
    private static Optional<String> reportRefusal(Path root) {
        try {
            List<ProfileComparison.RunSet> sets = ReportCommand.sets(List.of(root));
            ReportCommand.requireTodaysScenes(sets);
            return Optional.empty();
        } catch (IllegalArgumentException | InputException e) {
            return Optional.of(e.getMessage());
        }
    }

    private static void check(List<String> failures, String command, String file, Edit edit, boolean refused,
            String message, Expect want) {
        String line = message.strip();
        if (refused != want.refused()) {
            failures.add(command + ", " + file + " " + edit + ": " + (refused ? "refused: " + line
                    : "accepted, expected a refusal") + (want.reason().isEmpty() ? "" : " (" + want.reason() + ")"));
        } else if (refused) {
            if (line.contains("\n") || line.contains("Exception") || !line.contains("/")) {
                failures.add(command + ", " + file + " " + edit + ": not one line naming the file: " + line);
            }
        }
    }

    private static void edit(Path dir, String f, Edit e, Path otherDir) throws IOException {
        Path file = dir.resolve(f);
        switch (e) {
            case DELETED -> Files.delete(file);
            case EMPTIED -> Files.write(file, new byte[0]);
            case REINDENTED -> Files.writeString(file, JSON.writeValueAsString(JSON.readTree(file.toFile())));
            case FIELD_CHANGED -> Files.write(file, changed(f, Files.readAllBytes(file)));
            case SWAPPED -> {
                Path theirs = otherDir.resolve(f);
                if (!Files.exists(theirs)) {
                    // another run's file of the same kind under its own name (a checkpoint of another length)
                    String prefix = file.getFileName().toString().replaceAll("-\\d+\\..*$", "-");
                    try (Stream<Path> s = Files.list(theirs.getParent())) {
                        theirs = s.filter(p -> p.getFileName().toString().startsWith(prefix)).findFirst().orElseThrow();
                    }
                }
                Files.copy(theirs, file, java.nio.file.StandardCopyOption.REPLACE_EXISTING);
            }
            default -> throw new IllegalStateException();
        }
    }

    /** One field changed: a number of a JSON file, a value of a CSV's first row, a byte of a table. */
    private static byte[] changed(String f, byte[] bytes) throws IOException {
        String name = Path.of(f).getFileName().toString();
        if (name.endsWith(".json")) {
            ObjectNode o = (ObjectNode) JSON.readTree(bytes);
            Map<String, String> field = new LinkedHashMap<>();
            field.put("summary.json", "seed");
            field.put("config.json", "alpha");
            field.put("identity.json", "scene");
            field.put("checkpoint.json", "totalCycles");
            String key = field.getOrDefault(name, "seed");
            JsonNode v = o.get(key);
            if (v.isTextual()) {
                o.put(key, key.equals("scene") ? "dynamic" : v.asText() + "x");
            } else if (v.isIntegralNumber()) {
                o.put(key, v.asLong() + 2);
            } else {
                o.put(key, v.asDouble() / 2);
            }
            return JSON.writerWithDefaultPrettyPrinter().writeValueAsBytes(o);
        }
        if (name.endsWith(".csv")) {
            String[] lines = new String(bytes, StandardCharsets.UTF_8).split("\n", -1);
            String[] cells = lines[1].split(",", -1);
            int c = cells.length - 2;
            cells[c] = cells[c].matches("-?\\d+") ? Long.toString(Long.parseLong(cells[c]) + 1) : cells[c] + "1";
            lines[1] = String.join(",", cells);
            return String.join("\n", lines).getBytes(StandardCharsets.UTF_8);
        }
        bytes[bytes.length - 1] ^= 1;
        return bytes;
    }

    private static void copy(Path from, Path to) throws IOException {
        try (Stream<Path> s = Files.walk(from)) {
            for (Path p : s.toList()) {
                Path t = to.resolve(from.relativize(p).toString());
                if (Files.isDirectory(p)) {
                    Files.createDirectories(t);
                } else if (!p.getFileName().toString().endsWith(".lock")) {
                    Files.copy(p, t);
                }
            }
        }
    }

    private static void deleteTree(Path dir) throws IOException {
        try (Stream<Path> s = Files.walk(dir)) {
            for (Path p : s.sorted(Comparator.reverseOrder()).toList()) {
                Files.delete(p);
            }
        }
    }

    @Test
    void theFixtureIsWhatTheTablesSay() throws IOException {
        assertTrue(ResultsStore.isComplete(complete));
        assertTrue(Files.isRegularFile(complete.resolve("checkpoint/digest-000002.json")));
        assertFalse(Files.exists(sweep.resolve("runs/t0-p0/EXP01-sonar/seed-1/checkpoint")));
    }
}

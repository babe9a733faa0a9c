package io.github.conaim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/**
 * The package dependencies of docs/architecture.md, checked on the sources under src/main/java:
 * every reference to another {@code io.github.conaim} package (an import, a static import or a
 * fully qualified name in code; comments and strings do not count) must be allowed below.
 * Packages not in the map are free, but no mapped package may use them.
 */
class ArchitectureTest {

    private static final Path SOURCES = Paths.get("src", "main", "java", "io", "github", "conaim");

    /** Top-level package → the top-level packages it may use (besides itself). */
    static final Map<String, Set<String>> ALLOWED = Map.ofEntries(
            Map.entry("core", Set.of()),
            Map.entry("robot", Set.of("core")),
            Map.entry("sim", Set.of("core", "robot")),
            Map.entry("coppelia", Set.of("core", "robot", "sim")),
            Map.entry("sensory", Set.of("core", "robot")),
            Map.entry("attention", Set.of("core", "robot", "sensory")),
            Map.entry("cst", Set.of("core", "sensory", "attention")),
            Map.entry("learning", Set.of("core", "robot", "sensory", "attention")),
            Map.entry("behavior", Set.of("core", "robot", "sensory", "attention", "learning")),
            Map.entry("piaget", Set.of("core", "robot", "sensory", "attention", "learning", "behavior")),
            Map.entry("agent", Set.of("core", "robot", "sensory", "attention", "learning", "behavior")),
            Map.entry("experiment", Set.of("core", "robot", "sim", "sensory", "attention", "learning", "behavior",
                    "agent", "piaget")),
            Map.entry("app", Set.of("core", "robot", "sim", "sensory", "attention", "learning", "behavior",
                    "agent", "piaget", "experiment", "coppelia")));

    /**
     * The finer rules, between subpackages: a package (with its subpackages) → packages it must
     * not use (with theirs), the forbidden package's own files excepted. The generic layers do not
     * know their Pioneer instances, the learner and the behaviours get the pathway's memory names
     * from the wiring, the robot's capabilities know neither their codelets nor the replay, the
     * reports do not know the command line.
     */
    static final Map<String, Set<String>> FORBIDDEN = Map.ofEntries(
            Map.entry("core", Set.of("core.io")),
            Map.entry("robot", Set.of("robot.codelets", "robot.replay")),
            Map.entry("sensory", Set.of("sensory.pioneer")),
            Map.entry("attention", Set.of("attention.pioneer")),
            Map.entry("learning", Set.of("attention.pioneer")),
            Map.entry("behavior", Set.of("attention.pioneer")),
            Map.entry("agent", Set.of("experiment", "app")),
            Map.entry("piaget", Set.of("piaget.design")),
            Map.entry("app.report", Set.of("app.cli")),
            Map.entry("app.designdoc", Set.of("app.cli")));

    /**
     * The experiment layer's packages → the packages of that layer each may use (besides itself).
     * Dependencies point one way: the shared {@code experiment} package (configurations,
     * parameters, profiles, seeds) uses none of its subpackages; a single run knows neither where
     * it is stored nor the studies made of it; the thesis's figures know no stored result (the
     * stored summary reports the thesis measure, not the other way); the studies are on top.
     * None of them uses {@code app} (the rule above, checked again per subpackage below).
     */
    static final Map<String, Set<String>> EXPERIMENT_ALLOWED = Map.ofEntries(
            Map.entry("experiment", Set.of()),
            Map.entry("experiment.stats", Set.of()),
            Map.entry("experiment.run", Set.of("experiment")),
            Map.entry("experiment.validation", Set.of("experiment", "experiment.run")),
            Map.entry("experiment.thesis", Set.of("experiment", "experiment.validation")),
            Map.entry("experiment.results", Set.of("experiment", "experiment.run", "experiment.thesis")),
            Map.entry("experiment.study", Set.of("experiment", "experiment.run", "experiment.results",
                    "experiment.thesis", "experiment.stats")),
            Map.entry("experiment.piaget", Set.of("experiment")),
            Map.entry("experiment.gym", Set.of("experiment")));

    @Test
    void everyExperimentPackageUsesOnlyTheOnesItIsAllowed() throws IOException {
        List<String> violations = new ArrayList<>();
        int scanned = 0;
        try (Stream<Path> files = Files.walk(SOURCES.resolve("experiment"))) {
            for (Path file : (Iterable<Path>) files.filter(p -> p.toString().endsWith(".java"))::iterator) {
                String pkg = SOURCES.relativize(file).getParent().toString().replace(java.io.File.separatorChar, '.');
                scanned++;
                for (String used : packagesReferenced(read(file))) {
                    String rule = experimentRuleBrokenBy(pkg, used);
                    if (rule != null) {
                        violations.add(file + ": " + rule);
                    }
                }
            }
        }
        assertTrue(scanned > 40, "found only " + scanned + " source files under experiment");
        assertEquals(List.of(), violations, "experiment subpackage dependencies");
    }

    /** @return the experiment-layer rule a use breaks, or null when it breaks none */
    static String experimentRuleBrokenBy(String pkg, String used) {
        if (within(used, "app")) {
            return pkg + " must not use app (uses " + used + ")";
        }
        if (!within(used, "experiment")) {
            return null; // the library below: the top-level rules decide
        }
        String layer = experimentLayer(used);
        String own = experimentLayer(pkg);
        if (layer.equals(own)) {
            return null;
        }
        Set<String> ok = EXPERIMENT_ALLOWED.get(own);
        if (ok == null) {
            return own + " is not in ArchitectureTest.EXPERIMENT_ALLOWED";
        }
        return ok.contains(layer) ? null : own + " must not use " + layer + " (" + pkg + " uses " + used + ")";
    }

    /** @return {@code experiment} or the subpackage of it that {@code pkg} is in ({@code experiment.run}, ...) */
    private static String experimentLayer(String pkg) {
        String[] parts = pkg.split("\\.");
        return parts.length == 1 ? parts[0] : parts[0] + "." + parts[1];
    }

    @Test
    void theExperimentRulesFormNoCycleAndCoverEverySubpackage() throws IOException {
        for (String pkg : EXPERIMENT_ALLOWED.keySet()) {
            assertEquals(List.of(), cycleFrom(pkg, new ArrayList<>()), "a cycle through " + pkg);
            assertTrue(EXPERIMENT_ALLOWED.get(pkg).stream().allMatch(EXPERIMENT_ALLOWED::containsKey),
                    pkg + " may use only mapped packages");
        }
        Set<String> found = new TreeSet<>();
        found.add("experiment");
        try (Stream<Path> dirs = Files.list(SOURCES.resolve("experiment"))) {
            dirs.filter(Files::isDirectory).forEach(d -> found.add("experiment." + d.getFileName()));
        }
        assertEquals(new TreeSet<>(EXPERIMENT_ALLOWED.keySet()), found, "experiment subpackages against the map");
    }

    /** @return the packages of a cycle through the last of {@code path} and {@code pkg}, or an empty list */
    private static List<String> cycleFrom(String pkg, List<String> path) {
        if (path.contains(pkg)) {
            List<String> cycle = new ArrayList<>(path.subList(path.indexOf(pkg), path.size()));
            cycle.add(pkg);
            return cycle;
        }
        path.add(pkg);
        for (String next : EXPERIMENT_ALLOWED.getOrDefault(pkg, Set.of())) {
            List<String> cycle = cycleFrom(next, path);
            if (!cycle.isEmpty()) {
                return cycle;
            }
        }
        path.remove(path.size() - 1);
        return List.of();
    }

    @Test
    void theExperimentRulesFollowTheLayering() {
        assertEquals(null, experimentRuleBrokenBy("experiment.study", "experiment.results"));
        assertEquals(null, experimentRuleBrokenBy("experiment.run", "experiment.run"), "a package uses itself");
        assertEquals(null, experimentRuleBrokenBy("experiment.run", "agent"), "the library below is the top-level rules'");
        assertTrue(experimentRuleBrokenBy("experiment", "experiment.run") != null, "the shared package uses no subpackage");
        assertTrue(experimentRuleBrokenBy("experiment.run", "experiment.results") != null, "a run does not know its store");
        assertTrue(experimentRuleBrokenBy("experiment.thesis", "experiment.results") != null, "the store uses the thesis");
        assertTrue(experimentRuleBrokenBy("experiment.results", "experiment.study") != null, "studies are on top");
        assertTrue(experimentRuleBrokenBy("experiment.stats", "experiment") != null, "statistics know no experiment");
        assertTrue(experimentRuleBrokenBy("experiment.study", "app.report") != null, "no experiment package uses app");
        assertTrue(experimentRuleBrokenBy("experiment.piaget", "experiment.run") != null);
        assertTrue(experimentRuleBrokenBy("experiment.somenew", "experiment") != null, "a new subpackage must be mapped");
    }

    private static final Pattern QUALIFIED = Pattern.compile(
            "\\bio\\.github\\.conaim\\.((?:[a-z][a-z0-9_]*\\.)*[a-z][a-z0-9_]*)\\.(?:[A-Z]|\\*)");

    @Test
    void noSubpackageUsesWhatTheFinerRulesForbid() throws IOException {
        List<String> violations = new ArrayList<>();
        try (Stream<Path> files = Files.walk(SOURCES)) {
            for (Path file : (Iterable<Path>) files.filter(p -> p.toString().endsWith(".java"))::iterator) {
                Path dir = SOURCES.relativize(file).getParent();
                if (dir == null) {
                    continue;
                }
                String pkg = dir.toString().replace(java.io.File.separatorChar, '.');
                for (String used : packagesReferenced(read(file))) {
                    String rule = forbiddenBy(pkg, used);
                    if (rule != null) {
                        violations.add(file + ": " + rule);
                    }
                }
            }
        }
        assertEquals(List.of(), violations, "subpackage dependencies");
    }

    /** @return the rule a use breaks, or null when it breaks none */
    static String forbiddenBy(String pkg, String used) {
        for (Map.Entry<String, Set<String>> e : FORBIDDEN.entrySet()) {
            if (!within(pkg, e.getKey())) {
                continue;
            }
            for (String no : e.getValue()) {
                if (within(used, no) && !within(pkg, no)) {
                    return e.getKey() + " must not use " + no + " (" + pkg + " uses " + used + ")";
                }
            }
        }
        return null;
    }

    private static boolean within(String pkg, String prefix) {
        return pkg.equals(prefix) || pkg.startsWith(prefix + ".");
    }

    /** The full packages of the classes a source file's code names, its own package line excluded. */
    static Set<String> packagesReferenced(String source) {
        String code = stripCommentsAndStrings(source).replaceFirst("(?m)^\\s*package\\s+[\\w.]+\\s*;", "");
        Set<String> used = new TreeSet<>();
        Matcher m = QUALIFIED.matcher(code);
        while (m.find()) {
            used.add(m.group(1));
        }
        return used;
    }

    /** The agent builds environments; the environment and the wiring they share know no agent. */
    @Test
    void theEnvironmentAndTheWiringDoNotUseTheLearningAgent() {
        for (String f : List.of("Environment.java", "MindWiring.java")) {
            String code = stripCommentsAndStrings(read(SOURCES.resolve("agent").resolve(f)));
            assertTrue(!code.matches("(?s).*\\bLearningAgent\\b.*"), f + " uses LearningAgent");
        }
        assertTrue(stripCommentsAndStrings(read(SOURCES.resolve("agent").resolve("LearningAgent.java")))
                .contains("new Environment("), "the check looks at the right files");
    }

    @Test
    void theFinerRulesSeeSubpackages() {
        String src = "package io.github.conaim.learning;\n"
                + "import io.github.conaim.attention.pioneer.AttentionPathway;\n"
                + "import io.github.conaim.core.io.*;\n"
                + "/** {@link io.github.conaim.sim.World} */\n"
                + "class X { Object o = io.github.conaim.robot.codelets.GetSonarCodelet.OUTPUT; }\n";
        assertEquals(Set.of("attention.pioneer", "core.io", "robot.codelets"), packagesReferenced(src));
        assertEquals("learning must not use attention.pioneer (learning uses attention.pioneer)",
                forbiddenBy("learning", "attention.pioneer"));
        assertEquals(null, forbiddenBy("attention.pioneer", "attention.pioneer"), "a package uses itself");
        assertEquals(null, forbiddenBy("attention.pioneer", "attention"), "the instance uses the generic layer");
        assertTrue(forbiddenBy("attention", "attention.pioneer") != null, "but not the other way");
        assertTrue(forbiddenBy("agent", "experiment.piaget") != null, "a subpackage of a forbidden one is forbidden");
        assertTrue(forbiddenBy("robot.replay", "robot.codelets") != null, "a rule covers the subpackages too");
        assertEquals(null, forbiddenBy("sim", "robot.codelets"), "and only them");
    }

    private static final Pattern REFERENCE = Pattern.compile("\\bio\\.github\\.conaim\\.([a-z][a-z0-9_]*)\\b");

    @Test
    void everyPackageUsesOnlyThePackagesBelowIt() throws IOException {
        List<String> violations = new ArrayList<>();
        int scanned = 0;
        try (Stream<Path> files = Files.walk(SOURCES)) {
            for (Path file : (Iterable<Path>) files.filter(p -> p.toString().endsWith(".java"))::iterator) {
                Path relative = SOURCES.relativize(file);
                if (relative.getNameCount() < 2) {
                    continue; // a class directly in io.github.conaim
                }
                String pkg = relative.getName(0).toString();
                scanned++;
                String code = read(file);
                for (String used : references(code)) {
                    if (!allowed(pkg, used)) {
                        violations.add(file + ": " + pkg + " must not use io.github.conaim." + used);
                    }
                }
            }
        }
        assertTrue(scanned > 10, "found only " + scanned + " source files under " + SOURCES.toAbsolutePath());
        assertEquals(List.of(), violations, "package dependencies against docs/architecture.md");
    }

    static boolean allowed(String pkg, String used) {
        if (pkg.equals(used)) {
            return true;
        }
        Set<String> ok = ALLOWED.get(pkg);
        return ok == null || ok.contains(used);
    }

    private static String read(Path file) {
        try {
            return Files.readString(file, StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** The top-level packages referenced by a source file's code, its own package line excluded. */
    static Set<String> references(String source) {
        String code = stripCommentsAndStrings(source).replaceFirst("(?m)^\\s*package\\s+[\\w.]+\\s*;", "");
        Set<String> used = new TreeSet<>();
        Matcher m = REFERENCE.matcher(code);
        while (m.find()) {
            used.add(m.group(1));
        }
        return used;
    }

    /** Blanks out comments, string, text-block and character literals. */
    static String stripCommentsAndStrings(String s) {
        StringBuilder out = new StringBuilder(s.length());
        int i = 0;
        int n = s.length();
        while (i < n) {
            char c = s.charAt(i);
            if (s.startsWith("//", i)) {
                int end = s.indexOf('\n', i);
                i = end < 0 ? n : end;
            } else if (s.startsWith("/*", i)) {
                int end = s.indexOf("*/", i + 2);
                i = end < 0 ? n : end + 2;
                out.append(' ');
            } else if (s.startsWith("\"\"\"", i)) {
                int end = s.indexOf("\"\"\"", i + 3);
                i = end < 0 ? n : end + 3;
                out.append("\"\"");
            } else if (c == '"' || c == '\'') {
                int j = i + 1;
                while (j < n && s.charAt(j) != c) {
                    j += s.charAt(j) == '\\' ? 2 : 1;
                }
                i = Math.min(n, j + 1);
                out.append(c).append(c);
            } else {
                out.append(c);
                i++;
            }
        }
        return out.toString();
    }

    // ---------------------------------------------------------------- the checker itself

    @Test
    void theCheckerSeesImportsStaticImportsAndQualifiedNames() {
        String src = "package io.github.conaim.core;\n"
                + "import io.github.conaim.sim.World;\n"
                + "import static io.github.conaim.experiment.Runner.run;\n"
                + "import io.github.conaim.core.io.AtomicFiles;\n"
                + "class X { Object o = new io.github.conaim.app.cli.ConaimCli(); }\n";
        assertEquals(Set.of("sim", "experiment", "core", "app"), references(src));
        assertTrue(!allowed("core", "sim") && !allowed("core", "app") && allowed("core", "core"));
    }

    @Test
    void theCheckerIgnoresCommentsAndStrings() {
        String src = "package io.github.conaim.core;\n"
                + "/** See {@link io.github.conaim.sim.World}. */\n"
                + "// io.github.conaim.app.cli\n"
                + "class X { String s = \"io.github.conaim.experiment\"; char q = '\"'; "
                + "String t = \"\"\"\n io.github.conaim.learning\n\"\"\"; }\n";
        assertEquals(Set.of(), references(src));
    }

    @Test
    void theRulesFollowTheLayering() {
        assertTrue(!allowed("sensory", "sim") && !allowed("sensory", "experiment") && !allowed("sensory", "app"));
        assertTrue(!allowed("attention", "sim") && !allowed("attention", "experiment") && !allowed("attention", "app"));
        assertTrue(!allowed("sensory", "attention"), "sensory is below attention");
        assertTrue(!allowed("robot", "sim"), "sim implements robot, not the other way");
        assertTrue(!allowed("learning", "behavior"), "behaviours read the learner's action, not the other way");
        assertTrue(!allowed("agent", "experiment") && !allowed("piaget", "experiment"), "experiments use agents");
        assertTrue(allowed("attention", "sensory") && allowed("sim", "robot") && allowed("app", "sim"));
        assertTrue(allowed("somenewpackage", "app"), "unmapped packages are free");
        assertTrue(!allowed("core", "somenewpackage"), "but mapped ones may not use them");
    }

    @Test
    void theCoppeliaSimBodyIsALibraryPackageBesideTheWorld() {
        assertTrue(allowed("coppelia", "robot") && allowed("coppelia", "sim") && allowed("app", "coppelia"));
        assertTrue(!allowed("coppelia", "app") && !allowed("coppelia", "experiment") && !allowed("coppelia", "agent"),
                "a body knows neither the application nor the minds and runs that drive it");
        assertTrue(!allowed("experiment", "coppelia") && !allowed("agent", "coppelia") && !allowed("sim", "coppelia"),
                "runs get the body through robot.SimulatedBody, from the command line");
    }

    @Test
    void theLibraryNeverUsesTheApplication() {
        for (String pkg : ALLOWED.keySet()) {
            if (!pkg.equals("app")) {
                assertTrue(!allowed(pkg, "app"), pkg + " must not use app");
            }
        }
    }

    @Test
    void noTwoPackagesMayUseEachOther() {
        List<String> both = new ArrayList<>();
        for (Map.Entry<String, Set<String>> e : ALLOWED.entrySet()) {
            for (String used : e.getValue()) {
                if (ALLOWED.getOrDefault(used, Set.of()).contains(e.getKey())) {
                    both.add(e.getKey() + " <-> " + used);
                }
            }
        }
        assertEquals(List.of(), both);
    }

    @Test
    void everyPackageOfTheLibraryIsMapped() throws IOException {
        Set<String> found = new TreeSet<>();
        try (Stream<Path> dirs = Files.list(SOURCES)) {
            dirs.filter(Files::isDirectory).forEach(d -> found.add(d.getFileName().toString()));
        }
        found.removeAll(ALLOWED.keySet());
        assertEquals(Set.of(), found, "top-level packages missing from the map");
    }
}

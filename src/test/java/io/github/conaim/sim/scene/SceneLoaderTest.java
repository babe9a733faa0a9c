package io.github.conaim.sim.scene;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;

/** Scene files: the standard scenes, and one test per validation error (file, JSON path, problem). */
class SceneLoaderTest {

    private final SceneLoader loader = new SceneLoader();

    /** A valid scene; the tests break one thing at a time. */
    private static final String VALID = """
            {
              "name": "t",
              "walls": [{"from": [-3, -3], "to": [3, -3]}, {"from": [3, -3], "to": [3, 3]},
                        {"from": [3, 3], "to": [-3, 3]}, {"from": [-3, 3], "to": [-3, -3]}],
              "obstacles": [{"type": "box", "pose": [1, 1, 0.2], "size": [0.5, 0.4], "colour": "#ff0000"},
                            {"type": "cylinder", "pose": [-1, 1], "radius": 0.2}],
              "robots": [{"name": "a", "controller": "attentive"}],
              "startRegions": [{"min": [-2.5, -2.5], "max": [2.5, 2.5]}]
            }
            """;

    private SceneException fails(String json) {
        return assertThrows(SceneException.class, () -> loader.parse(json, "bad.json"));
    }

    private static void says(SceneException e, String path, String problem) {
        assertEquals("bad.json", e.source());
        assertEquals(path, e.path(), e.getMessage());
        assertTrue(e.problem().contains(problem), "problem should mention \"" + problem + "\": " + e.getMessage());
        assertTrue(e.getMessage().startsWith("bad.json: " + path + ": "), e.getMessage());
    }

    @Test
    void theValidSceneLoads() {
        Scene s = loader.parse(VALID, "ok.json");
        assertEquals("t", s.name());
        assertEquals(4, s.walls().size());
        assertEquals(2, s.obstacles().size());
        assertEquals(0xff0000, s.obstacles().get(0).rgb());
        assertEquals(WorldSettings.DEFAULT, s.world());
        assertEquals(RobotRole.ATTENTIVE, s.attentive().role());
        assertTrue(s.attentive().pose().isEmpty());
    }

    @Test
    void theStandardScenesAreTheFilesOfTheScenesFolder() throws java.io.IOException {
        java.util.Set<String> files;
        try (java.util.stream.Stream<Path> l = java.nio.file.Files.list(Path.of("scenes"))) {
            files = l.map(p -> p.getFileName().toString()).filter(n -> n.endsWith(".json"))
                    .map(n -> n.substring(0, n.length() - 5)).collect(java.util.stream.Collectors.toSet());
        }
        assertEquals(files, java.util.Set.copyOf(SceneLoader.standardNames()));
        assertEquals(SceneLoader.STANDARD_NAMES, String.join(", ", SceneLoader.standardNames()));
    }

    @Test
    void anUnknownSceneNameIsAnErrorNamingTheStandardScenes() {
        SceneException e = assertThrows(SceneException.class, () -> loader.resolve("nowhere"));
        assertTrue(e.getMessage().contains(SceneLoader.STANDARD_NAMES), e.getMessage());
        SceneException s = assertThrows(SceneException.class, () -> loader.loadStandard("nowhere"));
        assertTrue(s.getMessage().contains(SceneLoader.STANDARD_NAMES), s.getMessage());
    }

    @ParameterizedTest
    @org.junit.jupiter.params.provider.MethodSource("io.github.conaim.sim.scene.SceneLoader#standardNames")
    void theStandardScenesLoadFromTheClasspathAndMatchTheRepositoryFiles(String name) {
        Scene fromJar = loader.loadStandard(name);
        Scene fromFile = loader.load(Path.of("scenes", name + ".json"));
        assertEquals("classpath:scenes/" + name + ".json", fromJar.source());
        assertEquals(fromFile.withWorld(fromFile.world()).walls(), fromJar.walls());
        assertEquals(fromFile.obstacles(), fromJar.obstacles());
        assertEquals(fromFile.robots(), fromJar.robots());
        assertEquals(name, fromJar.name());
        assertEquals(fromJar.walls(), loader.resolve(name).walls());
        assertEquals(fromJar.walls(), loader.resolve(name + ".json").walls());
    }

    @Test
    void theStandardScenesHaveWhatTheExperimentsNeed() {
        Scene st = loader.loadStandard("static");
        assertEquals(1, st.robots().size());
        assertTrue(st.obstacles().stream().anyMatch(o -> o instanceof Obstacle.Box));
        assertTrue(st.obstacles().stream().anyMatch(o -> o instanceof Obstacle.Cylinder));
        assertTrue(st.obstacles().stream().map(Obstacle::rgb).distinct().count() >= 5, "different colours");
        double[] b = st.bounds();
        assertEquals(6.0, b[2] - b[0], 0.5);
        assertEquals(6.0, b[3] - b[1], 0.5);
        Scene dyn = loader.loadStandard("dynamic");
        assertEquals(st.obstacles(), dyn.obstacles());
        assertEquals(RobotRole.BRAITENBERG, dyn.robots().get(1).role());
        Scene val = loader.loadStandard("validation");
        assertTrue(val.attentive().fixed());
        assertEquals(0.0, val.attentive().pose().get().x());
        assertEquals(0.0, val.attentive().pose().get().y());
        assertTrue(val.robots().stream().anyMatch(r -> r.role() == RobotRole.BRAITENBERG));
    }

    @Test
    void unknownField() {
        says(fails(VALID.replace("\"name\": \"t\",", "\"name\": \"t\", \"gravity\": 9.8,")), "$.gravity", "unknown field");
        says(fails(VALID.replace("\"colour\": \"#ff0000\"", "\"color\": \"#ff0000\"")), "$.obstacles[0].color",
                "unknown field \"color\"");
    }

    @Test
    void missingField() {
        says(fails(VALID.replace(", \"size\": [0.5, 0.4]", "")), "$.obstacles[0].size", "missing required field");
        says(fails(VALID.replace("\"name\": \"t\",", "")), "$.name", "missing required field");
        says(fails(VALID.replace("{\"from\": [3, -3], \"to\": [3, 3]}", "{\"from\": [3, -3]}")), "$.walls[1].to",
                "missing required field");
    }

    @Test
    void nonPositiveSize() {
        says(fails(VALID.replace("[0.5, 0.4]", "[0.5, -0.4]")), "$.obstacles[0].size[1]", "non-positive size");
        says(fails(VALID.replace("\"radius\": 0.2", "\"radius\": 0")), "$.obstacles[1].radius", "non-positive size");
        says(fails(VALID.replace("\"max\": [2.5, 2.5]", "\"max\": [-2.5, 2.5]")), "$.startRegions[0]",
                "non-positive size");
    }

    @Test
    void notANumber() {
        says(fails(VALID.replace("\"pose\": [1, 1, 0.2]", "\"pose\": [NaN, 1, 0.2]")), "$.obstacles[0].pose[0]",
                "finite number, got NaN");
        says(fails(VALID.replace("\"radius\": 0.2", "\"radius\": Infinity")), "$.obstacles[1].radius",
                "finite number, got Infinity");
        says(fails(VALID.replace("\"radius\": 0.2", "\"radius\": \"0.2\"")), "$.obstacles[1].radius",
                "expected a number, got a string");
    }

    @Test
    void startRegionInsideAWall() {
        says(fails(VALID.replace("\"max\": [2.5, 2.5]", "\"max\": [3.5, 2.5]")), "$.startRegions[0]",
                "crosses wall $.walls[1]");
    }

    @Test
    void robotOverlappingAnObstacle() {
        String json = VALID.replace("{\"name\": \"a\", \"controller\": \"attentive\"}",
                "{\"name\": \"a\", \"controller\": \"attentive\", \"pose\": [1.3, 1.0, 0]}");
        says(fails(json), "$.robots[0].pose", "overlaps obstacle $.obstacles[0]");
    }

    @Test
    void robotOverlappingAWallOrAnotherRobot() {
        says(fails(VALID.replace("{\"name\": \"a\", \"controller\": \"attentive\"}",
                "{\"name\": \"a\", \"controller\": \"attentive\", \"pose\": [2.9, 0, 0]}")), "$.robots[0].pose",
                "overlaps wall $.walls[1]");
        says(fails(VALID.replace("{\"name\": \"a\", \"controller\": \"attentive\"}",
                "{\"name\": \"a\", \"controller\": \"attentive\", \"pose\": [0, 0, 0]},"
                        + " {\"name\": \"b\", \"controller\": \"braitenberg\", \"pose\": [0.3, 0, 0]}")),
                "$.robots[1].pose", "overlaps robot \"a\"");
    }

    @Test
    void otherStructuralErrors() {
        says(fails("{ \"name\": \"t\", "), "$", "malformed JSON at line");
        says(fails(VALID.replace("\"walls\": [", "\"walls\": {\"x\": [").replace("[-3, 3], \"to\": [-3, -3]}],",
                "[-3, 3], \"to\": [-3, -3]}]},")), "$.walls", "expected an array");
        says(fails(VALID.replace("\"controller\": \"attentive\"", "\"controller\": \"pilot\"")),
                "$.robots[0].controller", "unknown controller");
        says(fails(VALID.replace("\"controller\": \"attentive\"", "\"controller\": \"braitenberg\"")), "$.robots",
                "exactly one robot with \"controller\": \"attentive\"");
        says(fails(VALID.replace("\"type\": \"cylinder\"", "\"type\": \"sphere\"")), "$.obstacles[1].type",
                "unknown obstacle type");
        says(fails(VALID.replace("#ff0000", "red")), "$.obstacles[0].colour", "#rrggbb");
        says(fails(VALID.replace(",\n  \"startRegions\": [{\"min\": [-2.5, -2.5], \"max\": [2.5, 2.5]}]", "")),
                "$.robots[0].pose", "needs at least one entry in $.startRegions");
        says(fails(VALID.replace("{\"type\": \"cylinder\", \"pose\": [-1, 1], \"radius\": 0.2}",
                "{\"type\": \"polygon\", \"pose\": [-1, 1], \"vertices\": [[0, 0], [1, 0], [0.2, 0.2], [0, 1]]}")),
                "$.obstacles[1].vertices", "not convex");
        says(fails(VALID.replace("{\"from\": [3, -3], \"to\": [3, 3]}", "{\"from\": [3, 3], \"to\": [3, 3]}")),
                "$.walls[1]", "zero length");
    }

    @Test
    void clockwisePolygonsAreAccepted() {
        Scene s = loader.parse(VALID.replace("{\"type\": \"cylinder\", \"pose\": [-1, 1], \"radius\": 0.2}",
                "{\"type\": \"polygon\", \"pose\": [-1, 1], \"vertices\": [[0, 0], [0, 0.3], [0.3, 0]]}"), "cw.json");
        double[][] v = ((Obstacle.Polygon) s.obstacles().get(1)).vertices();
        double area2 = 0;
        for (int i = 0; i < v.length; i++) {
            double[] a = v[i];
            double[] b = v[(i + 1) % v.length];
            area2 += a[0] * b[1] - b[0] * a[1];
        }
        assertTrue(area2 > 0, "stored counter-clockwise");
    }

    @Test
    void missingFilesNameTheFile(@TempDir Path dir) throws Exception {
        Path missing = dir.resolve("nope.json");
        SceneException e = assertThrows(SceneException.class, () -> loader.load(missing));
        assertEquals(missing.toString(), e.source());
        assertTrue(e.getMessage().contains("file not found"));
        assertThrows(SceneException.class, () -> loader.resolve("no-such-scene"));
        Path bad = dir.resolve("bad.json");
        Files.writeString(bad, VALID.replace("[0.5, 0.4]", "[0.5, 0]"));
        SceneException e2 = assertThrows(SceneException.class, () -> loader.resolve(bad.toString()));
        assertEquals(bad + ": $.obstacles[0].size[1]: non-positive size: must be > 0, got 0.0", e2.getMessage());
        assertTrue(e2 instanceof IllegalArgumentException, "the CLI maps it to exit code 2");
    }
}

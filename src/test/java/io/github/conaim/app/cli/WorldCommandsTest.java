package io.github.conaim.app.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code conaim sense}, {@code conaim bench world} and {@code conaim view} from the command line. */
class WorldCommandsTest {

    private static CliRun run(String... args) {
        return CliRun.of(args);
    }

    @Test
    void senseprintsOneJsonObjectWithTheReadings(@TempDir Path dir) throws Exception {
        Path png = dir.resolve("frame.png");
        CliRun r = run("sense", "static", "--pose", "0,0,0", "--png", png.toString());
        assertEquals(0, r.exit(), r.err());
        JsonNode n = new ObjectMapper().readTree(r.out());
        List<String> keys = new ArrayList<>();
        n.fieldNames().forEachRemaining(keys::add);
        assertEquals(List.of("sonar", "laser", "pose", "collision"), keys);
        assertEquals(8, n.get("sonar").size());
        assertEquals(180, n.get("laser").size());
        assertEquals(0.0, n.get("pose").get(2).asDouble());
        assertFalse(n.get("collision").asBoolean());
        // Ray 0 (89.5°) from the centre meets the top wall y = 3 first: 3/cos(0.5°).
        assertEquals(3 / Math.cos(Math.toRadians(0.5)), n.get("laser").get(0).asDouble(), 1e-9);
        // Ray 179 (−89.5°) meets the top face y = −2.275 of the purple box.
        assertEquals(2.275 / Math.cos(Math.toRadians(0.5)), n.get("laser").get(179).asDouble(), 1e-9);
        assertTrue(Files.size(png) > 1000);
        assertEquals("wrote " + png + " and " + dir.resolve("frame.svg"), r.err().trim());
        assertTrue(Files.size(dir.resolve("frame.svg")) > 1000);
    }

    @Test
    void senseReportsACollisionAndAgreesWithTheReference() throws Exception {
        // 0.29 m from the right wall (x = 3) facing it: the front sonars read ~0.05 m < 0.07 m.
        CliRun fast = run("sense", "scenes/static.json", "--pose", "2.74,-0.5,0");
        CliRun ref = run("sense", "scenes/static.json", "--pose", "2.74,-0.5,0", "--reference");
        assertEquals(0, fast.exit(), fast.err());
        JsonNode a = new ObjectMapper().readTree(fast.out());
        JsonNode b = new ObjectMapper().readTree(ref.out());
        assertTrue(a.get("collision").asBoolean());
        for (int i = 0; i < 180; i++) {
            assertEquals(b.get("laser").get(i).asDouble(), a.get("laser").get(i).asDouble(), 1e-9);
        }
    }

    @Test
    void badPosesAndScenesExitWithCodeTwoAndOneClearMessage(@TempDir Path dir) throws Exception {
        CliRun notNumber = run("sense", "static", "--pose", "1,abc,0");
        assertEquals(2, notNumber.exit());
        assertEquals("conaim: --pose: Y is not a number: 'abc'", notNumber.err().trim());

        CliRun tooFew = run("sense", "static", "--pose", "1,2");
        assertEquals(2, tooFew.exit());
        assertTrue(tooFew.err().contains("expected X,Y,YAW"), tooFew.err());

        CliRun inWall = run("sense", "static", "--pose", "2.95,0,0");
        assertEquals(2, inWall.exit());
        assertTrue(inWall.err().contains("overlaps wall $.walls[1]"), inWall.err());

        Path bad = dir.resolve("bad.json");
        Files.writeString(bad, Files.readString(Path.of("scenes/static.json")).replace("\"radius\": 0.25", "\"radius\": NaN"));
        CliRun badScene = run("sense", bad.toString(), "--pose", "0,0,0");
        assertEquals(2, badScene.exit());
        assertEquals("conaim: " + bad + ": $.obstacles[2].radius: must be a finite number, got NaN", badScene.err().trim());
        assertEquals(1, badScene.err().trim().lines().count(), "one message, no stack trace");

        CliRun missing = run("sense", dir.resolve("none.json").toString(), "--pose", "0,0,0");
        assertEquals(2, missing.exit());
        assertTrue(missing.err().contains("file not found"), missing.err());
        assertTrue(!missing.err().contains("$"), "no JSON path for a missing file: " + missing.err());

        CliRun outside = run("sense", "static", "--pose", "100,100,0");
        assertEquals(2, outside.exit(), outside.out());
        assertTrue(outside.err().startsWith("conaim: --pose 100,100,0: outside the scene static, whose walls enclose x in ["),
                outside.err());
        assertEquals(1, outside.err().trim().lines().count());

        CliRun inBox = run("sense", "static", "--pose", "1.6,1.4,0");
        assertEquals(2, inBox.exit(), inBox.out());
        assertTrue(inBox.err().contains("overlaps obstacle $.obstacles[0] \"red box\""), inBox.err());

        CliRun view = run("view", "nosuch");
        assertEquals(2, view.exit());
        assertEquals("conaim: nosuch: no such scene: neither a file nor a standard scene (file not found; standard"
                + " scenes by name: " + io.github.conaim.sim.scene.SceneLoader.STANDARD_NAMES
                + ")", view.err().trim());
    }

    @Test
    void benchWorldPrintsBothPathsAndTheirRatio() throws Exception {
        // Only the output's shape and the readings' agreement are checked here; speed is not tested.
        CliRun r = run("bench", "world", "--seconds", "0.2", "--rounds", "1");
        assertEquals(0, r.exit(), r.err());
        JsonNode n = new ObjectMapper().readTree(r.out());
        assertTrue(n.get("cached").get("cycles").asLong() > 0);
        assertTrue(n.get("baseline").get("cycles").asLong() > 0);
        assertTrue(n.get("ratio").asDouble() > 0);
        assertTrue(n.get("maxReadingDifferenceMetres").asDouble() <= 1e-9);
        assertEquals(2, run("bench", "world", "--seconds", "-1").exit());
    }

    @Test
    void viewRefusesToRunWithoutADisplay() {
        // Tests run headless (surefire sets java.awt.headless=true): the viewer reports failure.
        CliRun r = run("view", "static");
        assertEquals(1, r.exit());
        assertTrue(r.err().contains("no display"), r.err());
        assertEquals(2, run("view", "no-such-scene").exit());
    }
}

package io.github.conaim.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.robot.Pose;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneLoader;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Headless PNG frames: colours where the scene says, the overlays where they belong. */
class WorldRendererTest {

    private static final Scene STATIC = new SceneLoader().loadStandard("static");

    private static int rgbAt(BufferedImage img, WorldRenderer r, double x, double y) {
        double[] p = r.toPixel(x, y);
        return img.getRGB((int) Math.round(p[0]), (int) Math.round(p[1])) & 0xffffff;
    }

    @Test
    void obstaclesWallsAndRobotsAreDrawnInTheirColours() {
        PioneerWorld w = new PioneerWorld(STATIC);
        w.reset(new Pose(0, 0, 0), 0);
        WorldRenderer r = new WorldRenderer(STATIC, 600);
        BufferedImage img = r.render(w, Overlay.NONE);
        assertEquals(600, img.getWidth());
        assertEquals(r.height(), img.getHeight());
        assertEquals(0x1f77b4, rgbAt(img, r, -1.7, -1.2), "blue box centre");
        assertEquals(0x2ca02c, rgbAt(img, r, -1.4, 1.6), "green cylinder centre");
        assertEquals(0x5a5a5a, rgbAt(img, r, 0.0, 3.0), "top wall");
        // Behind the axle, clear of the nose marker: the robot's body colour.
        assertEquals(0x1f4e9c, rgbAt(img, r, -0.15, 0.0), "attentive robot body");
        assertEquals(0xffffff, rgbAt(img, r, 0.7, 2.3), "empty floor");
    }

    @Test
    void laserSonarWinnerAndSalienceOverlays() {
        PioneerWorld w = new PioneerWorld(STATIC);
        w.reset(new Pose(0, 0, 0), 0);
        WorldRenderer r = new WorldRenderer(STATIC, 600);
        BufferedImage plain = r.render(w, Overlay.NONE);
        BufferedImage rays = r.render(w, Overlay.SENSORS);
        // Laser ray 135 points at −45.5°: halfway to its hit it crosses empty floor.
        double h = Math.toRadians(-45.5);
        double d = w.laserReadings()[135] / 2;
        assertEquals(0xffffff, rgbAt(plain, r, d * Math.cos(h), d * Math.sin(h)));
        assertNotEquals(0xffffff, rgbAt(rays, r, d * Math.cos(h), d * Math.sin(h)), "laser ray drawn");
        // Winner 0 points along +90° (sonar 0): an orange arrow above the robot.
        BufferedImage win = r.render(w, Overlay.NONE.withWinner(0).withSalience(new double[] {1, 0, 0, 0, 0, 0, 0, 0.5}));
        assertEquals(0xff8c00, rgbAt(win, r, 0.0, 0.6), "winner arrow");
        int orange = 0;
        for (int x = 0; x < win.getWidth(); x++) {
            for (int y = win.getHeight() - 90; y < win.getHeight(); y++) {
                orange += (win.getRGB(x, y) & 0xffffff) == 0xff8c00 ? 1 : 0;
            }
        }
        assertTrue(orange > 100, "the winner's salience bar is orange: " + orange + " pixels");
    }

    @Test
    void aTrajectoryOverTheSceneAndAnAtomicPng(@TempDir Path dir) throws Exception {
        List<Pose> path = new ArrayList<>();
        for (int i = 0; i <= 40; i++) {
            path.add(new Pose(-2 + 0.1 * i, -0.5, 0));
        }
        WorldRenderer r = new WorldRenderer(STATIC, 500);
        BufferedImage img = r.renderScene(STATIC, Overlay.NONE.withTrajectory(path).withCaption("trajectory"));
        assertEquals(0x285ac8, rgbAt(img, r, -1.0, -0.5), "the path's blue");
        assertEquals(0x009600, rgbAt(img, r, -2.0, -0.5), "the start marker");
        Path png = dir.resolve("out/frame.png");
        WorldRenderer.writePng(img, png);
        BufferedImage back = ImageIO.read(png.toFile());
        assertEquals(img.getWidth(), back.getWidth());
        assertEquals(img.getRGB(100, 100), back.getRGB(100, 100));
        try (var files = Files.list(png.getParent())) {
            assertEquals(1, files.count(), "no temporary file left behind");
        }
    }
}

package io.github.conaim.app.report;

import io.github.conaim.experiment.*;

import io.github.conaim.experiment.TimedPose;
import io.github.conaim.sim.render.Overlay;
import io.github.conaim.sim.render.WorldRenderer;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneLoader;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.List;

/**
 * Draws test trajectories over the scene they ran in, with the sim package's renderer: walls and
 * objects in their colours, each run's path in its own colour, a circle at its start and a cross
 * at its end. Registered for {@link TrajectoryRenderer#discover()}.
 */
public final class SceneTrajectoryRenderer implements TrajectoryRenderer {

    /** Image width, px. */
    public static final int WIDTH = 700;

    private static final Color[] RUN_COLOURS = {new Color(0x1f77b4), new Color(0xd62728), new Color(0x2ca02c),
        new Color(0x9467bd), new Color(0xff7f0e)};

    @Override
    public void render(String sceneName, List<List<TimedPose>> runs, Path png) {
        Scene scene = new SceneLoader().loadStandard(sceneName);
        WorldRenderer r = new WorldRenderer(scene, WIDTH);
        BufferedImage img = r.renderScene(scene, Overlay.NONE.withCaption(sceneName + " scene: test trajectories"));
        Graphics2D g = img.createGraphics();
        try {
            g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            for (int k = 0; k < runs.size(); k++) {
                List<TimedPose> run = runs.get(k);
                if (run.isEmpty()) {
                    continue;
                }
                g.setColor(RUN_COLOURS[k % RUN_COLOURS.length]);
                g.setStroke(new BasicStroke(2f));
                Path2D.Double path = new Path2D.Double();
                for (int i = 0; i < run.size(); i++) {
                    double[] p = r.toPixel(run.get(i).pose().x(), run.get(i).pose().y());
                    if (i == 0) {
                        path.moveTo(p[0], p[1]);
                    } else {
                        path.lineTo(p[0], p[1]);
                    }
                }
                g.draw(path);
                double[] s = r.toPixel(run.get(0).pose().x(), run.get(0).pose().y());
                g.draw(new Ellipse2D.Double(s[0] - 6, s[1] - 6, 12, 12));
                double[] e = r.toPixel(run.get(run.size() - 1).pose().x(), run.get(run.size() - 1).pose().y());
                g.draw(new Line2D.Double(e[0] - 6, e[1] - 6, e[0] + 6, e[1] + 6));
                g.draw(new Line2D.Double(e[0] - 6, e[1] + 6, e[0] + 6, e[1] - 6));
                // legend at the right of the bottom strip, clear of the renderer's own strip label
                g.drawString("test run " + k + " (" + (run.size() - 1) + " actions)", img.getWidth() - 200,
                        img.getHeight() - 12 - 16 * (runs.size() - 1 - k));
            }
        } finally {
            g.dispose();
        }
        WorldRenderer.writePng(img, png);
    }
}

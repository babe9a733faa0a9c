package io.github.conaim.sim;

import io.github.conaim.core.io.AtomicFiles;
import io.github.conaim.robot.Pose;
import io.github.conaim.sim.scene.Obstacle;
import io.github.conaim.sim.scene.RobotSpec;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.Wall;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.Shape;
import java.awt.geom.AffineTransform;
import java.awt.geom.Arc2D;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;

/**
 * Draws a scene top-down with Java2D: walls, obstacles in their colours, robots, the attentive
 * robot's laser rays and sonar cones, the attention winner's direction, a salience bar strip and a
 * trajectory. Works headless ({@code java.awt.headless=true}); the live viewer paints with the same
 * code. World x runs right and y up; 1 m is {@link #scale()} pixels.
 */
public final class WorldRenderer {

    private static final int MARGIN = 24;
    private static final int STRIP = 90;
    private static final Color LASER = new Color(220, 40, 40, 70);
    private static final Color LASER_HIT = new Color(200, 0, 0, 200);
    private static final Color SONAR = new Color(30, 160, 60, 60);
    private static final Color SONAR_EDGE = new Color(20, 120, 40, 160);
    private static final Color WINNER = new Color(255, 140, 0);
    private static final Color TRAJECTORY = new Color(40, 90, 200);

    private final double minX;
    private final double minY;
    private final double maxX;
    private final double maxY;
    private final double scale;
    private final int width;
    private final int height;

    /**
     * @param scene       the scene whose bounds fix the view
     * @param widthPixels the image width; the height follows the scene's aspect ratio
     */
    public WorldRenderer(Scene scene, int widthPixels) {
        double[] b = scene.bounds();
        double pad = 0.3;
        this.minX = b[0] - pad;
        this.minY = b[1] - pad;
        this.maxX = b[2] + pad;
        this.maxY = b[3] + pad;
        this.width = Math.max(200, widthPixels);
        this.scale = (width - 2.0 * MARGIN) / (maxX - minX);
        this.height = (int) Math.ceil((maxY - minY) * scale) + 2 * MARGIN + STRIP;
    }

    /** @return pixels per metre */
    public double scale() {
        return scale;
    }

    /** @return the image width in pixels */
    public int width() {
        return width;
    }

    /** @return the image height in pixels, including the salience strip */
    public int height() {
        return height;
    }

    /** @return the current state of {@code world} drawn with {@code overlay} */
    public BufferedImage render(PioneerWorld world, Overlay overlay) {
        BufferedImage img = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        try {
            paint(g, world, overlay);
        } finally {
            g.dispose();
        }
        return img;
    }

    /**
     * @return the scene with its robots at their scene poses (robots without one are not drawn)
     *         and {@code overlay}'s trajectory, winner and salience
     */
    public BufferedImage renderScene(Scene scene, Overlay overlay) {
        BufferedImage img = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        try {
            background(g);
            sceneGeometry(g, scene);
            trajectory(g, overlay.trajectory());
            for (RobotSpec r : scene.robots()) {
                r.pose().ifPresent(p -> robot(g, PioneerModel.P3DX, p, new Color(r.rgb())));
            }
            List<Pose> path = overlay.trajectory();
            if (!path.isEmpty()) {
                Pose last = path.get(path.size() - 1);
                robot(g, PioneerModel.P3DX, last, new Color(scene.attentive().rgb()));
                if (overlay.winner() >= 0) {
                    winner(g, PioneerModel.P3DX, last, overlay.winner());
                }
            }
            strip(g, overlay.salience(), overlay.winner());
            caption(g, overlay.caption().isEmpty() ? scene.name() : overlay.caption());
        } finally {
            g.dispose();
        }
        return img;
    }

    /** Paints {@code world} into {@code g} (an image of {@link #width()} × {@link #height()}). */
    public void paint(Graphics2D g, PioneerWorld world, Overlay overlay) {
        background(g);
        sceneGeometry(g, world.scene());
        trajectory(g, overlay.trajectory());
        Pioneer a = world.attentive();
        if (overlay.laserRays()) {
            laser(g, a);
        }
        if (overlay.sonarCones()) {
            for (Pioneer p : world.robots()) {
                sonar(g, p);
            }
        }
        for (Pioneer p : world.robots()) {
            robot(g, p.model(), p.pose(), new Color(p.rgb()));
        }
        if (overlay.winner() >= 0) {
            winner(g, a.model(), a.pose(), overlay.winner());
        }
        strip(g, overlay.salience(), overlay.winner());
        String text = overlay.caption().isEmpty()
                ? world.scene().name() + "  t = " + world.timeMs() / 1000.0 + " s"
                        + (world.isCollided() ? "  COLLIDED" : "")
                : overlay.caption();
        caption(g, text);
    }

    /**
     * Writes an image as PNG atomically (temporary file, then rename).
     *
     * @throws java.io.UncheckedIOException naming the file if it cannot be written
     */
    public static void writePng(BufferedImage image, Path file) {
        AtomicFiles.write(file, out -> {
            if (!ImageIO.write(image, "png", out)) {
                throw new java.io.IOException("no PNG writer available");
            }
        });
    }

    /** @return the pixel {x, y} where world point (x, y) is drawn */
    public double[] toPixel(double x, double y) {
        return new double[] {px(x), py(y)};
    }

    // ---- drawing -----------------------------------------------------------------------------

    private double px(double x) {
        return MARGIN + (x - minX) * scale;
    }

    private double py(double y) {
        return MARGIN + (maxY - y) * scale;
    }

    /** The world-to-pixel transform (y flipped). */
    private AffineTransform toPixels() {
        AffineTransform t = new AffineTransform();
        t.translate(MARGIN - minX * scale, MARGIN + maxY * scale);
        t.scale(scale, -scale);
        return t;
    }

    private void background(Graphics2D g) {
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_STROKE_CONTROL, RenderingHints.VALUE_STROKE_PURE);
        g.setColor(Color.WHITE);
        g.fillRect(0, 0, width, height);
        g.setColor(new Color(235, 235, 235));
        g.setStroke(new BasicStroke(1f));
        for (double x = Math.ceil(minX); x <= maxX; x += 1.0) {
            g.draw(new Line2D.Double(px(x), py(minY), px(x), py(maxY)));
        }
        for (double y = Math.ceil(minY); y <= maxY; y += 1.0) {
            g.draw(new Line2D.Double(px(minX), py(y), px(maxX), py(y)));
        }
    }

    private void sceneGeometry(Graphics2D g, Scene scene) {
        AffineTransform w = toPixels();
        for (Obstacle o : scene.obstacles()) {
            Shape s = w.createTransformedShape(obstacleShape(o));
            Color c = new Color(o.rgb());
            g.setColor(c);
            g.fill(s);
            g.setColor(c.darker());
            g.setStroke(new BasicStroke(1.5f));
            g.draw(s);
        }
        g.setStroke(new BasicStroke((float) Math.max(3.0, 0.05 * scale), BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        for (Wall wall : scene.walls()) {
            g.setColor(new Color(wall.rgb()));
            g.draw(new Line2D.Double(px(wall.x1()), py(wall.y1()), px(wall.x2()), py(wall.y2())));
        }
    }

    private static Shape obstacleShape(Obstacle o) {
        if (o instanceof Obstacle.Cylinder c) {
            return new Ellipse2D.Double(c.x() - c.radius(), c.y() - c.radius(), 2 * c.radius(), 2 * c.radius());
        }
        AffineTransform t = new AffineTransform();
        t.translate(o.x(), o.y());
        if (o instanceof Obstacle.Box b) {
            t.rotate(b.yaw());
            return t.createTransformedShape(new Rectangle2D.Double(-b.width() / 2, -b.height() / 2, b.width(), b.height()));
        }
        Obstacle.Polygon p = (Obstacle.Polygon) o;
        t.rotate(p.yaw());
        Path2D.Double path = new Path2D.Double();
        double[][] v = p.vertices();
        path.moveTo(v[0][0], v[0][1]);
        for (int i = 1; i < v.length; i++) {
            path.lineTo(v[i][0], v[i][1]);
        }
        path.closePath();
        return t.createTransformedShape(path);
    }

    private void robot(Graphics2D g, PioneerModel m, Pose pose, Color colour) {
        AffineTransform t = toPixels();
        t.translate(pose.x(), pose.y());
        t.rotate(pose.yaw());
        double l = m.bodyLength();
        double w = m.bodyWidth();
        Shape body = t.createTransformedShape(new Rectangle2D.Double(-l / 2, -w / 2, l, w));
        g.setColor(colour);
        g.fill(body);
        g.setColor(colour.darker().darker());
        g.setStroke(new BasicStroke(1.5f));
        g.draw(body);
        // Wheels on the axle, then a nose triangle pointing forward.
        g.setColor(new Color(30, 30, 30));
        double wr = m.wheelRadius();
        double half = m.track() / 2;
        g.fill(t.createTransformedShape(new Rectangle2D.Double(-wr, half - 0.02, 2 * wr, 0.04)));
        g.fill(t.createTransformedShape(new Rectangle2D.Double(-wr, -half - 0.02, 2 * wr, 0.04)));
        Path2D.Double nose = new Path2D.Double();
        nose.moveTo(l / 2 - 0.02, 0);
        nose.lineTo(l / 2 - 0.14, 0.07);
        nose.lineTo(l / 2 - 0.14, -0.07);
        nose.closePath();
        g.setColor(Color.WHITE);
        g.fill(t.createTransformedShape(nose));
    }

    private void laser(Graphics2D g, Pioneer a) {
        RayFan fan = a.laserFan();
        double[] r = a.laser();
        g.setStroke(new BasicStroke(1f));
        for (int i = 0; i < fan.size(); i++) {
            double x0 = fan.originX(i);
            double y0 = fan.originY(i);
            double x1 = x0 + fan.directionX(i) * r[i];
            double y1 = y0 + fan.directionY(i) * r[i];
            g.setColor(LASER);
            g.draw(new Line2D.Double(px(x0), py(y0), px(x1), py(y1)));
            if (r[i] < fan.range()) {
                g.setColor(LASER_HIT);
                g.fill(new Ellipse2D.Double(px(x1) - 1.5, py(y1) - 1.5, 3, 3));
            }
        }
    }

    private void sonar(Graphics2D g, Pioneer p) {
        PioneerModel m = p.model();
        Pose pose = p.pose();
        double[] reading = p.sonar();
        double c = Math.cos(pose.yaw());
        double s = Math.sin(pose.yaw());
        double[] sx = m.sonarX();
        double[] sy = m.sonarY();
        double cone = m.sonarConeDeg();
        g.setStroke(new BasicStroke(1f));
        for (int i = 0; i < m.sonarCount(); i++) {
            double ox = pose.x() + c * sx[i] - s * sy[i];
            double oy = pose.y() + s * sx[i] + c * sy[i];
            double r = reading[i] * scale;
            double heading = Math.toDegrees(pose.yaw() + m.sonarHeading(i));
            // Arc2D angles run counter-clockwise as seen on screen, which is the world frame (y up).
            Arc2D.Double arc = new Arc2D.Double(px(ox) - r, py(oy) - r, 2 * r, 2 * r, heading - cone / 2, cone, Arc2D.PIE);
            g.setColor(SONAR);
            g.fill(arc);
            g.setColor(SONAR_EDGE);
            g.draw(arc);
        }
    }

    private void winner(Graphics2D g, PioneerModel m, Pose pose, int index) {
        if (index >= m.sonarCount()) {
            return;
        }
        double dir = pose.yaw() + m.sonarHeading(index);
        double len = 0.9;
        double x1 = pose.x() + len * Math.cos(dir);
        double y1 = pose.y() + len * Math.sin(dir);
        g.setColor(WINNER);
        g.setStroke(new BasicStroke(4f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.draw(new Line2D.Double(px(pose.x()), py(pose.y()), px(x1), py(y1)));
        double head = 0.15;
        Path2D.Double tip = new Path2D.Double();
        tip.moveTo(px(x1 + head * 0.6 * Math.cos(dir)), py(y1 + head * 0.6 * Math.sin(dir)));
        tip.lineTo(px(x1 + head * Math.cos(dir + 2.5)), py(y1 + head * Math.sin(dir + 2.5)));
        tip.lineTo(px(x1 + head * Math.cos(dir - 2.5)), py(y1 + head * Math.sin(dir - 2.5)));
        tip.closePath();
        g.fill(tip);
        g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, 13));
        g.drawString("winner " + index, (float) px(x1) + 6, (float) py(y1) - 6);
    }

    private void trajectory(Graphics2D g, List<Pose> path) {
        if (path.isEmpty()) {
            return;
        }
        Path2D.Double line = new Path2D.Double();
        line.moveTo(px(path.get(0).x()), py(path.get(0).y()));
        for (Pose p : path) {
            line.lineTo(px(p.x()), py(p.y()));
        }
        g.setColor(TRAJECTORY);
        g.setStroke(new BasicStroke(2f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.draw(line);
        Pose start = path.get(0);
        g.setColor(new Color(0, 150, 0));
        g.fill(new Ellipse2D.Double(px(start.x()) - 6, py(start.y()) - 6, 12, 12));
    }

    /** The salience bar strip below the arena; sonar index 0 (leftmost) is drawn on the left. */
    private void strip(Graphics2D g, double[] salience, int winner) {
        int top = height - STRIP + 8;
        int bottom = height - 20;
        g.setColor(new Color(248, 248, 248));
        g.fillRect(0, height - STRIP, width, STRIP);
        g.setColor(Color.DARK_GRAY);
        g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 12));
        if (salience == null) {
            g.drawString("salience: not available", MARGIN, bottom);
            return;
        }
        g.drawString("salience", MARGIN, top + 4);
        double max = 0;
        for (double v : salience) {
            max = Math.max(max, Math.abs(v));
        }
        int n = salience.length;
        int x0 = MARGIN + 70;
        double slot = (width - x0 - MARGIN) / (double) n;
        for (int i = 0; i < n; i++) {
            double h = max > 0 ? Math.abs(salience[i]) / max * (bottom - top) : 0;
            int x = (int) (x0 + i * slot + slot * 0.15);
            int w = (int) (slot * 0.7);
            g.setColor(i == winner ? WINNER : new Color(90, 120, 170));
            g.fillRect(x, (int) (bottom - h), w, (int) Math.ceil(h));
            g.setColor(Color.DARK_GRAY);
            g.drawString(String.format(java.util.Locale.ROOT, "%d: %.3f", i, salience[i]), x, bottom + 14);
        }
    }

    private void caption(Graphics2D g, String text) {
        g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, 14));
        g.setColor(Color.BLACK);
        g.drawString(text, MARGIN, 17);
    }
}

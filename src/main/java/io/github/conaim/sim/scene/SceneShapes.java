package io.github.conaim.sim.scene;

import io.github.conaim.robot.Pose;
import org.dyn4j.collision.narrowphase.Gjk;
import org.dyn4j.geometry.Convex;
import org.dyn4j.geometry.Geometry;
import org.dyn4j.geometry.Transform;
import org.dyn4j.geometry.Vector2;

/**
 * The dyn4j shapes of a scene's walls, obstacles and robot footprints, shared by the world builder
 * and the scene validator so both see the same geometry.
 */
public final class SceneShapes {

    private static final Gjk GJK = new Gjk();

    private SceneShapes() {
    }

    /** @return the wall as a segment in world coordinates (use with an identity transform) */
    public static Convex wall(Wall w) {
        return Geometry.createSegment(new Vector2(w.x1(), w.y1()), new Vector2(w.x2(), w.y2()));
    }

    /**
     * @return the obstacle's shape in its own frame (place it with {@link #transform(Obstacle)})
     * @throws IllegalArgumentException if dyn4j rejects a polygon
     */
    public static Convex obstacle(Obstacle o) {
        if (o instanceof Obstacle.Box b) {
            return Geometry.createRectangle(b.width(), b.height());
        } else if (o instanceof Obstacle.Cylinder c) {
            return Geometry.createCircle(c.radius());
        } else {
            double[][] v = ((Obstacle.Polygon) o).vertices();
            Vector2[] pts = new Vector2[v.length];
            for (int i = 0; i < v.length; i++) {
                pts[i] = new Vector2(v[i][0], v[i][1]);
            }
            return new org.dyn4j.geometry.Polygon(pts);
        }
    }

    /** @return the transform that places the obstacle's shape */
    public static Transform transform(Obstacle o) {
        double yaw = 0;
        if (o instanceof Obstacle.Box b) {
            yaw = b.yaw();
        } else if (o instanceof Obstacle.Polygon p) {
            yaw = p.yaw();
        }
        return transform(o.x(), o.y(), yaw);
    }

    /** @return a transform for pose (x, y, yaw) */
    public static Transform transform(double x, double y, double yaw) {
        Transform t = new Transform();
        t.setRotation(yaw);
        t.setTranslation(x, y);
        return t;
    }

    /** @return a transform for {@code pose} */
    public static Transform transform(Pose pose) {
        return transform(pose.x(), pose.y(), pose.yaw());
    }

    /** @return true if the two placed shapes overlap or touch (dyn4j GJK) */
    public static boolean overlap(Convex a, Transform ta, Convex b, Transform tb) {
        return GJK.detect(a, ta, b, tb);
    }
}

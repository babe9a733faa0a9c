package io.github.conaim.coppelia;

import static io.github.conaim.coppelia.SimConstants.COLORCOMPONENT_AMBIENT_DIFFUSE;
import static io.github.conaim.coppelia.SimConstants.HANDLE_ALL;
import static io.github.conaim.coppelia.SimConstants.HANDLE_WORLD;
import static io.github.conaim.coppelia.SimConstants.PRIMITIVESHAPE_CUBOID;
import static io.github.conaim.coppelia.SimConstants.PRIMITIVESHAPE_CYLINDER;
import static io.github.conaim.coppelia.SimConstants.SHAPEINTPARAM_RESPONDABLE;
import static io.github.conaim.coppelia.SimConstants.SHAPEINTPARAM_STATIC;
import static io.github.conaim.coppelia.SimConstants.SPECIALPROPERTY_COLLIDABLE_MEASURABLE_DETECTABLE;

import io.github.conaim.sim.scene.Obstacle;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.Wall;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;

/**
 * Builds one of conaim's JSON scenes in CoppeliaSim's open scene from remote calls: every wall and
 * obstacle as a static, respondable, detectable primitive shape (a wall a cuboid
 * {@value #WALL_THICKNESS} m thick centred on its segment, a box a cuboid, a cylinder a cylinder, a
 * convex polygon a prism mesh), all {@value #HEIGHT} m tall and children of a dummy
 * {@value #ROOT}, then the Pioneer model loaded from its file. Building again first removes what a
 * previous build left (the {@value #ROOT} tree and the robot). The scene's other robots and stimuli
 * are not built: the CoppeliaSim body runs the thesis's static scenes.
 */
final class CoppeliaSceneBuilder {

    /** The dummy every built shape hangs from. */
    static final String ROOT = "conaimScene";
    /** Height of walls and obstacles, m: above the sonars and the laser. */
    static final double HEIGHT = 0.5;
    /** Thickness of a wall, m (conaim's own walls are segments). */
    static final double WALL_THICKNESS = 0.05;

    private final RemoteApi api;

    CoppeliaSceneBuilder(RemoteApi api) {
        this.api = api;
    }

    /**
     * Builds {@code scene} and loads the robot.
     *
     * @param modelFile the model file, or null for the bundled Pioneer under the resources folder
     * @param robotPath the robot's object path; the loaded model is given its last segment as alias
     * @return the handles of the shapes built, in the scene's order (walls, then obstacles)
     */
    List<Long> build(Scene scene, String modelFile, String robotPath) {
        clear(robotPath);
        long root = handle(api.call("sim.createDummy", 0.01), "sim.createDummy");
        api.call("sim.setObjectAlias", root, ROOT);
        List<Long> shapes = new ArrayList<>();
        int k = 0;
        for (Wall w : scene.walls()) {
            double len = Math.hypot(w.x2() - w.x1(), w.y2() - w.y1());
            long h = primitive(PRIMITIVESHAPE_CUBOID, len, WALL_THICKNESS);
            place(h, (w.x1() + w.x2()) / 2, (w.y1() + w.y2()) / 2, Math.atan2(w.y2() - w.y1(), w.x2() - w.x1()));
            shapes.add(finish(h, root, "wall" + k++, w.rgb()));
        }
        k = 0;
        for (Obstacle o : scene.obstacles()) {
            long h;
            if (o instanceof Obstacle.Box b) {
                h = primitive(PRIMITIVESHAPE_CUBOID, b.width(), b.height());
                place(h, b.x(), b.y(), b.yaw());
            } else if (o instanceof Obstacle.Cylinder c) {
                h = primitive(PRIMITIVESHAPE_CYLINDER, 2 * c.radius(), 2 * c.radius());
                place(h, c.x(), c.y(), 0);
            } else {
                h = prism((Obstacle.Polygon) o);
            }
            shapes.add(finish(h, root, "obstacle" + k++, o.rgb()));
        }
        String file = modelFile;
        if (file == null) {
            String resources = String.valueOf(api.call("sim.getStringParam", SimConstants.STRINGPARAM_RESOURCESDIR).get(0));
            file = resources + "/" + CoppeliaSettings.BUNDLED_MODEL;
        }
        long robot = handle(api.call("sim.loadModel", file), "sim.loadModel");
        api.call("sim.setObjectAlias", robot, robotPath.substring(robotPath.lastIndexOf('/') + 1));
        return shapes;
    }

    /** Removes a previous build's shapes and robot, if there are any. */
    private void clear(String robotPath) {
        long old = handle(api.call("sim.getObject", "/" + ROOT, Map.of("noError", true)), "sim.getObject");
        if (old != -1) {
            List<Object> tree = api.call("sim.getObjectsInTree", old, HANDLE_ALL, 0);
            api.call("sim.removeObjects", tree.isEmpty() ? List.of() : tree.get(0));
        }
        long robot = handle(api.call("sim.getObject", robotPath, Map.of("noError", true)), "sim.getObject");
        if (robot != -1) {
            api.call("sim.removeModel", robot);
        }
    }

    private long primitive(int type, double x, double y) {
        return handle(api.call("sim.createPrimitiveShape", type, List.of(x, y, HEIGHT), 0), "sim.createPrimitiveShape");
    }

    private void place(long h, double x, double y, double yaw) {
        api.call("sim.setObjectPosition", h, List.of(x, y, HEIGHT / 2), HANDLE_WORLD);
        api.call("sim.setObjectOrientation", h, List.of(0.0, 0.0, yaw), HANDLE_WORLD);
    }

    /** A convex polygon extruded to {@link #HEIGHT}, its vertices in world coordinates. */
    private long prism(Obstacle.Polygon p) {
        double[][] v = p.vertices();
        int n = v.length;
        List<Double> vertices = new ArrayList<>();
        double c = Math.cos(p.yaw());
        double s = Math.sin(p.yaw());
        for (double z : new double[] {0, HEIGHT}) {
            for (double[] q : v) {
                vertices.add(p.x() + c * q[0] - s * q[1]);
                vertices.add(p.y() + s * q[0] + c * q[1]);
                vertices.add(z);
            }
        }
        List<Integer> indices = new ArrayList<>();
        for (int i = 1; i + 1 < n; i++) { // bottom (facing down) and top fans
            indices.addAll(List.of(0, i + 1, i));
            indices.addAll(List.of(n, n + i, n + i + 1));
        }
        for (int i = 0; i < n; i++) { // sides
            int j = (i + 1) % n;
            indices.addAll(List.of(i, j, n + j));
            indices.addAll(List.of(i, n + j, n + i));
        }
        return handle(api.call("sim.createMeshShape", 0, 0.0, vertices, indices), "sim.createMeshShape");
    }

    private long finish(long h, long root, String alias, int rgb) {
        api.call("sim.setObjectInt32Param", h, SHAPEINTPARAM_STATIC, 1);
        api.call("sim.setObjectInt32Param", h, SHAPEINTPARAM_RESPONDABLE, 1);
        api.call("sim.setObjectSpecialProperty", h, SPECIALPROPERTY_COLLIDABLE_MEASURABLE_DETECTABLE);
        api.call("sim.setShapeColor", h, null, COLORCOMPONENT_AMBIENT_DIFFUSE,
                List.of(((rgb >> 16) & 255) / 255.0, ((rgb >> 8) & 255) / 255.0, (rgb & 255) / 255.0));
        api.call("sim.setObjectAlias", h, alias);
        api.call("sim.setObjectParent", h, root, true);
        return h;
    }

    /** @return the first return value as a handle */
    static long handle(List<Object> ret, String call) {
        if (ret.isEmpty() || !(ret.get(0) instanceof Number n)) {
            throw new CoppeliaException("CoppeliaSim answered " + call + " with " + ret + ", not a handle");
        }
        return n.longValue();
    }
}

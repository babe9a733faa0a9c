package io.github.conaim.sim.scene;

import com.fasterxml.jackson.databind.JsonNode;
import io.github.conaim.core.io.Range;
import io.github.conaim.robot.Pose;
import io.github.conaim.sim.PioneerModel;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.Set;
import org.dyn4j.geometry.Convex;
import org.dyn4j.geometry.Geometry;
import org.dyn4j.geometry.Transform;

/** Walks a scene file's JSON tree into a {@link Scene}, keeping the path of every value for the error messages. */
final class SceneReader extends SceneJsonFields {

    private static final int DEFAULT_WALL_RGB = 0x606060;
    private static final int DEFAULT_OBSTACLE_RGB = 0x9e9e9e;
    private static final int DEFAULT_ATTENTIVE_RGB = 0x1f4e9c;
    private static final int DEFAULT_BRAITENBERG_RGB = 0xc0392b;

    private final PioneerModel model;

    SceneReader(String source, PioneerModel model) {
        super(source);
        this.model = model;
    }

    Scene scene(JsonNode root) {
        if (root == null || root.isMissingNode()) {
            throw error("$", "empty document");
        }
        object(root, "$", List.of("name", "walls", "robots"),
                List.of("description", "world", "obstacles", "startRegions", "movers", "touches", "sounds"));
        String name = string(root.get("name"), "$.name");
        String description = root.has("description") ? string(root.get("description"), "$.description") : "";
        WorldSettings world = root.has("world") ? world(root.get("world"), "$.world") : WorldSettings.DEFAULT;

        List<Wall> walls = new ArrayList<>();
        JsonNode wallsNode = array(root.get("walls"), "$.walls");
        countAtMost(wallsNode, "$.walls", "walls");
        for (int i = 0; i < wallsNode.size(); i++) {
            walls.add(wall(wallsNode.get(i), "$.walls[" + i + "]"));
        }
        List<Obstacle> obstacles = new ArrayList<>();
        if (root.has("obstacles")) {
            JsonNode obs = array(root.get("obstacles"), "$.obstacles");
            countAtMost(obs, "$.obstacles", "obstacles");
            for (int i = 0; i < obs.size(); i++) {
                obstacles.add(obstacle(obs.get(i), "$.obstacles[" + i + "]"));
            }
        }
        List<StartRegion> regions = new ArrayList<>();
        if (root.has("startRegions")) {
            JsonNode rs = array(root.get("startRegions"), "$.startRegions");
            for (int i = 0; i < rs.size(); i++) {
                regions.add(region(rs.get(i), "$.startRegions[" + i + "]"));
            }
        }
        List<RobotSpec> robots = new ArrayList<>();
        JsonNode rob = array(root.get("robots"), "$.robots");
        Set<String> names = new LinkedHashSet<>();
        int attentive = 0;
        for (int i = 0; i < rob.size(); i++) {
            String path = "$.robots[" + i + "]";
            RobotSpec r = robot(rob.get(i), path);
            if (!names.add(r.name())) {
                throw error(path + ".name", "duplicate robot name \"" + r.name() + "\"");
            }
            if (r.role() == RobotRole.ATTENTIVE) {
                attentive++;
            }
            if (r.pose().isEmpty() && regions.isEmpty()) {
                throw error(path + ".pose", "robot \"" + r.name()
                        + "\" has no pose, so the scene needs at least one entry in $.startRegions");
            }
            robots.add(r);
        }
        if (attentive != 1) {
            throw error("$.robots", "need exactly one robot with \"controller\": \"attentive\", found " + attentive);
        }
        checkRegionsClearOfWalls(walls, regions);
        checkRobotsClear(walls, obstacles, robots);
        checkFixedRobotsInside(walls, robots);
        Stimuli stimuli = stimuli(root);
        return new Scene(name, description, source, world, walls, obstacles, robots, regions, stimuli);
    }

    // ---- stimuli (docs/scenes.md "Stimuli") -------------------------------------

    private Stimuli stimuli(JsonNode root) {
        List<MovingObject> movers = new ArrayList<>();
        List<TouchSource> touches = new ArrayList<>();
        List<SoundSource> sounds = new ArrayList<>();
        if (root.has("movers")) {
            JsonNode a = array(root.get("movers"), "$.movers");
            for (int i = 0; i < a.size(); i++) {
                movers.add(mover(a.get(i), "$.movers[" + i + "]"));
            }
        }
        if (root.has("touches")) {
            JsonNode a = array(root.get("touches"), "$.touches");
            for (int i = 0; i < a.size(); i++) {
                touches.add(touch(a.get(i), "$.touches[" + i + "]"));
            }
        }
        if (root.has("sounds")) {
            JsonNode a = array(root.get("sounds"), "$.sounds");
            for (int i = 0; i < a.size(); i++) {
                sounds.add(sound(a.get(i), "$.sounds[" + i + "]"));
            }
        }
        return movers.isEmpty() && touches.isEmpty() && sounds.isEmpty() ? Stimuli.NONE
                : new Stimuli(movers, touches, sounds);
    }

    private MovingObject mover(JsonNode n, String path) {
        object(n, path, List.of("radius", "path"), List.of("name", "colour"));
        double r = number(n.get("radius"), path + ".radius");
        positive(r, path + ".radius");
        JsonNode p = n.get("path");
        String pp = path + ".path";
        if (p == null || !p.isObject()) {
            throw error(pp, "expected an object, got " + describe(p));
        }
        String type = p.has("type") ? string(p.get("type"), pp + ".type") : "";
        MovingObject.Path trajectory;
        switch (type) {
            case "orbit": {
                object(p, pp, List.of("type", "centre", "radius", "angularSpeed"), List.of("startAngle"));
                double[] c = coordinates(p.get("centre"), pp + ".centre", 2, 2);
                double rr = number(p.get("radius"), pp + ".radius");
                positive(rr, pp + ".radius");
                double a0 = p.has("startAngle")
                        ? within(number(p.get("startAngle"), pp + ".startAngle"), Range.ANGLE, pp + ".startAngle") : 0.0;
                double w = within(number(p.get("angularSpeed"), pp + ".angularSpeed"), Range.ANGULAR_SPEED,
                        pp + ".angularSpeed");
                trajectory = new MovingObject.Orbit(c[0], c[1], rr, a0, w);
                break;
            }
            case "line": {
                object(p, pp, List.of("type", "from", "to", "speed"), List.of());
                double[] a = coordinates(p.get("from"), pp + ".from", 2, 2);
                double[] b = coordinates(p.get("to"), pp + ".to", 2, 2);
                if (a[0] == b[0] && a[1] == b[1]) {
                    throw error(pp + ".to", "a line path needs distinct ends, both are (" + a[0] + ", " + a[1] + ")");
                }
                double v = within(nonNegative(p.get("speed"), pp + ".speed"), Range.SPEED, pp + ".speed");
                trajectory = new MovingObject.Line(a[0], a[1], b[0], b[1], v);
                break;
            }
            default:
                if (!p.has("type")) {
                    throw error(pp + ".type", "missing required field \"type\"");
                }
                throw error(pp + ".type", "unknown path type \"" + type + "\" (orbit or line)");
        }
        return new MovingObject(name(n, path), r, trajectory, colour(n, path, DEFAULT_OBSTACLE_RGB));
    }

    private TouchSource touch(JsonNode n, String path) {
        object(n, path, List.of("bearingsDeg", "schedule"), List.of("name", "radius", "speed", "startGap", "order",
                "colour"));
        double radius = 0.02;
        if (n.has("radius")) {
            radius = number(n.get("radius"), path + ".radius");
            positive(radius, path + ".radius");
        }
        double speed = 0.25;
        if (n.has("speed")) {
            speed = number(n.get("speed"), path + ".speed");
            if (!(speed > 0)) {
                throw error(path + ".speed", "must be > 0, got " + speed);
            }
            within(speed, Range.SPEED, path + ".speed");
        }
        double gap = 0.05;
        if (n.has("startGap")) {
            gap = number(n.get("startGap"), path + ".startGap");
            if (!(gap > 0)) {
                throw error(path + ".startGap", "must be > 0, got " + gap);
            }
            within(gap, Range.SIZE, path + ".startGap");
        }
        JsonNode bs = array(n.get("bearingsDeg"), path + ".bearingsDeg");
        if (bs.size() == 0) {
            throw error(path + ".bearingsDeg", "needs at least one bearing");
        }
        List<Double> bearings = new ArrayList<>();
        for (int i = 0; i < bs.size(); i++) {
            bearings.add(within(number(bs.get(i), path + ".bearingsDeg[" + i + "]"), Range.ANGLE,
                    path + ".bearingsDeg[" + i + "]"));
        }
        boolean random = true;
        if (n.has("order")) {
            String o = string(n.get("order"), path + ".order");
            if (!o.equals("random") && !o.equals("cycle")) {
                throw error(path + ".order", "expected \"random\" or \"cycle\", got \"" + o + "\"");
            }
            random = o.equals("random");
        }
        Schedule schedule = schedule(n.get("schedule"), path + ".schedule");
        return new TouchSource(name(n, path), radius, speed, gap, bearings, random, schedule,
                colour(n, path, DEFAULT_OBSTACLE_RGB));
    }

    private SoundSource sound(JsonNode n, String path) {
        object(n, path, List.of("position", "schedule"), List.of("name", "level"));
        double[] pos = coordinates(n.get("position"), path + ".position", 2, 2);
        double level = 1.0;
        if (n.has("level")) {
            level = number(n.get("level"), path + ".level");
            if (!(level > 0)) {
                throw error(path + ".level", "must be > 0, got " + level);
            }
            within(level, Range.LEVEL, path + ".level");
        }
        return new SoundSource(name(n, path), pos[0], pos[1], level, schedule(n.get("schedule"), path + ".schedule"));
    }

    private Schedule schedule(JsonNode n, String path) {
        object(n, path, List.of("startMs", "durationMs"), List.of("periodMs", "count"));
        long start = wholeMs(n.get("startMs"), path + ".startMs", false);
        long duration = wholeMs(n.get("durationMs"), path + ".durationMs", true);
        long period = n.has("periodMs") ? wholeMs(n.get("periodMs"), path + ".periodMs", false) : 0;
        if (period > 0 && period < duration) {
            throw error(path + ".periodMs", "must be 0 (once) or at least durationMs " + duration + ", got " + period);
        }
        int count = n.has("count") ? (int) wholeMs(n.get("count"), path + ".count", false) : 0;
        return new Schedule(start, duration, period, count);
    }

    private long wholeMs(JsonNode n, String path, boolean strictlyPositive) {
        number(n, path);
        if (!n.isIntegralNumber() || !n.canConvertToInt()) {
            throw error(path, "expected an integer, got " + n);
        }
        long v = n.longValue();
        if (strictlyPositive ? v <= 0 : v < 0) {
            throw error(path, "must be " + (strictlyPositive ? "> 0" : ">= 0") + ", got " + v);
        }
        within(v, Range.SCHEDULE_MS, path);
        return v;
    }

    /** Scenes of more shapes than this are refused: every ray of every cycle is cast against them. */
    private static final int MAX_SHAPES = 4096;

    private void countAtMost(JsonNode array, String path, String what) {
        if (array.size() > MAX_SHAPES) {
            throw error(path, array.size() + " " + what + ", more than the " + MAX_SHAPES + " a scene may have");
        }
    }

    /** A fixed robot stays where it is put: inside the walls' extent, or it is nowhere a run can meet it. */
    private void checkFixedRobotsInside(List<Wall> walls, List<RobotSpec> robots) {
        if (walls.isEmpty()) {
            return;
        }
        double minX = Double.POSITIVE_INFINITY;
        double minY = Double.POSITIVE_INFINITY;
        double maxX = Double.NEGATIVE_INFINITY;
        double maxY = Double.NEGATIVE_INFINITY;
        for (Wall w : walls) {
            minX = Math.min(minX, Math.min(w.x1(), w.x2()));
            maxX = Math.max(maxX, Math.max(w.x1(), w.x2()));
            minY = Math.min(minY, Math.min(w.y1(), w.y2()));
            maxY = Math.max(maxY, Math.max(w.y1(), w.y2()));
        }
        for (int i = 0; i < robots.size(); i++) {
            RobotSpec r = robots.get(i);
            if (r.fixed() && r.pose().isPresent()) {
                double x = r.pose().get().x();
                double y = r.pose().get().y();
                if (x < minX || x > maxX || y < minY || y > maxY) {
                    throw error("$.robots[" + i + "].pose", "robot \"" + r.name() + "\" is fixed at (" + x + ", "
                            + y + "), outside the arena (the walls span x " + minX + " to " + maxX + ", y " + minY
                            + " to " + maxY + ")");
                }
            }
        }
    }

    private void checkRegionsClearOfWalls(List<Wall> walls, List<StartRegion> regions) {
        Transform identity = new Transform();
        for (int r = 0; r < regions.size(); r++) {
            StartRegion s = regions.get(r);
            Convex rect = Geometry.createRectangle(s.maxX() - s.minX(), s.maxY() - s.minY());
            Transform t = SceneShapes.transform((s.minX() + s.maxX()) / 2, (s.minY() + s.maxY()) / 2, 0);
            for (int w = 0; w < walls.size(); w++) {
                if (SceneShapes.overlap(rect, t, SceneShapes.wall(walls.get(w)), identity)) {
                    throw error("$.startRegions[" + r + "]", "start region crosses wall $.walls[" + w
                            + "]; start regions must lie in free space");
                }
            }
        }
    }

    private void checkRobotsClear(List<Wall> walls, List<Obstacle> obstacles, List<RobotSpec> robots) {
        Transform identity = new Transform();
        Convex body = Geometry.createRectangle(model.bodyLength(), model.bodyWidth());
        for (int i = 0; i < robots.size(); i++) {
            RobotSpec r = robots.get(i);
            if (r.pose().isEmpty()) {
                continue;
            }
            String path = "$.robots[" + i + "].pose";
            Transform t = SceneShapes.transform(r.pose().get());
            for (int w = 0; w < walls.size(); w++) {
                if (SceneShapes.overlap(body, t, SceneShapes.wall(walls.get(w)), identity)) {
                    throw error(path, "robot \"" + r.name() + "\" overlaps wall $.walls[" + w + "]");
                }
            }
            for (int o = 0; o < obstacles.size(); o++) {
                Obstacle ob = obstacles.get(o);
                if (SceneShapes.overlap(body, t, SceneShapes.obstacle(ob), SceneShapes.transform(ob))) {
                    throw error(path, "robot \"" + r.name() + "\" overlaps obstacle $.obstacles[" + o + "]"
                            + (ob.name().isEmpty() ? "" : " (\"" + ob.name() + "\")"));
                }
            }
            for (int j = 0; j < i; j++) {
                RobotSpec other = robots.get(j);
                if (other.pose().isPresent()
                        && SceneShapes.overlap(body, t, body, SceneShapes.transform(other.pose().get()))) {
                    throw error(path, "robot \"" + r.name() + "\" overlaps robot \"" + other.name() + "\"");
                }
            }
        }
    }

    private WorldSettings world(JsonNode n, String path) {
        object(n, path, List.of(), List.of("cyclePeriodMs", "subSteps", "sonarNoise", "laserNoise"));
        WorldSettings d = WorldSettings.DEFAULT;
        int cycle = n.has("cyclePeriodMs") ? positiveInt(n.get("cyclePeriodMs"), path + ".cyclePeriodMs")
                : d.cyclePeriodMs();
        within(cycle, Range.CYCLE_PERIOD_MS, path + ".cyclePeriodMs");
        int sub = n.has("subSteps") ? positiveInt(n.get("subSteps"), path + ".subSteps") : d.subSteps();
        within(sub, Range.SUB_STEPS, path + ".subSteps");
        double sn = n.has("sonarNoise") ? nonNegative(n.get("sonarNoise"), path + ".sonarNoise") : 0.0;
        within(sn, Range.NOISE_STD, path + ".sonarNoise");
        double ln = n.has("laserNoise") ? nonNegative(n.get("laserNoise"), path + ".laserNoise") : 0.0;
        within(ln, Range.NOISE_STD, path + ".laserNoise");
        String steps = WorldSettings.subStepProblem(cycle, sub);
        if (steps != null) {
            throw error(path + ".subSteps", steps);
        }
        return new WorldSettings(cycle, sub, sn, ln);
    }

    private Wall wall(JsonNode n, String path) {
        object(n, path, List.of("from", "to"), List.of("colour"));
        double[] a = coordinates(n.get("from"), path + ".from", 2, 2);
        double[] b = coordinates(n.get("to"), path + ".to", 2, 2);
        if (a[0] == b[0] && a[1] == b[1]) {
            throw error(path, "wall has zero length (from equals to)");
        }
        return new Wall(a[0], a[1], b[0], b[1], colour(n, path, DEFAULT_WALL_RGB));
    }

    private Obstacle obstacle(JsonNode n, String path) {
        if (n == null || !n.isObject()) {
            throw error(path, "expected an object, got " + describe(n));
        }
        if (!n.has("type")) {
            throw error(path + ".type", "missing required field \"type\" (box, cylinder or polygon)");
        }
        String type = string(n.get("type"), path + ".type");
        switch (type) {
            case "box": {
                object(n, path, List.of("type", "pose", "size"), List.of("name", "colour"));
                double[] pose = coordinates(n.get("pose"), path + ".pose", 2, 3);
                double[] size = vector(n.get("size"), path + ".size", 2, 2);
                positive(size[0], path + ".size[0]");
                positive(size[1], path + ".size[1]");
                return new Obstacle.Box(name(n, path), pose[0], pose[1], pose.length > 2 ? pose[2] : 0.0,
                        size[0], size[1], colour(n, path, DEFAULT_OBSTACLE_RGB));
            }
            case "cylinder": {
                object(n, path, List.of("type", "pose", "radius"), List.of("name", "colour"));
                double[] pose = coordinates(n.get("pose"), path + ".pose", 2, 2);
                double r = number(n.get("radius"), path + ".radius");
                positive(r, path + ".radius");
                return new Obstacle.Cylinder(name(n, path), pose[0], pose[1], r, colour(n, path, DEFAULT_OBSTACLE_RGB));
            }
            case "polygon": {
                object(n, path, List.of("type", "pose", "vertices"), List.of("name", "colour"));
                double[] pose = coordinates(n.get("pose"), path + ".pose", 2, 3);
                JsonNode vs = array(n.get("vertices"), path + ".vertices");
                if (vs.size() < 3) {
                    throw error(path + ".vertices", "a polygon needs at least 3 vertices, got " + vs.size());
                }
                double[][] v = new double[vs.size()][];
                for (int i = 0; i < vs.size(); i++) {
                    v[i] = coordinates(vs.get(i), path + ".vertices[" + i + "]", 2, 2);
                }
                v = convexCounterClockwise(v, path + ".vertices");
                return new Obstacle.Polygon(name(n, path), pose[0], pose[1], pose.length > 2 ? pose[2] : 0.0, v,
                        colour(n, path, DEFAULT_OBSTACLE_RGB));
            }
            default:
                throw error(path + ".type", "unknown obstacle type \"" + type + "\" (box, cylinder or polygon)");
        }
    }

    /** Checks strict convexity and non-zero area; reverses clockwise input. */
    private double[][] convexCounterClockwise(double[][] v, String path) {
        int n = v.length;
        int sign = 0;
        double area2 = 0;
        for (int i = 0; i < n; i++) {
            double[] a = v[i];
            double[] b = v[(i + 1) % n];
            double[] c = v[(i + 2) % n];
            double cross = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]);
            area2 += a[0] * b[1] - b[0] * a[1];
            int s = cross > 0 ? 1 : cross < 0 ? -1 : 0;
            if (s == 0) {
                throw error(path + "[" + ((i + 1) % n) + "]", "vertex is collinear with its neighbours or repeated;"
                        + " polygons must be strictly convex");
            }
            if (sign != 0 && s != sign) {
                throw error(path, "polygon is not convex");
            }
            sign = s;
        }
        if (Math.abs(area2) < 1e-12) {
            throw error(path, "polygon has zero area");
        }
        if (sign < 0) {
            double[][] r = new double[n][];
            for (int i = 0; i < n; i++) {
                r[i] = v[n - 1 - i];
            }
            return r;
        }
        return v;
    }

    private StartRegion region(JsonNode n, String path) {
        object(n, path, List.of("min", "max"), List.of());
        double[] lo = coordinates(n.get("min"), path + ".min", 2, 2);
        double[] hi = coordinates(n.get("max"), path + ".max", 2, 2);
        if (!(hi[0] > lo[0])) {
            throw error(path, "non-positive size: max x " + hi[0] + " must exceed min x " + lo[0]);
        }
        if (!(hi[1] > lo[1])) {
            throw error(path, "non-positive size: max y " + hi[1] + " must exceed min y " + lo[1]);
        }
        return new StartRegion(lo[0], lo[1], hi[0], hi[1]);
    }

    private RobotSpec robot(JsonNode n, String path) {
        object(n, path, List.of("name", "controller"), List.of("pose", "fixed", "colour"));
        String name = string(n.get("name"), path + ".name");
        if (name.isBlank()) {
            throw error(path + ".name", "robot name must not be empty");
        }
        String c = string(n.get("controller"), path + ".controller");
        RobotRole role;
        try {
            role = RobotRole.valueOf(c.toUpperCase(Locale.ROOT));
        } catch (IllegalArgumentException e) {
            throw error(path + ".controller", "unknown controller \"" + c + "\" (attentive or braitenberg)");
        }
        Optional<Pose> pose = Optional.empty();
        if (n.has("pose")) {
            double[] p = coordinates(n.get("pose"), path + ".pose", 3, 3);
            pose = Optional.of(new Pose(p[0], p[1], p[2]));
        }
        boolean fixed = false;
        if (n.has("fixed")) {
            JsonNode f = n.get("fixed");
            if (!f.isBoolean()) {
                throw error(path + ".fixed", "expected true or false, got " + describe(f));
            }
            fixed = f.booleanValue();
        }
        if (fixed && pose.isEmpty()) {
            throw error(path + ".pose", "a fixed robot needs a pose");
        }
        int rgb = colour(n, path, role == RobotRole.ATTENTIVE ? DEFAULT_ATTENTIVE_RGB : DEFAULT_BRAITENBERG_RGB);
        return new RobotSpec(name, role, pose, fixed, rgb);
    }

    // ---- primitive readers -------------------------------------------------------------
}

package io.github.conaim.coppelia;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.dataformat.cbor.databind.CBORMapper;
import io.github.conaim.robot.SonarHeadings;
import io.github.conaim.sim.PioneerModel;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CopyOnWriteArrayList;
import org.zeromq.SocketType;
import org.zeromq.ZContext;
import org.zeromq.ZMQ;

/**
 * A fake CoppeliaSim for tests: a JeroMQ REP socket on loopback (a free port) that answers the
 * remote API's protocol 2 with CBOR replies {@code {ret}}, {@code {err}} and, for {@code sim.step},
 * a {@code _*wait*_} before every {@link #waitEvery}-th step. Behind it, a small kinematic world:
 * the shapes the calls create (cuboids, cylinders, prism meshes), a differential-drive Pioneer of
 * {@link PioneerModel#P3DX}'s wheels that stops when its body (a circle) would touch a shape, and
 * the script functions of {@code conaim-pioneer.lua} computed here (one ray per sonar from its
 * mount, range 1 m; 180 laser rays, range 10 m) in place of the Lua that CoppeliaSim runs.
 */
public final class FakeCoppeliaSim implements AutoCloseable {

    static final double BODY_RADIUS = 0.23;

    private static final ObjectMapper CBOR = new CBORMapper();
    private final PioneerModel model = PioneerModel.P3DX;

    private final ZContext context = new ZContext(1);
    private ZMQ.Socket socket;
    private volatile String endpoint;
    private final java.util.concurrent.CountDownLatch bound = new java.util.concurrent.CountDownLatch(1);
    private final Thread thread;
    private volatile boolean running = true;
    private volatile boolean closing;

    /** Every request received, decoded. */
    public final List<Map<String, Object>> requests = new CopyOnWriteArrayList<>();
    /** Protocol faults seen (e.g. a request other than _*executed*_ after a wait). */
    final List<String> faults = new CopyOnWriteArrayList<>();

    // settings, set before the client connects
    volatile int waitEvery = 0;
    volatile String robotAlias = "PioneerP3DX";
    volatile long version = 40600;
    /** Stop answering (as a crashed CoppeliaSim) once this many steps were asked for; 0 never. */
    public volatile long dieAtStep = 0;
    /** The first request of this function is answered _*repeat*_. */
    volatile String repeatOnce = null;

    // the world
    private final Map<Long, Obj> objects = new LinkedHashMap<>();
    private long nextHandle = 10;
    private int state = 0; // 0 stopped, 1 running
    /** The server counts stepping levels per client and clears them when the simulation stops. */
    private int steppingLevel;
    private double dt = 0.05;
    private double time;
    private long steps;
    private long stepRequests;
    private boolean setup;
    private double left;
    private double right;
    private List<Object> cache;
    private Map<String, Object> pendingStep;

    /** An object of the scene. */
    private static final class Obj {
        final String type;
        String alias = "";
        long parent = -1;
        double x;
        double y;
        double z;
        double yaw;
        double sx;
        double sy;
        double[][] polygon; // world vertices of a mesh
        String code;

        Obj(String type) {
            this.type = type;
        }
    }

    /** Starts serving on a free loopback port. */
    public FakeCoppeliaSim() {
        // JeroMQ's I/O thread races its own shutdown now and then and prints the closed channel's
        // trace; once the fake is closing that is noise, before it a failure to show
        Thread.UncaughtExceptionHandler quietWhenClosing = (t, e) -> {
            if (!closing) {
                e.printStackTrace();
            }
        };
        context.setUncaughtExceptionHandler(quietWhenClosing);
        context.setNotificationExceptionHandler(quietWhenClosing);
        thread = new Thread(this::serve, "fake-coppeliasim");
        thread.setDaemon(true);
        thread.start();
        try {
            bound.await();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException(e);
        }
    }

    /** @return the endpoint it serves */
    public String endpoint() {
        return endpoint;
    }

    /** @return the simulation steps done */
    public synchronized long steps() {
        return steps;
    }

    private void serve() {
        // the socket lives in this thread only
        socket = context.createSocket(SocketType.REP);
        socket.setLinger(0);
        socket.setReceiveTimeOut(100);
        socket.bind("tcp://127.0.0.1:*"); // a port the system chooses, free
        endpoint = socket.getLastEndpoint();
        bound.countDown();
        try {
            while (running) {
                byte[] raw = socket.recv(0);
                if (raw == null) {
                    continue;
                }
                @SuppressWarnings("unchecked")
                Map<String, Object> req = CBOR.readValue(raw, LinkedHashMap.class);
                requests.add(req);
                Map<String, Object> reply;
                synchronized (this) {
                    try {
                        reply = answer(req);
                    } catch (RuntimeException e) {
                        reply = err(e.toString());
                    }
                }
                if (reply == null) { // died: never answer again
                    running = false;
                    break;
                }
                socket.send(CBOR.writeValueAsBytes(reply), 0);
            }
        } catch (Exception e) {
            faults.add("server: " + e);
        } finally {
            context.destroySocket(socket);
        }
    }

    private Map<String, Object> answer(Map<String, Object> req) {
        String func = String.valueOf(req.get("func"));
        @SuppressWarnings("unchecked")
        List<Object> args = req.get("args") instanceof List<?> l ? (List<Object>) l : List.of();
        if (pendingStep != null) {
            if (!"_*executed*_".equals(func)) {
                faults.add("after a wait the client sent " + func);
            }
            pendingStep = null;
            doStep();
            return ret();
        }
        if ("_*end*_".equals(func)) {
            return ret();
        }
        if (func.equals(repeatOnce)) {
            repeatOnce = null;
            return Map.of("func", "_*repeat*_", "args", List.of());
        }
        try {
            if (func.equals("sim.step")) {
                stepRequests++;
                if (dieAtStep > 0 && stepRequests >= dieAtStep) {
                    return null;
                }
                if (steppingLevel == 0 || state != 1) {
                    return err("simulation not running in stepping mode (in function 'sim.step')");
                }
                if (waitEvery > 0 && stepRequests % waitEvery == 0) {
                    pendingStep = req;
                    return Map.of("func", "_*wait*_", "args", List.of());
                }
                doStep();
                return ret();
            }
            return call(func, args);
        } catch (RuntimeException e) {
            return err(e.getMessage() + " (in function '" + func + "')");
        }
    }

    private static Map<String, Object> ret(Object... values) {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("ret", new ArrayList<>(java.util.Arrays.asList(values)));
        return m;
    }

    private static Map<String, Object> err(String message) {
        return Map.of("err", message);
    }

    private static double num(Object o) {
        return ((Number) o).doubleValue();
    }

    private static long handle(Object o) {
        return ((Number) o).longValue();
    }

    private Obj obj(Object h) {
        Obj o = objects.get(handle(h));
        if (o == null) {
            throw new IllegalArgumentException("object does not exist");
        }
        return o;
    }

    private long add(Obj o) {
        long h = nextHandle++;
        objects.put(h, o);
        return h;
    }

    private Map<String, Object> call(String func, List<Object> a) {
        switch (func) {
            case "sim.getInt32Param":
                return ret(handle(a.get(0)) == 1 ? version : 0);
            case "sim.getStringParam":
                return ret("/opt/coppeliaSim/resources");
            case "sim.getSimulationState":
                return ret(state);
            case "sim.stopSimulation":
                state = 0;
                steppingLevel = 0;
                setup = false;
                cache = null;
                left = 0;
                right = 0;
                return ret();
            case "sim.startSimulation":
                state = 1;
                time = 0;
                return ret();
            case "sim.setStepping": {
                int before = steppingLevel;
                steppingLevel = Boolean.TRUE.equals(a.get(0)) ? steppingLevel + 1 : Math.max(0, steppingLevel - 1);
                return ret(before);
            }
            case "sim.setFloatParam":
                if (handle(a.get(0)) == 1) {
                    if (state != 0) {
                        throw new IllegalStateException("cannot change the time step while the simulation runs");
                    }
                    dt = num(a.get(1));
                }
                return ret();
            case "sim.createDummy":
                return ret(add(new Obj("dummy")));
            case "sim.createPrimitiveShape": {
                int type = (int) handle(a.get(0));
                @SuppressWarnings("unchecked")
                List<Object> size = (List<Object>) a.get(1);
                Obj o = new Obj(type == 3 ? "cuboid" : type == 5 ? "cylinder" : "other");
                o.sx = num(size.get(0));
                o.sy = num(size.get(1));
                return ret(add(o));
            }
            case "sim.createMeshShape": {
                @SuppressWarnings("unchecked")
                List<Object> v = (List<Object>) a.get(2);
                int n = v.size() / 6; // bottom layer, then top layer
                Obj o = new Obj("mesh");
                o.polygon = new double[n][];
                for (int i = 0; i < n; i++) {
                    o.polygon[i] = new double[] {num(v.get(3 * i)), num(v.get(3 * i + 1))};
                }
                return ret(add(o));
            }
            case "sim.setObjectPosition": {
                Obj o = obj(a.get(0));
                @SuppressWarnings("unchecked")
                List<Object> p = (List<Object>) a.get(1);
                o.x = num(p.get(0));
                o.y = num(p.get(1));
                o.z = num(p.get(2));
                return ret();
            }
            case "sim.setObjectOrientation": {
                @SuppressWarnings("unchecked")
                List<Object> e = (List<Object>) a.get(1);
                obj(a.get(0)).yaw = num(e.get(2));
                return ret();
            }
            case "sim.getObjectPosition": {
                Obj o = obj(a.get(0));
                return ret(List.of(o.x, o.y, o.z));
            }
            case "sim.setObjectAlias":
                obj(a.get(0)).alias = String.valueOf(a.get(1));
                return ret();
            case "sim.setObjectParent":
                obj(a.get(0)).parent = handle(a.get(1));
                return ret();
            case "sim.setObjectInt32Param":
            case "sim.setObjectSpecialProperty":
            case "sim.setShapeColor":
                obj(a.get(0));
                return ret();
            case "sim.getObject":
                return ret(find(String.valueOf(a.get(0)), a.size() > 1 && a.get(1) instanceof Map<?, ?> m
                        && Boolean.TRUE.equals(m.get("noError"))));
            case "sim.getObjectsInTree": {
                List<Long> tree = new ArrayList<>();
                long root = handle(a.get(0));
                for (Map.Entry<Long, Obj> e : objects.entrySet()) {
                    if (e.getKey() == root || e.getValue().parent == root) {
                        tree.add(e.getKey());
                    }
                }
                return ret(tree);
            }
            case "sim.removeObjects": {
                @SuppressWarnings("unchecked")
                List<Object> hs = (List<Object>) a.get(0);
                for (Object h : hs) {
                    objects.remove(handle(h));
                }
                return ret();
            }
            case "sim.removeModel": {
                long h = handle(a.get(0));
                objects.entrySet().removeIf(e -> e.getKey() == h || e.getValue().parent == h);
                return ret();
            }
            case "sim.loadModel": {
                Obj o = new Obj("robot");
                o.alias = robotAlias;
                o.z = 0.1388;
                return ret(add(o));
            }
            case "sim.loadScene": {
                objects.clear();
                Obj r = new Obj("robot");
                r.alias = robotAlias;
                r.z = 0.1388;
                add(r);
                double[][] box = {{-3, -3}, {3, -3}, {3, 3}, {-3, 3}};
                for (int i = 0; i < 4; i++) {
                    Obj w = new Obj("mesh");
                    double[] p = box[i];
                    double[] q = box[(i + 1) % 4];
                    w.polygon = new double[][] {p, q};
                    add(w);
                }
                return ret();
            }
            case "sim.createScript": {
                Obj o = new Obj("script");
                o.code = String.valueOf(a.get(1));
                return ret(add(o));
            }
            case "sim.callScriptFunction":
                return script(String.valueOf(a.get(0)), a.get(1), a.subList(2, a.size()));
            default:
                throw new IllegalArgumentException("unknown function");
        }
    }

    private long find(String path, boolean noError) {
        String[] parts = path.substring(1).split("/");
        long parent = -2;
        long found = -1;
        for (String alias : parts) {
            found = -1;
            for (Map.Entry<Long, Obj> e : objects.entrySet()) {
                if (e.getValue().alias.equals(alias) && (parent == -2 || e.getValue().parent == parent)) {
                    found = e.getKey();
                    break;
                }
            }
            if (found == -1) {
                break;
            }
            parent = found;
        }
        if (found == -1 && !noError) {
            throw new IllegalArgumentException("object does not exist");
        }
        return found;
    }

    private Map<String, Object> script(String function, Object scriptHandle, List<Object> args) {
        Obj s = objects.get(handle(scriptHandle));
        if (s == null || !s.type.equals("script")) {
            throw new IllegalArgumentException("invalid script handle");
        }
        if (state != 1) {
            throw new IllegalStateException("script is not initialized (simulation not running)");
        }
        if (!s.code.contains("function " + function + "(")) {
            throw new IllegalArgumentException("function " + function + " not found");
        }
        switch (function) {
            case "conaim_setup":
                if (objects.get(handle(args.get(0))) == null || !objects.get(handle(args.get(0))).type.equals("robot")) {
                    throw new IllegalArgumentException("the robot has no motor named leftMotor or Pioneer_p3dx_leftMotor");
                }
                setup = true;
                cache = null;
                return ret(version, 16, 180);
            case "conaim_drive":
                left = num(args.get(0));
                right = num(args.get(1));
                return ret();
            case "conaim_sense":
                if (!setup) {
                    throw new IllegalStateException("attempt to index a nil value (upvalue 'robot')");
                }
                if (cache == null) {
                    cache = read();
                }
                return ret(cache.toArray());
            default:
                return ret();
        }
    }

    private Obj robot() {
        for (Obj o : objects.values()) {
            if (o.type.equals("robot")) {
                return o;
            }
        }
        throw new IllegalStateException("no robot");
    }

    private void doStep() {
        steps++;
        time += dt;
        if (objects.values().stream().noneMatch(o -> o.type.equals("robot"))) {
            return;
        }
        Obj r = robot();
        double v = model.wheelRadius() * (left + right) / 2;
        double w = model.wheelRadius() * (right - left) / model.track();
        double yaw = r.yaw + w * dt / 2;
        double nx = r.x + v * dt * Math.cos(yaw);
        double ny = r.y + v * dt * Math.sin(yaw);
        if (!touches(nx, ny)) {
            r.x = nx;
            r.y = ny;
        }
        r.yaw = Math.atan2(Math.sin(r.yaw + w * dt), Math.cos(r.yaw + w * dt));
        if (setup) {
            cache = read();
        }
    }

    private boolean touches(double x, double y) {
        for (double[][] poly : polygons()) {
            for (int i = 0; i < poly.length; i++) {
                if (segmentDistance(x, y, poly[i], poly[(i + 1) % poly.length]) < BODY_RADIUS) {
                    return true;
                }
            }
        }
        for (double[] c : circles()) {
            if (Math.hypot(x - c[0], y - c[1]) < BODY_RADIUS + c[2]) {
                return true;
            }
        }
        return false;
    }

    private static double segmentDistance(double x, double y, double[] p, double[] q) {
        double dx = q[0] - p[0];
        double dy = q[1] - p[1];
        double t = ((x - p[0]) * dx + (y - p[1]) * dy) / Math.max(1e-12, dx * dx + dy * dy);
        t = Math.max(0, Math.min(1, t));
        return Math.hypot(x - p[0] - t * dx, y - p[1] - t * dy);
    }

    private List<double[][]> polygons() {
        List<double[][]> out = new ArrayList<>();
        for (Obj o : objects.values()) {
            if (o.type.equals("cuboid")) {
                double c = Math.cos(o.yaw);
                double s = Math.sin(o.yaw);
                double[][] p = new double[4][];
                double[][] corners = {{-o.sx / 2, -o.sy / 2}, {o.sx / 2, -o.sy / 2}, {o.sx / 2, o.sy / 2}, {-o.sx / 2, o.sy / 2}};
                for (int i = 0; i < 4; i++) {
                    p[i] = new double[] {o.x + c * corners[i][0] - s * corners[i][1], o.y + s * corners[i][0] + c * corners[i][1]};
                }
                out.add(p);
            } else if (o.type.equals("mesh")) {
                out.add(o.polygon);
            }
        }
        return out;
    }

    private List<double[]> circles() {
        List<double[]> out = new ArrayList<>();
        for (Obj o : objects.values()) {
            if (o.type.equals("cylinder")) {
                out.add(new double[] {o.x, o.y, o.sx / 2});
            }
        }
        return out;
    }

    /** @return the distance along a ray to the nearest shape, at most {@code range} */
    double cast(double x, double y, double heading, double range) {
        double dx = Math.cos(heading);
        double dy = Math.sin(heading);
        double best = range;
        for (double[][] poly : polygons()) {
            for (int i = 0; i < poly.length; i++) {
                double[] p = poly[i];
                double[] q = poly[(i + 1) % poly.length];
                double ex = q[0] - p[0];
                double ey = q[1] - p[1];
                double den = dx * ey - dy * ex;
                if (Math.abs(den) < 1e-12) {
                    continue;
                }
                double t = ((p[0] - x) * ey - (p[1] - y) * ex) / den;
                double u = ((p[0] - x) * dy - (p[1] - y) * dx) / den;
                if (t >= 0 && u >= 0 && u <= 1 && t < best) {
                    best = t;
                }
            }
        }
        for (double[] c : circles()) {
            double fx = x - c[0];
            double fy = y - c[1];
            double b = fx * dx + fy * dy;
            double disc = b * b - (fx * fx + fy * fy - c[2] * c[2]);
            if (disc >= 0) {
                double t = -b - Math.sqrt(disc);
                if (t >= 0 && t < best) {
                    best = t;
                }
            }
        }
        return best;
    }

    private List<Object> read() {
        Obj r = robot();
        List<Double> sonar = new ArrayList<>();
        for (int i = 0; i < 8; i++) {
            double c = Math.cos(r.yaw);
            double s = Math.sin(r.yaw);
            double mx = r.x + c * model.sonarX()[i] - s * model.sonarY()[i];
            double my = r.y + s * model.sonarX()[i] + c * model.sonarY()[i];
            sonar.add(cast(mx, my, r.yaw + SonarHeadings.radians(i), model.sonarRange()));
        }
        List<Double> laser = new ArrayList<>();
        for (int i = 0; i < 180; i++) {
            laser.add(cast(r.x, r.y, r.yaw + model.laserHeading(i), model.laserRange()));
        }
        return List.of(sonar, laser, List.of(r.x, r.y, r.yaw), time);
    }

    /** @return the robot's pose {x, y, yaw} in the fake world */
    synchronized double[] robotPose() {
        Obj r = robot();
        return new double[] {r.x, r.y, r.yaw};
    }

    /** @return the client's stepping level */
    synchronized int steppingLevel() {
        return steppingLevel;
    }

    /** @return how many objects of a type the world holds */
    synchronized int count(String type) {
        return (int) objects.values().stream().filter(o -> o.type.equals(type)).count();
    }

    /** @return the requests whose func is {@code func} */
    public List<Map<String, Object>> requests(String func) {
        List<Map<String, Object>> out = new ArrayList<>();
        for (Map<String, Object> r : requests) {
            if (func.equals(r.get("func"))) {
                out.add(r);
            }
        }
        return out;
    }

    /** Never answers again, as a CoppeliaSim that crashed. */
    void kill() {
        running = false;
    }

    @Override
    public void close() {
        closing = true;
        running = false;
        try {
            thread.join(2000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        context.close();
    }

}

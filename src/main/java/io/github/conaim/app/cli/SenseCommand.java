package io.github.conaim.app.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.github.conaim.robot.Pose;
import io.github.conaim.sim.PioneerModel;
import io.github.conaim.sim.PioneerWorld;
import io.github.conaim.sim.SensingMode;
import io.github.conaim.sim.Overlay;
import io.github.conaim.app.report.Figures;
import io.github.conaim.sim.WorldRenderer;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneLoader;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.ITypeConverter;
import picocli.CommandLine.TypeConversionException;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code conaim sense SCENE --pose X,Y,YAW}: one reading of the attentive robot's sensors, as JSON. */
@Command(name = "sense",
        header = "Print the attentive robot's readings at a pose in a scene as one JSON object.", mixinStandardHelpOptions = true,
        description = "Place the attentive robot at a pose in a scene and print its readings as one JSON object:"
                + " {\"sonar\": [8], \"laser\": [180], \"pose\": [x, y, yaw], \"collision\": bool} (metres, radians).")
final class SenseCommand implements Callable<Integer> {

    @picocli.CommandLine.Spec
    picocli.CommandLine.Model.CommandSpec spec;

    @Parameters(index = "0", paramLabel = "SCENE",
            description = "A scene file, or a standard scene by name: " + SceneLoader.STANDARD_NAMES + ".")
    String scene;

    @Option(names = "--pose", required = true, paramLabel = "X,Y,YAW", converter = PoseConverter.class,
            description = "The attentive robot's pose: metres, metres, radians (counter-clockwise from +x).")
    Pose pose;

    @Option(names = "--seed", defaultValue = ConaimCli.DEFAULT_SEED, paramLabel = "N", description = "Seed for other robots' random poses and noise (default ${DEFAULT-VALUE}).")
    long seed;

    @Option(names = "--reference", description = "Cast every ray with dyn4j's World.raycastClosest instead of the cached path.")
    boolean reference;

    @Option(names = "--png", paramLabel = "FILE", description = "Also draw the scene, robots and rays to this PNG file, and an SVG"
            + " of it beside it.")
    Path png;

    @Option(names = "--width", converter = Counts.Width.class, paramLabel = "PX", defaultValue = ConaimCli.DEFAULT_WIDTH,
            description = "Width of the --png image in pixels (default ${DEFAULT-VALUE}).")
    int width;

    @picocli.CommandLine.Mixin
    BodyOptions body;

    @Override
    public Integer call() throws Exception {
        if (body.coppelia()) {
            return senseInCoppelia();
        }
        if (width < 200) {
            throw new InputException("--width: must be at least 200 pixels, got " + width);
        }
        Pose p = pose;
        if (png != null) {
            PathGuard guard = new PathGuard();
            if (java.nio.file.Files.exists(Path.of(scene))) {
                guard.inputFile("SCENE", Path.of(scene));
            }
            guard.outputFile("--png", png);
        }
        Scene s = new SceneLoader().resolve(scene);
        if (png != null) {
            WorldRenderer sized = new WorldRenderer(s, width);
            io.github.conaim.core.io.MemoryBudget.require("--width " + width + ": a " + sized.width() + "×"
                    + sized.height() + " image", io.github.conaim.core.io.MemoryBudget.times(sized.width(),
                    sized.height(), 4 * 2));
        }
        requireInsideWalls(s, p);
        PioneerWorld world = new PioneerWorld(s, PioneerModel.P3DX, reference ? SensingMode.DYN4J : SensingMode.CACHED, seed);
        try {
            world.reset(p, seed);
        } catch (IllegalArgumentException e) {
            throw new InputException("--pose " + pose.x() + "," + pose.y() + "," + pose.yaw() + ": " + e.getMessage(), e);
        }
        ObjectMapper mapper = new ObjectMapper();
        ObjectNode out = mapper.createObjectNode();
        ArrayNode sonar = out.putArray("sonar");
        for (double v : world.sonarReadings()) {
            sonar.add(v);
        }
        ArrayNode laser = out.putArray("laser");
        for (double v : world.laserReadings()) {
            laser.add(v);
        }
        Pose actual = world.attentive().pose();
        out.putArray("pose").add(actual.x()).add(actual.y()).add(actual.yaw());
        out.put("collision", world.isCollided());
        spec.commandLine().getOut().println(mapper.writeValueAsString(out));
        spec.commandLine().getOut().flush();
        if (png != null) {
            Figures.writeWorld(new WorldRenderer(s, width), world, Overlay.SENSORS, png);
            spec.commandLine().getErr().println("wrote " + png + " and " + Figures.svgOf(png));
            spec.commandLine().getErr().flush();
        }
        return ConaimCli.EXIT_OK;
    }

    /** The same JSON object, read from the Pioneer in CoppeliaSim with the scene built there. */
    private int senseInCoppelia() throws Exception {
        if (png != null || reference) {
            throw new InputException((png != null ? "--png" : "--reference") + ": not with --body coppelia (CoppeliaSim"
                    + " draws its own scene)");
        }
        Scene s = new SceneLoader().resolve(scene);
        requireInsideWalls(s, pose);
        ObjectMapper mapper = new ObjectMapper();
        ObjectNode out = mapper.createObjectNode();
        try (io.github.conaim.coppelia.CoppeliaSimBody b = body.open(s)) {
            b.reset(pose, seed);
            ArrayNode sonar = out.putArray("sonar");
            for (double v : b.getSonar().getData()) {
                sonar.add(v);
            }
            ArrayNode laser = out.putArray("laser");
            for (double v : b.getLaser().getData()) {
                laser.add(v);
            }
            Pose actual = b.getGroundTruth().getData();
            out.putArray("pose").add(actual.x()).add(actual.y()).add(actual.yaw());
            out.put("collision", b.isCollided());
        }
        spec.commandLine().getOut().println(mapper.writeValueAsString(out));
        spec.commandLine().getOut().flush();
        return ConaimCli.EXIT_OK;
    }

    /** {@code X,Y,YAW}: three finite comma-separated numbers. */
    /**
     * Refuses a pose outside the box the scene's walls enclose (a scene without walls is an open
     * floor: any pose is in it); one inside an obstacle or a wall is refused by the world itself.
     */
    static void requireInsideWalls(Scene s, Pose p) {
        if (s.walls().isEmpty()) {
            return;
        }
        double minX = Double.POSITIVE_INFINITY;
        double minY = Double.POSITIVE_INFINITY;
        double maxX = Double.NEGATIVE_INFINITY;
        double maxY = Double.NEGATIVE_INFINITY;
        for (io.github.conaim.sim.scene.Wall w : s.walls()) {
            minX = Math.min(minX, Math.min(w.x1(), w.x2()));
            maxX = Math.max(maxX, Math.max(w.x1(), w.x2()));
            minY = Math.min(minY, Math.min(w.y1(), w.y2()));
            maxY = Math.max(maxY, Math.max(w.y1(), w.y2()));
        }
        if (p.x() < minX || p.x() > maxX || p.y() < minY || p.y() > maxY) {
            throw new InputException(String.format(java.util.Locale.ROOT, "--pose %s,%s,%s: outside the scene %s,"
                    + " whose walls enclose x in [%s, %s] m, y in [%s, %s] m", num(p.x()), num(p.y()), num(p.yaw()),
                    s.name(), num(minX), num(maxX), num(minY), num(maxY)));
        }
    }

    private static String num(double v) {
        return v == Math.rint(v) && Math.abs(v) < 1e9 ? Long.toString((long) v) : Double.toString(v);
    }

    static final class PoseConverter implements ITypeConverter<Pose> {
        @Override
        public Pose convert(String text) {
            String[] parts = text.split(",", -1);
            if (parts.length != 3) {
                throw new TypeConversionException("expected X,Y,YAW (three comma-separated numbers), got '" + text + "'");
            }
            double[] v = new double[3];
            String[] names = {"X", "Y", "YAW"};
            for (int i = 0; i < 3; i++) {
                try {
                    v[i] = Double.parseDouble(parts[i].trim());
                } catch (NumberFormatException e) {
                    throw new TypeConversionException(names[i] + " is not a number: '" + parts[i].trim() + "'");
                }
                if (!Double.isFinite(v[i])) {
                    throw new TypeConversionException(names[i] + " must be finite, got '" + parts[i].trim() + "'");
                }
            }
            return new Pose(v[0], v[1], v[2]);
        }
    }
}

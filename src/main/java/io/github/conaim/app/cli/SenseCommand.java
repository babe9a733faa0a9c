package io.github.conaim.app.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.github.conaim.robot.Pose;
import io.github.conaim.sim.PioneerModel;
import io.github.conaim.sim.PioneerWorld;
import io.github.conaim.sim.SensingMode;
import io.github.conaim.sim.render.Overlay;
import io.github.conaim.sim.render.WorldRenderer;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneLoader;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code conaim sense SCENE --pose X,Y,YAW}: one reading of the attentive robot's sensors, as JSON. */
@Command(name = "sense",
        header = "Print the attentive robot's readings at a pose in a scene as one JSON object.", mixinStandardHelpOptions = true,
        description = {"Place the attentive robot at a pose in a scene and print its readings as one JSON object:",
            "{\"sonar\": [8], \"laser\": [180], \"pose\": [x, y, yaw], \"collision\": bool} (metres, radians)."})
final class SenseCommand implements Callable<Integer> {

    @picocli.CommandLine.Spec
    picocli.CommandLine.Model.CommandSpec spec;

    @Parameters(index = "0", paramLabel = "SCENE",
            description = "A scene file, or a standard scene by name: static, dynamic, validation.")
    String scene;

    @Option(names = "--pose", required = true, paramLabel = "X,Y,YAW",
            description = "The attentive robot's pose: metres, metres, radians (counter-clockwise from +x).")
    String pose;

    @Option(names = "--seed", defaultValue = "0", description = "Seed for other robots' random poses and noise (default ${DEFAULT-VALUE}).")
    long seed;

    @Option(names = "--reference", description = "Cast every ray with dyn4j's World.raycastClosest instead of the cached path.")
    boolean reference;

    @Option(names = "--png", paramLabel = "FILE", description = "Also draw the scene, robots and rays to this PNG file.")
    Path png;

    @Override
    public Integer call() throws Exception {
        Pose p = parsePose(pose);
        Scene s = new SceneLoader().resolve(scene);
        PioneerWorld world = new PioneerWorld(s, PioneerModel.P3DX, reference ? SensingMode.DYN4J : SensingMode.CACHED, seed);
        try {
            world.reset(p, seed);
        } catch (IllegalArgumentException e) {
            throw new InputException("--pose " + pose + ": " + e.getMessage(), e);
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
            WorldRenderer.writePng(new WorldRenderer(s, 900).render(world, Overlay.SENSORS), png);
        }
        return ConaimCli.EXIT_OK;
    }

    /** @throws InputException unless {@code text} is three finite comma-separated numbers */
    static Pose parsePose(String text) {
        String[] parts = text.split(",", -1);
        if (parts.length != 3) {
            throw new InputException("--pose: expected X,Y,YAW (three comma-separated numbers), got \"" + text + "\"");
        }
        double[] v = new double[3];
        String[] names = {"X", "Y", "YAW"};
        for (int i = 0; i < 3; i++) {
            try {
                v[i] = Double.parseDouble(parts[i].trim());
            } catch (NumberFormatException e) {
                throw new InputException("--pose: " + names[i] + " is not a number: \"" + parts[i].trim() + "\"");
            }
            if (!Double.isFinite(v[i])) {
                throw new InputException("--pose: " + names[i] + " must be finite, got " + parts[i].trim());
            }
        }
        return new Pose(v[0], v[1], v[2]);
    }
}

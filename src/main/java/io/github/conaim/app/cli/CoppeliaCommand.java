package io.github.conaim.app.cli;

import io.github.conaim.coppelia.CoppeliaSimBody;
import io.github.conaim.robot.Pose;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneLoader;
import java.io.PrintWriter;
import java.util.Locale;
import java.util.concurrent.Callable;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code conaim coppelia}: the CoppeliaSim body's own commands. */
@Command(name = "coppelia", header = "The Pioneer in CoppeliaSim: check the connection and the senses.",
        mixinStandardHelpOptions = true, subcommands = {CoppeliaCommand.Check.class},
        description = {"Commands of the CoppeliaSim body (see docs/coppeliasim.md); run, demo, sense and reproduce"
                + " drive it with --body coppelia."})
final class CoppeliaCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() {
        throw new CommandLine.ParameterException(spec.commandLine(), "expected a subcommand: check");
    }

    /** {@code conaim coppelia check}: connect, print the version and one reading of every sense. */
    @Command(name = "check", mixinStandardHelpOptions = true,
            header = "Connect to CoppeliaSim, build a scene, and print its version and one reading of every sense.",
            description = {"Connects to CoppeliaSim's ZMQ remote API, builds the scene there (or loads --coppelia-scene),"
                    + " installs the laser script, puts the robot at a start pose and prints CoppeliaSim's version and"
                    + " one reading of the sonars, the laser and the pose; exits 0 when all of it works.",
                "Example: conaim coppelia check --coppelia tcp://localhost:23000"})
    static final class Check implements Callable<Integer> {

        @Option(names = "--scene", paramLabel = "SCENE", defaultValue = "static",
                description = "A scene file, or a standard scene by name (default ${DEFAULT-VALUE}): "
                        + SceneLoader.STANDARD_NAMES + ".")
        String scene;

        @Option(names = "--pose", paramLabel = "X,Y,YAW", converter = SenseCommand.PoseConverter.class,
                description = "Where to put the robot (default a random collision-free start drawn with --seed).")
        Pose pose;

        @Option(names = "--seed", paramLabel = "N", defaultValue = ConaimCli.DEFAULT_SEED,
                description = "Seed of the start pose (default ${DEFAULT-VALUE}).")
        long seed;

        @Mixin
        BodyOptions body;

        @Spec
        CommandSpec spec;

        @Override
        public Integer call() {
            body.body = BodyOptions.COPPELIA;
            Scene s = new SceneLoader().resolve(scene);
            PrintWriter out = spec.commandLine().getOut();
            try (CoppeliaSimBody b = body.open(s)) {
                out.println("CoppeliaSim " + b.coppeliaVersion() + " at " + b.settings().endpoint()
                        + " (ZMQ remote API, protocol " + io.github.conaim.coppelia.RemoteApi.PROTOCOL_VERSION + ")");
                out.println("scene: " + (b.settings().userScene().isPresent() ? b.settings().userScene().get()
                        : s.name() + " built from remote calls") + "; robot " + b.settings().robot());
                Pose start;
                if (pose != null) {
                    b.reset(pose, seed);
                    start = pose;
                } else {
                    start = b.resetRandom(seed);
                }
                long trips = b.remoteApi().roundTrips();
                b.step();
                long cycle = b.remoteApi().roundTrips() - trips;
                out.println("ultrasonic sensors found: " + b.sonarsFound() + " (the 8 front ones are read)");
                out.println("start pose: " + pose(start));
                out.println("sonar (8, m): " + list(b.getSonar().getData()));
                double[] laser = b.getLaser().getData();
                int nearest = 0;
                for (int i = 1; i < laser.length; i++) {
                    if (laser[i] < laser[nearest]) {
                        nearest = i;
                    }
                }
                out.println("laser (" + laser.length + " rays, m): nearest " + num(laser[nearest]) + " at ray " + nearest
                        + "; rays 0, 45, 90, 135, 179: " + list(new double[] {laser[0], laser[45], laser[90], laser[135],
                            laser[179]}));
                out.println("pose after one cycle: " + pose(b.getGroundTruth().getData()) + " at t = "
                        + num(b.simulationTime()) + " s simulated");
                out.println("collision: " + b.isCollided());
                out.println("one cycle: " + cycle + " remote round trips");
            }
            out.flush();
            return ConaimCli.EXIT_OK;
        }

        private static String pose(Pose p) {
            return String.format(Locale.ROOT, "x %.3f m, y %.3f m, yaw %.3f rad", p.x(), p.y(), p.yaw());
        }

        private static String list(double[] v) {
            StringBuilder sb = new StringBuilder();
            for (double x : v) {
                sb.append(sb.length() == 0 ? "" : " ").append(num(x));
            }
            return sb.toString();
        }

        private static String num(double x) {
            return String.format(Locale.ROOT, "%.3f", x);
        }
    }
}

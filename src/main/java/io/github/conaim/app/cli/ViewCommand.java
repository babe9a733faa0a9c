package io.github.conaim.app.cli;

import io.github.conaim.sim.PioneerModel;
import io.github.conaim.sim.PioneerWorld;
import io.github.conaim.sim.SensingMode;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneLoader;
import io.github.conaim.sim.view.LiveViewer;
import java.awt.GraphicsEnvironment;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code conaim view SCENE}: the world live in a Swing window, in real time. */
@Command(name = "view",
        header = "Run a scene live in a window, in real time.", mixinStandardHelpOptions = true,
        description = {"Run a scene live in a window, in real time.",
            "Keys: arrows drive, space stops, B toggles Braitenberg driving, R resets, P pauses, L/S toggle"
                + " laser/sonar drawing, Esc closes."})
final class ViewCommand implements Callable<Integer> {

    @picocli.CommandLine.Spec
    picocli.CommandLine.Model.CommandSpec spec;

    @Parameters(index = "0", paramLabel = "SCENE",
            description = "A scene file, or a standard scene by name: " + SceneLoader.STANDARD_NAMES + ".")
    String scene;

    @Option(names = "--drive", defaultValue = "KEYS", paramLabel = "DRIVE",
            description = "How the attentive robot moves: ${COMPLETION-CANDIDATES} (default ${DEFAULT-VALUE}).")
    LiveViewer.Drive drive;

    @Option(names = "--speed", defaultValue = "1", paramLabel = "X", description = "Simulated seconds per real second (default ${DEFAULT-VALUE}).")
    double speed;

    @Option(names = "--width", converter = Counts.Width.class, defaultValue = ConaimCli.DEFAULT_WIDTH, paramLabel = "PX", description = "Window width in pixels (default ${DEFAULT-VALUE}).")
    int width;

    @Option(names = "--seed", defaultValue = ConaimCli.DEFAULT_SEED, paramLabel = "N", description = "Seed of the start pose (default ${DEFAULT-VALUE}).")
    long seed;

    @Override
    public Integer call() throws Exception {
        if (!(speed > 0) || !Double.isFinite(speed)) {
            throw new InputException("--speed: must be a positive number, got " + speed);
        }
        if (width < 200) {
            throw new InputException("--width: must be at least 200 pixels, got " + width);
        }
        Scene s = new SceneLoader().resolve(scene);
        if (GraphicsEnvironment.isHeadless()) {
            spec.commandLine().getErr().println("conaim view: error: no display (headless); use `conaim sense --png` for images");
            return ConaimCli.EXIT_FAILURE;
        }
        PioneerWorld world = new PioneerWorld(s, PioneerModel.P3DX, SensingMode.CACHED, seed);
        new LiveViewer(world, drive, speed, width, seed).showAndWait();
        return ConaimCli.EXIT_OK;
    }
}

package io.github.conaim.app.cli;

import io.github.conaim.core.io.MemoryBudget;
import io.github.conaim.experiment.run.Checkpoint;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.Profile;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.run.ExperimentRun;
import io.github.conaim.experiment.run.GreedyDrive;
import io.github.conaim.experiment.study.Job;
import io.github.conaim.experiment.study.Reproduction;
import io.github.conaim.experiment.results.ResultsStore;
import io.github.conaim.learning.Action;
import io.github.conaim.sim.Overlay;
import io.github.conaim.app.report.Figures;
import io.github.conaim.sim.WorldRenderer;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.view.SimulationWindow;
import java.awt.GraphicsEnvironment;
import java.awt.event.KeyEvent;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import java.util.stream.Stream;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code conaim demo}: a trained agent driving in a live window by its learned policy (the profile's
 * test ε, 0 but for the deprecated calibrated profile), with its salience map
 * and attention winner drawn. The table comes from a stored run ({@code --results}) or from a short
 * training in process. {@code --frames N --png FILE} renders N cycles offscreen instead.
 */
@Command(name = "demo",
        header = "Watch a trained agent drive by its learned policy in a live window (or render frames to PNG).", mixinStandardHelpOptions = true,
        description = {"Train an agent (or load a stored run's table) and watch it drive in real time by its learned"
                + " policy (the profile's test epsilon: greedy under every profile but the deprecated calibrated),"
                + " with the salience strip and the winner's arrow.",
            "Keys: P pauses, R starts the next episode, Esc closes.",
            "Headless: --frames N --png FILE renders N cycles to a PNG instead.",
            "Example: conaim demo EXP02 --mode salience --episodes 300"})
final class DemoCommand implements Callable<Integer> {

    @Parameters(index = "0", arity = "0..1", paramLabel = "EXPERIMENT", defaultValue = "EXP02",
            completionCandidates = Candidates.Experiments.class,
            description = "${COMPLETION-CANDIDATES} (default ${DEFAULT-VALUE}), an experiment a --definition file"
                    + " defines, or a definition file (FILE.json) itself.")
    String experiment;

    @Option(names = "--definition", paramLabel = "FILE",
            description = "A JSON file defining an experiment of one's own (repeatable).")
    java.util.List<java.nio.file.Path> definitions = new java.util.ArrayList<>();

    @picocli.CommandLine.ParentCommand
    ConaimCli parent;

    @Option(names = "--mode", paramLabel = "MODE", completionCandidates = Candidates.Modes.class,
            description = "State mode: ${COMPLETION-CANDIDATES} (default the profile's: under the default profile"
                    + " task, focus for an attentive experiment and sonar-nearest for EXP01 and EXP04, study 4's picks;"
                    + " under the others the experiment's first, sonar for EXP01 and EXP04, salience for the others).")
    String mode;

    @Option(names = "--seed", paramLabel = "N", defaultValue = ConaimCli.DEFAULT_SEED, description = "Seed (default ${DEFAULT-VALUE}).")
    long seed;

    @Option(names = "--episodes", converter = Counts.Episodes.class, paramLabel = "N", defaultValue = "300",
            description = "Training episodes before driving (default ${DEFAULT-VALUE}); not with --results.")
    int episodes;

    @Option(names = "--config", paramLabel = "FILE",
            description = "JSON parameters of the training (see docs/reproduction-howto.md); not with --results.")
    Path config;

    @Option(names = "--profile", paramLabel = "PROFILE", converter = RunOptions.ProfileConverter.class,
            description = "Parameter profile of the training: ${COMPLETION-CANDIDATES} (default ${bundle:defaults.profile}, as"
                    + " every command; see docs/resolutions.md); not with --results.")
    Profile profile;

    /** @return the profile given, or {@link Profile#DEFAULT} */
    Profile profile() {
        return profile == null ? Profile.DEFAULT : profile;
    }

    @Option(names = "--results", paramLabel = "DIR",
            description = "Drive with the table of the stored run DIR/<EXP-mode>/seed-<n>/ (its final checkpoint)"
                    + " instead of training.")
    Path results;

    @Option(names = "--speed", paramLabel = "X", defaultValue = "1",
            description = "Simulated seconds per real second (default ${DEFAULT-VALUE}).")
    double speed;

    @Option(names = "--width", converter = Counts.Width.class, paramLabel = "PX", defaultValue = ConaimCli.DEFAULT_WIDTH,
            description = "Window or image width in pixels (default ${DEFAULT-VALUE}).")
    int width;

    @Option(names = "--frames", converter = Counts.Frames.class, paramLabel = "N", description = "Render N cycles offscreen (with --png), no window.")
    Integer frames;

    @Option(names = "--png", paramLabel = "FILE", description = "The image of the last of the --frames cycles (a PNG, and an SVG"
            + " beside it).")
    Path png;

    @Option(names = "--no-progress",
            description = "No progress on stderr while training (a bar on a terminal, plain lines otherwise).")
    boolean noProgress;

    @picocli.CommandLine.Mixin
    BodyOptions body;

    @Spec
    CommandSpec spec;

    /** The cycles a demo drives in CoppeliaSim without --frames: ten test episodes' worth at most. */
    static final int COPPELIA_FRAMES = 10_000;

    @Override
    public Integer call() throws Exception {
        Experiment id = RunCommand.experiment(parent, definitions, experiment);
        Configuration c = new Configuration(id, mode == null ? profile().defaultMode(id)
                : Configuration.parseMode(id, mode));
        checkArguments();
        PrintWriter out = spec.commandLine().getOut();
        if (body.coppelia()) {
            return demoInCoppelia(c, out);
        }
        if (frames == null && GraphicsEnvironment.isHeadless()) {
            spec.commandLine().getErr().println("conaim demo: error: no display (headless); use --frames N --png FILE"
                    + " to render offscreen");
            spec.commandLine().getErr().flush();
            return ConaimCli.EXIT_FAILURE;
        }
        Scene scene = id.loadScene();
        if (png != null) {
            new PathGuard().inputFile("--config", config)
                    .inputFolder("--results", results, rel -> true).outputFile("--png", png);
        }
        WorldRenderer sized = new WorldRenderer(scene, width);
        MemoryBudget.require("--width " + width + ": a " + sized.width() + "×" + sized.height() + " image",
                MemoryBudget.times(sized.width(), sized.height(), 4 * (png != null ? 2 : 3)));
        GreedyDrive drive = results != null ? stored(c, scene, out) : trained(c, scene, out);
        if (frames != null) {
            for (int f = 0; f < frames; f++) {
                drive.cycle();
            }
            Figures.writeWorld(new WorldRenderer(scene, width), drive.world(), overlay(drive), png);
            out.println(summary(drive));
            out.println("wrote " + png + " and " + Figures.svgOf(png));
            out.flush();
            return ConaimCli.EXIT_OK;
        }
        int periodMs = (int) Math.max(1, Math.round(drive.world().scene().world().cyclePeriodMs() / speed));
        new Window(drive, scene, periodMs, width).showAndWait();
        out.println(summary(drive));
        out.flush();
        return ConaimCli.EXIT_OK;
    }

    private void checkArguments() {
        if (seed < 0) {
            throw new InputException("--seed must not be negative, got " + seed);
        }
        if (seed > Job.MAX_SEED) {
            throw new InputException("--seed must be at most " + Job.MAX_SEED + ", got " + seed);
        }
        if (episodes <= 0) {
            throw new InputException("--episodes must be positive, got " + episodes);
        }
        if (!(speed > 0) || !Double.isFinite(speed)) {
            throw new InputException("--speed must be a positive number, got " + speed);
        }
        if (width < 200) {
            throw new InputException("--width must be at least 200 pixels, got " + width);
        }
        if (body.coppelia() && png != null) {
            throw new InputException("--png: not with --body coppelia (CoppeliaSim's own window shows the robot)");
        }
        if (!body.coppelia() && (frames == null) != (png == null)) {
            throw new InputException("--frames and --png go together: --frames N --png FILE");
        }
        if (frames != null && frames <= 0) {
            throw new InputException("--frames must be positive, got " + frames);
        }
        if (results != null && (config != null || profile != null
                || spec.commandLine().getParseResult().hasMatchedOption("--episodes"))) {
            throw new InputException("--results drives with the stored run's table and parameters: drop --episodes,"
                    + " --profile and --config");
        }
    }

    /**
     * Trains in our own world (or takes a stored run's table) and drives the Pioneer in CoppeliaSim
     * with it, {@code --frames} cycles (default {@value #COPPELIA_FRAMES}) paced at {@code --speed},
     * while CoppeliaSim's window shows it.
     */
    private int demoInCoppelia(Configuration c, PrintWriter out) throws Exception {
        Scene scene = c.experiment().loadScene();
        BodyOptions.Opened opened = new BodyOptions.Opened();
        io.github.conaim.coppelia.CoppeliaSettings settings = body.settings();
        try (opened) {
            java.util.function.Function<Scene, io.github.conaim.robot.SimulatedBody> bodies = s -> opened.open(s, settings);
            GreedyDrive drive = results != null ? stored(c, scene, out, bodies) : trained(c, scene, out, bodies);
            int n = frames != null ? frames : COPPELIA_FRAMES;
            long periodNs = Math.round(scene.world().cyclePeriodMs() * 1e6 / speed);
            long next = System.nanoTime();
            for (int f = 0; f < n; f++) {
                drive.cycle();
                next += periodNs;
                long wait = next - System.nanoTime();
                if (wait > 0) {
                    java.util.concurrent.TimeUnit.NANOSECONDS.sleep(wait);
                }
            }
            out.println(summary(drive) + " (in CoppeliaSim)");
            out.flush();
        }
        return ConaimCli.EXIT_OK;
    }

    private GreedyDrive stored(Configuration c, Scene scene, PrintWriter out) {
        return stored(c, scene, out, io.github.conaim.sim.SimOutsideCommunication::of);
    }

    private GreedyDrive trained(Configuration c, Scene scene, PrintWriter out) throws IOException {
        return trained(c, scene, out, io.github.conaim.sim.SimOutsideCommunication::of);
    }

    /** The final checkpoint of a stored run (or the last one of an interrupted run). */
    private GreedyDrive stored(Configuration c, Scene scene, PrintWriter out,
            java.util.function.Function<? super Scene, ? extends io.github.conaim.robot.SimulatedBody> bodies) {
        if (!Files.isDirectory(results)) {
            throw new InputException("--results " + results + ": no such directory");
        }
        Path run = new Job(c, seed).dir(results);
        Path cp = run.resolve(Reproduction.CHECKPOINT_DIR);
        Checkpoint k = Checkpoint.read(cp);
        if (k == null) {
            throw new InputException(cp + ": no trained table there; make one with: scripts/conaim run "
                    + c.experiment() + " --mode " + modeName(c) + " --seed " + seed + " --out " + results);
        }
        ExperimentConfig p = ExperimentConfig.parse(k.configJson(), cp.resolve(Checkpoint.MARKER).toString());
        String state = ResultsStore.isComplete(run) ? "complete" : "interrupted";
        out.println("demo: the table of " + run + " after episode " + k.nextEpisode() + " of " + p.episodes() + " ("
                + state + " run)");
        out.flush();
        return GreedyDrive.fromCheckpoint(c, p, scene, seed, cp, bodies);
    }

    /** Trains in process, in our own world, into a temporary checkpoint folder, and drives with the final table. */
    private GreedyDrive trained(Configuration c, Scene scene, PrintWriter out,
            java.util.function.Function<? super Scene, ? extends io.github.conaim.robot.SimulatedBody> bodies)
            throws IOException {
        ExperimentConfig base = profile().config(c);
        ExperimentConfig p = (config == null ? base : ExperimentConfig.load(config, base)).toBuilder()
                .episodes(episodes)
                .testRuns(0)
                .checkpointEvery(episodes) // only the final table is needed
                .build(config == null ? "command line" : config.toString());
        Path tmp = Files.createTempDirectory("conaim-demo-");
        try {
            Job job = new Job(c, seed);
            long t0 = System.nanoTime();
            try (ProgressReporter bar = new ProgressReporter("training " + job, List.of(job), p.episodes(), 0,
                    !noProgress, System.err)) {
                new ExperimentRun(c, p, scene, seed, tmp)
                        .withProgress((phase, done, total, mean) -> bar.progress(job, phase, done, total, mean))
                        .run();
            }
            out.printf(Locale.ROOT, "demo: trained %s seed %d for %d episodes in %.1f s%n", c.slug(), seed,
                    p.episodes(), (System.nanoTime() - t0) / 1e9);
            out.flush();
            return GreedyDrive.fromCheckpoint(c, p, scene, seed, tmp, bodies);
        } finally {
            deleteTree(tmp);
        }
    }

    private static void deleteTree(Path dir) {
        try (Stream<Path> files = Files.walk(dir)) {
            for (Path f : files.sorted(Comparator.reverseOrder()).toList()) {
                Files.deleteIfExists(f);
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot remove " + dir + ": " + e.getMessage(), e);
        }
    }

    private static String modeName(Configuration c) {
        return c.mode().name().toLowerCase(Locale.ROOT).replace('_', '-');
    }

    static Overlay overlay(GreedyDrive d) {
        Action a = d.lastAction();
        String caption = String.format(Locale.ROOT, "%s greedy  episode %d  step %d  %s  reward %.1f%s",
                d.configuration().slug(), d.episode(), d.steps(), a == null ? "-" : a.name(), d.episodeReward(),
                d.episodeEnded() ? (d.lastEpisodeCollided() ? "  COLLIDED" : "  ACTION LIMIT") : "");
        return new Overlay(false, true, d.winner(), d.salience(), d.trajectory(), caption);
    }

    static String summary(GreedyDrive d) {
        StringBuilder sb = new StringBuilder();
        sb.append(d.configuration().slug()).append(": ").append(d.cycles()).append(" cycles, episode ")
                .append(d.episode()).append(", ").append(d.episodesEnded()).append(" ended (")
                .append(d.collisions()).append(" collisions); actions");
        int[] n = d.actionCounts();
        for (int i = 0; i < n.length; i++) {
            sb.append(' ').append(d.configuration().experiment().actions().get(i).name()).append('=').append(n[i]);
        }
        return sb.toString();
    }

    /** The live window: one cycle per timer tick; the end of an episode stays on screen for a second. */
    private static final class Window {
        private static final int HOLD_TICKS = 10;
        private final GreedyDrive drive;
        private final WorldRenderer renderer;
        private final int periodMs;
        private boolean paused;
        private int held;

        Window(GreedyDrive drive, Scene scene, int periodMs, int width) {
            this.drive = drive;
            this.renderer = new WorldRenderer(scene, width);
            this.periodMs = periodMs;
        }

        private void tick() {
            if (paused) {
                return;
            }
            if (drive.episodeEnded() && drive.episode() >= 0 && held < HOLD_TICKS) {
                held++;
                return;
            }
            held = 0;
            drive.cycle();
        }

        void showAndWait() throws InterruptedException {
            SimulationWindow.showAndWait("conaim demo: " + drive.configuration().slug(), renderer.width(),
                    renderer.height(), periodMs, this::tick, g -> {
                        Overlay o = overlay(drive);
                        renderer.paint(g, drive.world(), paused ? o.withCaption(o.caption() + "  PAUSED") : o);
                    }, code -> {
                        if (code == KeyEvent.VK_P) {
                            paused = !paused;
                        } else if (code == KeyEvent.VK_R) {
                            drive.skipEpisode();
                        }
                    });
        }
    }
}

package io.github.conaim.app.report;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import io.github.conaim.attention.ExponentialInhibitionOfReturn;
import io.github.conaim.attention.IorParameters;
import io.github.conaim.experiment.validation.TopDownValidation;
import io.github.conaim.robot.SonarHeadings;
import io.github.conaim.core.io.AtomicFiles;
import io.github.conaim.experiment.validation.ValidationExperiment;
import io.github.conaim.experiment.validation.ValidationExperiment.Result;
import io.github.conaim.experiment.validation.ValidationExperiment.Settings;
import io.github.conaim.experiment.validation.ValidationMetrics;
import io.github.conaim.experiment.validation.ValidationSample;
import io.github.conaim.experiment.validation.ValidationSample.MapKind;
import io.github.conaim.piaget.design.CriterionResult;
import io.github.conaim.piaget.design.Evaluation;
import io.github.conaim.piaget.design.ExperimentDesign;
import io.github.conaim.piaget.design.ThesisDesigns;
import io.github.conaim.sensory.pioneer.DirectionScore;
import io.github.conaim.sim.PioneerWorld;
import io.github.conaim.sim.Overlay;
import io.github.conaim.sim.WorldRenderer;
import io.github.conaim.sim.scene.Scene;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * The attentional modules validation (thesis §6.6) as a set of runs and the files they make: for
 * each direction score, a run with SPEC §5's inhibition of return and a control without it; per
 * run a CSV trace; one {@code summary.json}; plots (PNG and SVG) of the IOR runs (salience and attentional
 * maps over time with the winner, the attentional course around winners) and a frame of the
 * scene; and a markdown report whose every number comes from the runs. Deterministic: the same
 * scene and settings give the same files byte for byte.
 */
public final class ValidationReport {

    /** Width of the scene frames, px (the maps are {@link ValidationPlots#WIDTH}). */
    public static final int FRAME_WIDTH = 560;
    /** Summary file name. */
    public static final String SUMMARY = "summary.json";

    private static final ObjectMapper JSON = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);

    private final Scene scene;
    private final double seconds;
    private final List<Result> results;
    private final Map<String, Frame> frames;
    private final TopDownValidation topDown;

    /** A scene frame drawn twice: the image for the PNG and the SVG of the same drawing. */
    private record Frame(BufferedImage image, byte[] svg) {
    }
    private final Map<String, String> frameCaptions;

    private ValidationReport(Scene scene, double seconds, List<Result> results, Map<String, Frame> frames,
            Map<String, String> frameCaptions, TopDownValidation topDown) {
        this.scene = scene;
        this.topDown = topDown;
        this.seconds = seconds;
        this.results = List.copyOf(results);
        this.frames = frames;
        this.frameCaptions = frameCaptions;
    }

    /**
     * Runs the validation's protocol ({@link ValidationExperiment#runProtocol}), capturing a frame
     * of each IOR run, and reports it.
     *
     * @param scene   the scene (normally the standard {@code validation})
     * @param seconds simulated seconds per run
     * @param scores  the direction scores, in report order
     * @param seed    the world's seed
     * @return the runs
     */
    public static ValidationReport run(Scene scene, double seconds, List<DirectionScore> scores, long seed) {
        return run(scene, seconds, scores, seed, (index, total, slug) -> { });
    }

    /** Told when each direction score's pair of runs starts, for a command's progress line. */
    @FunctionalInterface
    public interface Progress {
        /**
         * @param index the pair about to start, from 0
         * @param total the pairs: one per direction score (its run with IOR, then its no-IOR control)
         * @param slug  the run with IOR, e.g. {@code rarity-ior}
         */
        void starting(int index, int total, String slug);
    }

    /**
     * {@link #run(Scene, double, List, long)}, telling {@code progress} as each score's pair of runs starts.
     *
     * @param progress told before each run
     * @return the report
     */
    public static ValidationReport run(Scene scene, double seconds, List<DirectionScore> scores, long seed,
            Progress progress) {
        Map<String, FrameCapture> captures = new LinkedHashMap<>();
        int total = scores.size();
        List<Result> results = ValidationExperiment.runProtocol(scene, seconds, scores, seed, on -> {
            progress.starting(captures.size(), total, on.slug());
            FrameCapture capture = new FrameCapture(scene, frameTimeMs(seconds), on.score());
            captures.put(on.slug(), capture);
            return capture;
        });
        Map<String, Frame> frames = new LinkedHashMap<>();
        Map<String, String> captions = new LinkedHashMap<>();
        captures.forEach((slug, capture) -> {
            if (capture.image != null) {
                frames.put(slug, new Frame(capture.image, capture.svg));
                captions.put(slug, capture.caption);
            }
        });
        return new ValidationReport(scene, seconds, results, frames, captions,
                TopDownValidation.run(scene, seconds, seed));
    }

    /** The frame shows the first cycle from a quarter of the run (at most 30 s) whose winner points at the robot. */
    private static long frameTimeMs(double seconds) {
        return Math.round(Math.min(30.0, seconds / 4) * 1000.0);
    }

    /** Renders the first cycle at or after a time whose winner points at the robot, else the cycle at that time. */
    private static final class FrameCapture implements ValidationExperiment.CycleListener {
        private final WorldRenderer renderer;
        private final long fromMs;
        private final DirectionScore score;
        private BufferedImage image;
        private byte[] svg;
        private String caption;
        private boolean matched;

        FrameCapture(Scene scene, long fromMs, DirectionScore score) {
            this.renderer = new WorldRenderer(scene, FRAME_WIDTH);
            this.fromMs = fromMs;
            this.score = score;
        }

        @Override
        public void cycle(PioneerWorld world, ValidationSample s) {
            if (matched || s.tMs() < fromMs) {
                return;
            }
            boolean at = s.winnerAtRobot();
            if (image == null || at) {
                caption = String.format(Locale.ROOT, "%s  t = %.1f s  winner %s%s", score, s.tMs() / 1000.0,
                        s.hasWinner() ? Integer.toString(s.winner()) : "none",
                        s.robotInView() ? "  (robot at " + s.robotIndex() + ")" : "  (robot behind)");
                double[] l = s.map(MapKind.SALIENCE);
                Overlay o = Overlay.SENSORS.withWinner(s.winner()).withCaption(caption);
                Overlay overlay = l == null ? o : o.withSalience(l);
                image = renderer.render(world, overlay);
                svg = Figures.svg(renderer.width(), renderer.height(), g -> renderer.paint(g, world, overlay));
                matched = at;
            }
        }
    }

    /** @return the runs, IOR run then its control for each score */
    public List<Result> results() {
        return results;
    }

    /** @return the top-down map's validation (beyond the thesis), run with the protocol */
    public TopDownValidation topDown() {
        return topDown;
    }

    /** @return the validation design's criteria evaluated on a run */
    public static Evaluation evaluate(Result r) {
        return ThesisDesigns.validation().evaluate(r.metrics().designMetrics());
    }

    // ---------------------------------------------------------------- files

    /** File names of a run's plots (IOR runs only): salience, attentional, frame; and the shared course plot. */
    static String salienceFile(Settings s) {
        return "salience-" + s.slug() + ".png";
    }

    static String attentionalFile(Settings s) {
        return "attentional-" + s.slug() + ".png";
    }

    static String frameFile(Settings s) {
        return "frame-" + s.slug() + ".png";
    }

    static String courseFile() {
        return "course.png";
    }

    static String topDownGoalFile() {
        return "topdown-goal.png";
    }

    static String topDownWeightFile() {
        return "topdown-weight.png";
    }

    static String traceFile(Settings s) {
        return "trace-" + s.slug() + ".csv";
    }

    /**
     * Writes every trace, the summary and the plots into {@code dir}.
     *
     * @return the PNG files written, in report order (each has its SVG beside it)
     * @throws UncheckedIOException naming a file that cannot be written
     */
    public List<Path> write(Path dir) {
        Plotting.require();
        List<Path> pngs = new ArrayList<>();
        for (Result r : results) {
            AtomicFiles.writeString(dir.resolve(traceFile(r.settings())), csv(r));
            if (r.settings().ior()) {
                Path sal = dir.resolve(salienceFile(r.settings()));
                ValidationPlots.map("Salience map L and winner, " + r.settings().score() + ", IOR on", r,
                        MapKind.SALIENCE, sal);
                Path att = dir.resolve(attentionalFile(r.settings()));
                ValidationPlots.map("Attentional map M and winner, " + r.settings().score() + ", IOR on", r,
                        MapKind.ATTENTIONAL, att);
                pngs.add(sal);
                pngs.add(att);
                Frame frame = frames.get(r.settings().slug());
                if (frame != null) {
                    Path f = dir.resolve(frameFile(r.settings()));
                    WorldRenderer.writePng(frame.image(), f);
                    AtomicFiles.writeBytes(Figures.svgOf(f), frame.svg());
                    pngs.add(f);
                }
            }
        }
        Path course = dir.resolve(courseFile());
        ValidationPlots.course("Attentional map at the winner's index after it fires", results, ior(), course);
        pngs.add(course);
        Path goal = dir.resolve(topDownGoalFile());
        TopDownPlots.goal("Top-down map, no salient stimulus: the winner against the goal", topDown, goal);
        pngs.add(goal);
        Path weight = dir.resolve(topDownWeightFile());
        TopDownPlots.weight("Top-down map against a salient stimulus: who wins, by the top-down weight", topDown,
                weight);
        pngs.add(weight);
        AtomicFiles.writeString(dir.resolve(SUMMARY), summaryJson());
        return pngs;
    }

    /**
     * Writes the markdown report to {@code report} and copies the plots and the summary into the
     * folder next to it named after it ({@code docs/validation.md} → {@code docs/validation/}).
     *
     * @param report  the markdown file
     * @param pngs    the plots {@link #write} made
     * @param outDir  the folder {@link #write} wrote (its summary is copied too)
     * @param command the command line that made them, quoted in the report
     */
    public void writeReport(Path report, List<Path> pngs, Path outDir, String command) {
        String base = report.getFileName().toString().replaceFirst("\\.md$", "");
        Path parent = report.toAbsolutePath().getParent();
        Path figures = parent.resolve(base);
        try {
            Files.createDirectories(figures);
            for (Path p : pngs) {
                if (!Files.isSameFile(p.toAbsolutePath().getParent(), figures)) {
                    for (Path f : List.of(p, Figures.svgOf(p))) {
                        Files.copy(f, figures.resolve(f.getFileName()), StandardCopyOption.REPLACE_EXISTING);
                    }
                }
            }
            Path summary = outDir.resolve(SUMMARY);
            if (!Files.isSameFile(outDir.toAbsolutePath(), figures)) {
                Files.copy(summary, figures.resolve(SUMMARY), StandardCopyOption.REPLACE_EXISTING);
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot copy the figures into " + figures + ": " + e.getMessage(), e);
        }
        AtomicFiles.writeString(report, markdown(base + "/", command));
    }

    /** A markdown image that links its SVG (for print). */
    private static String image(String alt, String png) {
        return "[![" + alt + "](" + png + ")](" + png.replaceFirst("\\.png$", ".svg") + ")\n\n";
    }

    private static IorParameters ior() {
        return io.github.conaim.attention.pioneer.AttentionParameters.DEFAULTS.ior();
    }

    /** @return one row per cycle: time, winner, robot, then the five maps */
    public static String csv(Result r) {
        return ValidationTraceCsv.format(r);
    }

    /** @return the settings and metrics of every run, as JSON */
    public String summaryJson() {
        Map<String, Object> root = new LinkedHashMap<>();
        root.put("experiment", "thesis §6.6 attentional modules validation");
        root.put("scene", scene.name());
        root.put("seconds", seconds);
        List<Object> runs = new ArrayList<>();
        for (Result r : results) {
            ValidationMetrics m = r.metrics();
            Map<String, Object> o = new LinkedHashMap<>();
            o.put("run", r.settings().slug());
            o.put("directionScore", r.settings().score().name());
            o.put("ior", r.settings().ior());
            o.put("seed", r.settings().seed());
            o.put("cycles", m.cycles());
            o.put("periodMs", m.periodMs());
            o.put("cyclesWithWinner", m.cyclesWithWinner());
            o.put("recordedWinners", m.recordedWinners());
            o.put("switches", m.switches());
            o.put("switchesPerMinute", m.switchesPerMinute());
            o.put("meanDwellSeconds", m.meanDwellSeconds());
            o.put("winnerCycles", m.winnerCycles());
            o.put("recordedPerIndex", m.recordedPerIndex());
            o.put("distinctIndices", m.distinctIndices());
            o.put("robotInViewCycles", m.robotInViewCycles());
            o.put("winnerAndRobotCycles", m.winnerAndRobotCycles());
            o.put("winnerAtRobotCycles", m.winnerAtRobotCycles());
            o.put("atRobotShare", m.atRobotShare());
            o.put("chanceAtRobot", m.chanceAtRobot());
            o.put("staticWinnerCycles", m.staticWinnerCycles());
            o.put("recordedAtRobot", m.recordedAtRobot());
            o.put("courseWinners", m.courseWinners());
            o.put("courseMeanBeforePre", m.preMean());
            o.put("excitationPeak", m.excitationPeak());
            o.put("inhibitionTrough", m.inhibitionTrough());
            o.put("courseMean", m.courseMean());
            o.put("design", m.designMetrics());
            o.put("designCriteriaPassed", evaluate(r).passed());
            runs.add(o);
        }
        root.put("runs", runs);
        root.put("topDown", topDownJson());
        try {
            return JSON.writeValueAsString(root) + "\n";
        } catch (JsonProcessingException e) {
            throw new IllegalStateException("cannot write the summary: " + e.getMessage(), e);
        }
    }

    // ---------------------------------------------------------------- markdown

    /**
     * @param figures the figures' folder as the report links to it (e.g. {@code "validation/"})
     * @param command the command line that made the runs
     * @return the report
     */
    public String markdown(String figures, String command) {
        StringBuilder md = new StringBuilder();
        Result first = results.get(0);
        ValidationMetrics m0 = first.metrics();
        IorParameters ior = ior();
        ExponentialInhibitionOfReturn course = new ExponentialInhibitionOfReturn(ior);
        double lonePeak = 1.0;
        double loneTrough = 1.0;
        for (long d = 0; d <= ior.courseMs(); d++) {
            lonePeak = Math.max(lonePeak, 1.0 + course.amplitude(d));
            loneTrough = Math.min(loneTrough, 1.0 + course.amplitude(d));
        }
        md.append("# Attentional modules validation (thesis §6.6)\n\n");
        md.append("<!-- Generated by `").append(command).append("`. Do not edit by hand: every number below comes"
                + " from the runs. -->\n\n");
        md.append("The thesis's first check of CONAIM in CST (§6.6, SPEC §7): an immobile attentive Pioneer with"
                + " sonars and laser stands among static walls and coloured objects while a second Pioneer runs the"
                + " Braitenberg controller around it; the bottom-up pathway (laser + sonars → F1, F2 → combined map"
                + " → salience map → decision making with inhibition of return) must produce the maps and winners,"
                + " and attention must move with IOR. Class `io.github.conaim.experiment.validation.ValidationExperiment`,"
                + " mind `ValidationAgent` (the deployment of design `VALIDATION`, see [methodology](methodology.md)).\n\n");
        setup(md, first, m0, ior, lonePeak, loneTrough);
        results(md, first, m0, ior, lonePeak, loneTrough);
        iorMovesAttention(md, first, m0, ior, lonePeak, loneTrough);
        criteria(md);
        figures(md, figures);
        md.append("## Files\n\n");
        md.append("The command writes, into its output folder, one CSV trace per run (`trace-<run>.csv`: time,"
                + " winner, whether it was recorded, the Braitenberg robot's pose, bearing, distance and index, and the"
                + " five maps of 8 values), `").append(SUMMARY).append("` with every number above, and the plots"
                + " (PNG, and SVG for print); with `--report` it also copies the plots and the summary next to the report. The traces are not"
                + " committed: rerun the command to get them (the runs are deterministic).\n\n");
        md.append("Reproduce:\n\n```\n").append(command).append("\n```\n");
        return md.toString();
    }

    private void setup(StringBuilder md, Result first, ValidationMetrics m0, IorParameters ior, double lonePeak, double loneTrough) {
        md.append("## Setup\n\n");
        md.append("| | |\n|---|---|\n");
        md.append("| scene | `").append(scene.name()).append("` (").append(scene.source()).append(") |\n");
        md.append("| duration | ").append(num(seconds, 1)).append(" s simulated = ").append(m0.cycles())
                .append(" cycles of ").append(m0.periodMs()).append(" ms; the mind steps, then the world |\n");
        md.append("| runs | per direction score (SPEC §4: AGREEMENT = count/N as eq. 6.2 prints, RARITY = 1 − count/N):"
                + " IOR on (SPEC §5) and a control with IOR off (`NoInhibitionOfReturn`: winners stay active as long,"
                + " M stays 1) |\n");
        md.append("| IOR | pre ").append(ior.preMs()).append(" ms, excitation ").append(ior.excitationMs())
                .append(" ms, inhibition ").append(ior.inhibitionMs()).append(" ms, τS ").append(num(ior.tauSMs(), 0))
                .append(" ms, τM ").append(num(ior.tauMMs(), 0)).append(" ms, σ ").append(num(ior.sigma(), 2))
                .append(" index; a lone winner's M peaks at ").append(num(lonePeak, 3)).append(" and dips to ")
                .append(num(loneTrough, 3)).append(" |\n");
        md.append("| robot direction | ground-truth bearing of the Braitenberg robot from the attentive robot's"
                + " heading, mapped to the nearest sonar heading (").append(headings()).append("); counted only when"
                + " it is in the front half-plane (|bearing| ≤ 90°), the field the laser and the salience map cover."
                + " A winner *points at the robot* when it is that index; every other winner points at static scenery."
                + " Chance = Σ P(winner = i)·P(robot at i) over the same cycles |\n\n");
    }

    private void results(StringBuilder md, Result first, ValidationMetrics m0, IorParameters ior, double lonePeak, double loneTrough) {
        md.append("## Results\n\n");
        md.append("| measure |");
        for (Result r : results) {
            md.append(' ').append(label(r.settings())).append(" |");
        }
        md.append("\n|---|");
        results.forEach(r -> md.append("---:|"));
        md.append('\n');
        row(md, "cycles with a winner", r -> r.metrics().cyclesWithWinner() + " / " + r.metrics().cycles());
        row(md, "winners recorded (appended to the active list)", r -> Integer.toString(r.metrics().recordedWinners()));
        row(md, "winner switches", r -> Integer.toString(r.metrics().switches()));
        row(md, "switches per minute", r -> num(r.metrics().switchesPerMinute(), 1));
        row(md, "mean time on one index, s", r -> num(r.metrics().meanDwellSeconds(), 2));
        row(md, "indices that won", r -> r.metrics().distinctIndices() + " of " + r.initialM().length);
        row(md, "cycles with the robot in front", r -> Integer.toString(r.metrics().robotInViewCycles()));
        row(md, "winner points at the robot, cycles (share of cycles with the robot in front)",
                r -> r.metrics().winnerAtRobotCycles() + " (" + pct(r.metrics().atRobotShare()) + ")");
        row(md, "chance level of that share", r -> pct(r.metrics().chanceAtRobot()));
        row(md, "winner points at static scenery, cycles", r -> Integer.toString(r.metrics().staticWinnerCycles()));
        row(md, "recorded winners at the robot when they fired",
                r -> r.metrics().recordedAtRobot() + " of " + r.metrics().recordedWinners());
        row(md, "mean M at the winner, Δ < pre", r -> num(r.metrics().preMean(), 3));
        row(md, "mean M at the winner, peak in excitation", r -> num(r.metrics().excitationPeak(), 3));
        row(md, "mean M at the winner, trough in inhibition", r -> num(r.metrics().inhibitionTrough(), 3));
        row(md, "winners averaged for the course", r -> Integer.toString(r.metrics().courseWinners()));
        row(md, "cycles with M < 1 at a winner in its inhibition period",
                r -> Integer.toString(r.metrics().inhibitedCycles()));
        md.append('\n');

        md.append("**Winners by index** (share of the cycles with a winner; index 0 = +90° left … 7 = −90° right):\n\n");
        md.append("| run |");
        for (int i = 0; i < first.initialM().length; i++) {
            md.append(' ').append(i).append(" (").append(num(SonarHeadings.degrees()[i], 0)).append("°) |");
        }
        md.append("\n|---|");
        for (int i = 0; i < first.initialM().length; i++) {
            md.append("---:|");
        }
        md.append('\n');
        for (Result r : results) {
            md.append("| ").append(label(r.settings())).append(" |");
            for (double s : r.metrics().winnerShare()) {
                md.append(' ').append(pct(s)).append(" |");
            }
            md.append('\n');
        }
        md.append('\n');
    }

    private void iorMovesAttention(StringBuilder md, Result first, ValidationMetrics m0, IorParameters ior, double lonePeak, double loneTrough) {
        md.append("## Does IOR move attention?\n\n");
        for (int k = 0; k + 1 < results.size(); k += 2) {
            Result on = results.get(k);
            Result off = results.get(k + 1);
            ValidationMetrics a = on.metrics();
            ValidationMetrics b = off.metrics();
            md.append("- **").append(on.settings().score()).append("**: with IOR the winner switches ")
                    .append(a.switches()).append(" times (").append(num(a.switchesPerMinute(), 1))
                    .append(" per minute) over ").append(a.distinctIndices()).append(" indices; without it ")
                    .append(b.switches()).append(" times (").append(num(b.switchesPerMinute(), 1))
                    .append(" per minute) over ").append(b.distinctIndices()).append(" indices, ");
            if (b.switches() > 0) {
                md.append(num((double) a.switches() / b.switches(), 1)).append("× fewer");
            } else {
                md.append("never");
            }
            md.append(". With IOR, M at a winner's index averages ").append(num(a.preMean(), 3))
                    .append(" before its course starts, rises to ").append(num(a.excitationPeak(), 3))
                    .append(" during excitation and falls to ").append(num(a.inhibitionTrough(), 3))
                    .append(" during inhibition (a lone winner: ").append(num(lonePeak, 3)).append(" and ")
                    .append(num(loneTrough, 3)).append("; overlapping winners blur the mean); without it M stays ")
                    .append(num(b.excitationPeak(), 3)).append(". The winner points at the Braitenberg robot in ")
                    .append(pct(a.atRobotShare())).append(" of the cycles with the robot in front with IOR and ")
                    .append(pct(b.atRobotShare())).append(" without (chance ").append(pct(a.chanceAtRobot()))
                    .append(" and ").append(pct(b.chanceAtRobot())).append(").\n");
        }
        md.append('\n');
    }

    private void criteria(StringBuilder md) {
        md.append("## The design's criteria\n\n");
        ExperimentDesign design = ThesisDesigns.validation();
        md.append("Design `").append(design.id()).append("` (step 6 of the methodology) evaluated on each run:\n\n");
        md.append("| criterion | condition |");
        results.forEach(r -> md.append(' ').append(label(r.settings())).append(" |"));
        md.append("\n|---|---|");
        results.forEach(r -> md.append("---|"));
        md.append('\n');
        List<Evaluation> evaluations = results.stream().map(ValidationReport::evaluate).toList();
        for (int c = 0; c < design.criteria().size(); c++) {
            md.append("| ").append(design.criteria().get(c).name()).append(" | `")
                    .append(design.criteria().get(c).condition()).append("` |");
            for (Evaluation e : evaluations) {
                CriterionResult cr = e.results().get(c);
                md.append(' ').append(cr.outcome()).append(": ").append(cr.explanation()).append(" |");
            }
            md.append('\n');
        }
        md.append("\nThe IOR-off control is expected to fail the inhibition criterion: that is what it removes.\n\n");
    }

    private void figures(StringBuilder md, String figures) {
        md.append("## Figures\n\n");
        for (Result r : results) {
            if (!r.settings().ior()) {
                continue;
            }
            Settings s = r.settings();
            md.append("### ").append(s.score()).append(", IOR on\n\n");
            md.append(image("salience map over time", figures + salienceFile(s)));
            md.append(image("attentional map over time", figures + attentionalFile(s)));
            if (frames.containsKey(s.slug())) {
                md.append(image("scene frame", figures + frameFile(s)));
                md.append("Frame: ").append(frameCaptions.get(s.slug())).append(". Laser rays in red, sonar cones in"
                        + " green, the winner's direction as the orange arrow, the salience map as the bar strip.\n\n");
            }
        }
        md.append("### Attentional course around winners\n\n");
        md.append(image("attentional course", figures + courseFile()));
        md.append(topDownMarkdown(figures));
    }

    private interface Cell {
        String of(Result r);
    }

    private void row(StringBuilder md, String name, Cell cell) {
        md.append("| ").append(name).append(" |");
        for (Result r : results) {
            md.append(' ').append(cell.of(r)).append(" |");
        }
        md.append('\n');
    }

    private Map<String, Object> topDownJson() {
        return TopDownMarkdown.json(topDown);
    }

    private String topDownMarkdown(String figures) {
        return TopDownMarkdown.section(topDown, image("winner against the goal, no stimulus",
                figures + topDownGoalFile()), image("who wins by the top-down weight", figures + topDownWeightFile()));
    }

    private static String label(Settings s) {
        return s.score() + (s.ior() ? ", IOR" : ", no IOR");
    }

    private static String headings() {
        StringBuilder sb = new StringBuilder();
        double[] d = SonarHeadings.degrees();
        for (int i = 0; i < d.length; i++) {
            sb.append(i == 0 ? "" : ", ").append(i).append(": ").append(num(d[i], 0)).append("°");
        }
        return sb.toString();
    }

    private static String num(double v, int decimals) {
        if (Double.isNaN(v)) {
            return "undefined";
        }
        return String.format(Locale.ROOT, "%." + decimals + "f", v);
    }

    private static String pct(double share) {
        return num(100.0 * share, 1) + "%";
    }
}

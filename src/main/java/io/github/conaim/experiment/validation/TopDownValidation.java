package io.github.conaim.experiment.validation;

import io.github.conaim.agent.CycleDriver;
import io.github.conaim.attention.ExponentialInhibitionOfReturn;
import io.github.conaim.attention.InhibitionOfReturn;
import io.github.conaim.attention.NoInhibitionOfReturn;
import io.github.conaim.attention.Winner;
import io.github.conaim.attention.pioneer.AttentionParameters;
import io.github.conaim.attention.pioneer.AttentionPathway;
import io.github.conaim.attention.pioneer.TopDownFeatureMapCodelet;
import io.github.conaim.attention.pioneer.TopDownParameters;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import io.github.conaim.robot.codelets.GetLaserCodelet;
import io.github.conaim.robot.codelets.GetSonarCodelet;
import io.github.conaim.sensory.pioneer.PioneerFeatureParameters;
import io.github.conaim.sim.PioneerModel;
import io.github.conaim.sim.PioneerWorld;
import io.github.conaim.sim.SensingMode;
import io.github.conaim.sim.SimOutsideCommunication;
import io.github.conaim.sim.scene.Scene;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;

/**
 * The top-down map (beyond the thesis) validated in the style of §6.6, measured: (a) with no
 * salient stimulus the winner follows the goal; (b) with a salient stimulus bottom-up wins unless
 * the top-down weight is raised. Three measurements, each on the Pioneer pathway
 * ({@link AttentionPathway}) with {@link TopDownParameters#on(double)} and a written goal:
 *
 * <ul>
 *   <li>{@link #goalRuns()}: uniform readings (sonar 1 m, saturated; laser 10 m), so that no
 *       direction is salient; the goal moves through {@link #GOAL_SEQUENCE}, each held
 *       {@link #GOAL_HOLD_MS}; weight {@link #GOAL_WEIGHT}; IOR on (SPEC §5) and the no-IOR control.
 *   <li>{@link #fixedSweep(boolean)}: the same readings with one salient laser ray (0 m, the first
 *       of direction {@link #STIMULUS}'s slice) and the goal fixed at {@link #FIXED_GOAL}, for each
 *       weight of {@link #fixedWeights()}, with and without IOR. Analytically (see
 *       {@code TopDownValidationTest}) the goal outweighs the stimulus when w &gt; {@link #MARGIN}.
 *   <li>{@link #sceneSweep()}: the validation scene itself (walls, objects, the Braitenberg robot;
 *       the attentive robot immobile), the goal fixed at {@link #SCENE_GOAL} (10°, a direction
 *       bottom-up rarely picks there), IOR on, for each weight of {@link #sceneWeights()}.
 * </ul>
 *
 * Every run steps its mind (and, in the scene, its world) through a {@link CycleDriver}: the mind
 * first, then the world, as every run; a collision does not stop a run. The report
 * ({@code app.report.TopDownMarkdown}, {@code TopDownPlots}) only reads these numbers.
 * Deterministic: the same scene, duration and seed give the same numbers.
 */
public final class TopDownValidation {

    /** The directions. */
    public static final int N = 8;
    /** The goal directions of the no-stimulus run, in order. */
    public static final List<Integer> GOAL_SEQUENCE = List.of(5, 2, 7, 0, 3, 6, 1, 4);
    /** How long each goal is held in the no-stimulus run, ms (longer than SPEC §5's 4 s to inhibition). */
    public static final long GOAL_HOLD_MS = 6000;
    /** The top-down weight of the no-stimulus run. */
    public static final double GOAL_WEIGHT = 0.5;
    /** The salient direction of the fixed-readings sweep. */
    public static final int STIMULUS = 1;
    /** The goal of the fixed-readings sweep. */
    public static final int FIXED_GOAL = 5;
    /** The weight past which the goal outweighs the one-ray stimulus: C[1] − C[5] = 178/180 without it. */
    public static final double MARGIN = 178.0 / 180.0;
    /** Simulated time of each fixed-readings sweep run, ms. */
    public static final long FIXED_RUN_MS = 30_000;
    /** The goal of the scene sweep: sonar direction 3 (10°). */
    public static final int SCENE_GOAL = 3;

    private static final int PERIOD_MS = 100;

    /**
     * One cycle of the no-stimulus run.
     *
     * @param timeMs   the cycle's time
     * @param goal     the goal direction
     * @param winner   the winner, or −1
     * @param recorded the origin of the winner recorded this cycle, or null when none was
     */
    public record Cycle(long timeMs, int goal, int winner, Winner.Origin recorded) {
    }

    /**
     * The no-stimulus run with or without IOR.
     *
     * @param ior    whether SPEC §5's inhibition of return was on
     * @param cycles one per cycle
     */
    public record GoalRun(boolean ior, List<Cycle> cycles) {

        /** @return cycles whose winner is the goal */
        public int atGoal() {
            return (int) cycles.stream().filter(c -> c.winner() == c.goal()).count();
        }

        /** @return cycles with a winner */
        public int withWinner() {
            return (int) cycles.stream().filter(c -> c.winner() >= 0).count();
        }

        /** @return winners recorded */
        public int recorded() {
            return (int) cycles.stream().filter(c -> c.recorded() != null).count();
        }

        /** @return winners recorded that the goal caused */
        public int endogenous() {
            return (int) cycles.stream().filter(c -> c.recorded() == Winner.Origin.ENDOGENOUS).count();
        }

        /** @return the cycles after each goal change before the winner first is the new goal */
        public int lagCycles() {
            int lag = 0;
            int previous = -2;
            boolean reached = true;
            for (Cycle c : cycles) {
                if (c.goal() != previous) {
                    previous = c.goal();
                    reached = false;
                }
                if (!reached && c.winner() == c.goal()) {
                    reached = true;
                }
                if (!reached) {
                    lag++;
                }
            }
            return lag;
        }
    }

    /**
     * One run of a weight sweep.
     *
     * @param weight     the top-down weight
     * @param cycles     cycles run
     * @param atGoal     cycles whose winner is the goal
     * @param atStimulus cycles whose winner is the stimulus (fixed readings; −1 in the scene)
     * @param recorded   winners recorded
     * @param endogenous winners recorded that the goal caused
     * @param first      the first recorded winner's origin, or null
     */
    public record Point(double weight, int cycles, int atGoal, int atStimulus, int recorded, int endogenous,
            Winner.Origin first) {

        /** @return the share of the recorded winners the goal caused, NaN without winners */
        public double endogenousShare() {
            return recorded == 0 ? Double.NaN : endogenous / (double) recorded;
        }

        /** @return the share of the cycles whose winner is the goal */
        public double atGoalShare() {
            return cycles == 0 ? Double.NaN : atGoal / (double) cycles;
        }
    }

    private final List<GoalRun> goalRuns;
    private final List<Point> fixedIor;
    private final List<Point> fixedNoIor;
    private final List<Point> scene;
    private final String sceneName;
    private final double sceneSeconds;

    private TopDownValidation(List<GoalRun> goalRuns, List<Point> fixedIor, List<Point> fixedNoIor, List<Point> scene,
            String sceneName, double sceneSeconds) {
        this.goalRuns = goalRuns;
        this.fixedIor = fixedIor;
        this.fixedNoIor = fixedNoIor;
        this.scene = scene;
        this.sceneName = sceneName;
        this.sceneSeconds = sceneSeconds;
    }

    /** @return the fixed-readings sweep's weights: 0 to 3 by 0.1 */
    public static double[] fixedWeights() {
        double[] w = new double[31];
        for (int i = 0; i < w.length; i++) {
            w[i] = i / 10.0;
        }
        return w;
    }

    /** @return the scene sweep's weights: 0 to 0.25 by 0.05 (where the scene's bottom-up loses), then to 3 */
    public static double[] sceneWeights() {
        return new double[] {0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 2.5, 3.0};
    }

    /**
     * Runs the three measurements.
     *
     * @param scene   the scene of the scene sweep (normally the standard {@code validation})
     * @param seconds simulated seconds of each scene-sweep run
     * @param seed    the world's seed
     * @return the measurements
     */
    public static TopDownValidation run(Scene scene, double seconds, long seed) {
        Objects.requireNonNull(scene, "scene");
        List<GoalRun> goals = List.of(goalRun(true), goalRun(false));
        List<Point> fixedIor = new ArrayList<>();
        List<Point> fixedNoIor = new ArrayList<>();
        for (double w : fixedWeights()) {
            fixedIor.add(fixedPoint(w, true));
            fixedNoIor.add(fixedPoint(w, false));
        }
        List<Point> inScene = new ArrayList<>();
        for (double w : sceneWeights()) {
            inScene.add(scenePoint(scene, seconds, seed, w));
        }
        return new TopDownValidation(goals, List.copyOf(fixedIor), List.copyOf(fixedNoIor), List.copyOf(inScene),
                scene.name(), seconds);
    }

    /** @return the no-stimulus runs: IOR on, then the no-IOR control */
    public List<GoalRun> goalRuns() {
        return goalRuns;
    }

    /**
     * @param ior true for IOR on, false for the control
     * @return the fixed-readings sweep
     */
    public List<Point> fixedSweep(boolean ior) {
        return ior ? fixedIor : fixedNoIor;
    }

    /** @return the scene sweep */
    public List<Point> sceneSweep() {
        return scene;
    }

    /** @return the scene sweep's scene name */
    public String sceneName() {
        return sceneName;
    }

    /** @return the scene sweep's seconds per run */
    public double sceneSeconds() {
        return sceneSeconds;
    }

    // ---------------------------------------------------------------- the rigs

    private static InhibitionOfReturn ior(boolean on) {
        return on ? new ExponentialInhibitionOfReturn(AttentionParameters.DEFAULTS.ior())
                : NoInhibitionOfReturn.lastingAs(AttentionParameters.DEFAULTS.ior());
    }

    /** A pathway over fixed readings: sonar 1 m, laser 10 m, optionally one ray of {@link #STIMULUS} at 0 m. */
    private static final class Rig {
        final Mind mind = Mind.stepped(PERIOD_MS);
        final CycleDriver driver = CycleDriver.learning(mind, null, null, Integer.MAX_VALUE);
        final AttentionPathway pathway;
        private long seen;

        Rig(double weight, boolean stimulus, boolean ior) {
            MemoryObject sonar = mind.createMemoryObject(GetSonarCodelet.OUTPUT, filled(N, 1.0));
            double[] l = filled(PioneerFeatureParameters.DEFAULTS.laserCount(), 10.0);
            if (stimulus) {
                l[PioneerFeatureParameters.DEFAULTS.sliceStart(STIMULUS)] = 0.0;
            }
            MemoryObject laser = mind.createMemoryObject(GetLaserCodelet.OUTPUT, l);
            pathway = AttentionPathway.install(mind, sonar, laser,
                    AttentionParameters.DEFAULTS.withTopDown(TopDownParameters.on(weight)), ior(ior));
        }

        /** Steps once; the origin of the winner it recorded, or null. */
        Winner.Origin step() {
            driver.cycle(CycleDriver.Hooks.NONE);
            return recordedOrigin(pathway, this);
        }
    }

    private static Winner.Origin recordedOrigin(AttentionPathway pathway, Rig rig) {
        long count = pathway.recordedWinners();
        if (count == rig.seen) {
            return null;
        }
        rig.seen = count;
        List<Winner> active = pathway.winners();
        return active.get(active.size() - 1).origin();
    }

    private static GoalRun goalRun(boolean ior) {
        Rig rig = new Rig(GOAL_WEIGHT, false, ior);
        List<Cycle> cycles = new ArrayList<>();
        long hold = GOAL_HOLD_MS / PERIOD_MS;
        for (int goal : GOAL_SEQUENCE) {
            rig.pathway.setGoal(TopDownFeatureMapCodelet.towards(goal, N));
            for (long k = 0; k < hold; k++) {
                long t = rig.mind.getClock().millis();
                Winner.Origin o = rig.step();
                cycles.add(new Cycle(t, goal, rig.pathway.winner(), o));
            }
        }
        return new GoalRun(ior, List.copyOf(cycles));
    }

    private static Point fixedPoint(double weight, boolean ior) {
        Rig rig = new Rig(weight, true, ior);
        rig.pathway.setGoal(TopDownFeatureMapCodelet.towards(FIXED_GOAL, N));
        int cycles = (int) (FIXED_RUN_MS / PERIOD_MS);
        int atGoal = 0;
        int atStimulus = 0;
        int recorded = 0;
        int endogenous = 0;
        Winner.Origin first = null;
        for (int k = 0; k < cycles; k++) {
            Winner.Origin o = rig.step();
            int w = rig.pathway.winner();
            atGoal += w == FIXED_GOAL ? 1 : 0;
            atStimulus += w == STIMULUS ? 1 : 0;
            if (o != null) {
                recorded++;
                endogenous += o == Winner.Origin.ENDOGENOUS ? 1 : 0;
                first = first == null ? o : first;
            }
        }
        return new Point(weight, cycles, atGoal, atStimulus, recorded, endogenous, first);
    }

    private static Point scenePoint(Scene scene, double seconds, long seed, double weight) {
        SimOutsideCommunication body = new SimOutsideCommunication(new PioneerWorld(scene, PioneerModel.P3DX,
                SensingMode.CACHED, seed));
        int period = scene.world().cyclePeriodMs();
        Mind mind = Mind.stepped(period);
        AttentionPathway.Readings r = AttentionPathway.installSensing(mind, body, body);
        AttentionPathway pathway = AttentionPathway.install(mind, r.sonar(), r.laser(),
                AttentionParameters.DEFAULTS.withTopDown(TopDownParameters.on(weight)), ior(true));
        pathway.setGoal(TopDownFeatureMapCodelet.towards(SCENE_GOAL, N));
        int cycles = (int) Math.round(seconds * 1000.0 / period);
        CycleDriver driver = CycleDriver.learning(mind, body, null, Math.max(1, cycles));
        driver.begin(0);
        long seen = 0;
        int atGoal = 0;
        int recorded = 0;
        int endogenous = 0;
        Winner.Origin first = null;
        for (int k = 0; k < cycles; k++) {
            driver.cycle(CycleDriver.Hooks.NONE); // the mind, then the world; a collision does not stop the run
            atGoal += pathway.winner() == SCENE_GOAL ? 1 : 0;
            if (pathway.recordedWinners() != seen) {
                seen = pathway.recordedWinners();
                List<Winner> active = pathway.winners();
                Winner.Origin o = active.get(active.size() - 1).origin();
                recorded++;
                endogenous += o == Winner.Origin.ENDOGENOUS ? 1 : 0;
                first = first == null ? o : first;
            }
        }
        return new Point(weight, cycles, atGoal, -1, recorded, endogenous, first);
    }

    private static double[] filled(int n, double v) {
        double[] a = new double[n];
        Arrays.fill(a, v);
        return a;
    }
}

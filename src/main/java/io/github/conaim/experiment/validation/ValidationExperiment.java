package io.github.conaim.experiment.validation;

import io.github.conaim.agent.Episode;
import io.github.conaim.agent.EpisodicAgent;
import io.github.conaim.attention.ExponentialInhibitionOfReturn;
import io.github.conaim.attention.InhibitionOfReturn;
import io.github.conaim.attention.NoInhibitionOfReturn;
import io.github.conaim.attention.Winner;
import io.github.conaim.attention.pioneer.AttentionParameters;
import io.github.conaim.attention.pioneer.AttentionPathway;
import io.github.conaim.experiment.run.AttentionSample;
import io.github.conaim.experiment.validation.ValidationSample.MapKind;
import io.github.conaim.robot.Pose;
import io.github.conaim.sensory.TimedMap;
import io.github.conaim.sensory.pioneer.DirectionScore;
import io.github.conaim.sim.Pioneer;
import io.github.conaim.sim.PioneerWorld;
import io.github.conaim.sim.SimOutsideCommunication;
import io.github.conaim.sim.scene.RobotRole;
import io.github.conaim.sim.scene.Scene;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * The attentional modules validation of thesis §6.6 (SPEC §7), run for real: the attentive Pioneer
 * stands still in its scene (usually {@code scenes/validation.json}: walls, coloured objects and a
 * Braitenberg robot wandering around it) while the {@link ValidationAgent}'s mind runs the whole
 * bottom-up pathway for a given simulated duration. Each cycle, the mind steps first (on the
 * readings the world sensed at that time), then the world advances one cycle; the sample records
 * the maps, the winner and the Braitenberg robot's ground-truth bearing.
 *
 * <p>Deterministic: no wall clock, no unseeded randomness; the same scene and settings give
 * bit-identical results.
 */
public final class ValidationExperiment {

    /** Simulated seconds of the documented run. */
    public static final double DEFAULT_SECONDS = 120.0;

    /**
     * What to run.
     *
     * @param seconds    simulated duration, s (&gt; 0; rounded to whole cycles)
     * @param score      how F1 scores a sign (SPEC §4 reports both)
     * @param ior        true for SPEC §5's excitation and inhibition of return; false for the
     *                   {@link NoInhibitionOfReturn} control (M stays 1)
     * @param seed       the world's reset seed (only sensor noise uses it; the validation scene has none)
     * @param attention  the pathway's other parameters (its direction score is replaced by {@code score})
     */
    public record Settings(double seconds, DirectionScore score, boolean ior, long seed, AttentionParameters attention) {

        /** @throws IllegalArgumentException naming the bad value */
        public Settings {
            if (!(seconds > 0) || !Double.isFinite(seconds)) {
                throw new IllegalArgumentException("seconds must be a positive number, got " + seconds);
            }
            Objects.requireNonNull(score, "score");
            Objects.requireNonNull(attention, "attention");
            attention = attention.withDirectionScore(score);
        }

        /** @return SPEC defaults for the pathway, this duration and score, IOR on, seed 0 */
        public static Settings of(double seconds, DirectionScore score) {
            return new Settings(seconds, score, true, 0L, AttentionParameters.DEFAULTS);
        }

        /** @return the same settings with IOR on or off */
        public Settings withIor(boolean on) {
            return new Settings(seconds, score, on, seed, attention);
        }

        /** @return e.g. {@code agreement-ior} or {@code rarity-no-ior} */
        public String slug() {
            return score.name().toLowerCase(java.util.Locale.ROOT) + (ior ? "-ior" : "-no-ior");
        }
    }

    /** Told about every cycle, e.g. to draw a frame of the world. */
    @FunctionalInterface
    public interface CycleListener {
        /**
         * @param world  the world as the mind saw it this cycle (before it advances)
         * @param sample what the cycle computed
         */
        void cycle(PioneerWorld world, ValidationSample sample);
    }

    /**
     * What a run produced.
     *
     * @param settings the settings
     * @param scene    the scene's name
     * @param trace    one sample per cycle
     * @param recorded the winners recorded, in firing order
     * @param initialM the attentional map before the first cycle
     * @param metrics  what was measured
     */
    public record Result(Settings settings, String scene, List<ValidationSample> trace, List<Winner> recorded,
            double[] initialM, ValidationMetrics metrics) {

        /** Copies the lists. */
        public Result {
            trace = List.copyOf(trace);
            recorded = List.copyOf(recorded);
            initialM = initialM.clone();
        }

        /** @return a copy of the attentional map before the first cycle */
        @Override
        public double[] initialM() {
            return initialM.clone();
        }

        /** @return the salience map and winner of each cycle, for {@code Plots.attention} */
        public List<AttentionSample> salienceTrace() {
            List<AttentionSample> out = new ArrayList<>(trace.size());
            for (ValidationSample s : trace) {
                double[] l = s.map(MapKind.SALIENCE);
                out.add(new AttentionSample(s.tMs(), l == null ? new double[AttentionSample.SIZE] : l, s.winner()));
            }
            return out;
        }
    }

    private final Scene scene;
    private final Settings settings;

    /**
     * @param scene    the scene; its attentive robot should be {@code fixed} (the thesis's robot
     *                 stands still; its wheels are held at 0 anyway)
     * @param settings what to run
     */
    public ValidationExperiment(Scene scene, Settings settings) {
        this.scene = Objects.requireNonNull(scene, "scene");
        this.settings = Objects.requireNonNull(settings, "settings");
    }

    /**
     * The validation's protocol (thesis §6.6): for each direction score, the run with SPEC §5's
     * inhibition of return, then its control with IOR off, in that order.
     *
     * @param scene     the scene (normally the standard {@code validation})
     * @param seconds   simulated seconds per run
     * @param scores    the direction scores, in order
     * @param seed      the world's seed
     * @param listeners the listener of each run with IOR (e.g. a frame capture); the controls
     *                  run unobserved
     * @return the results, two per score
     */
    public static List<Result> runProtocol(Scene scene, double seconds, List<DirectionScore> scores, long seed,
            java.util.function.Function<Settings, CycleListener> listeners) {
        List<Result> results = new ArrayList<>();
        for (DirectionScore score : scores) {
            Settings on = new Settings(seconds, score, true, seed, AttentionParameters.DEFAULTS);
            results.add(new ValidationExperiment(scene, on).run(listeners.apply(on)));
            results.add(new ValidationExperiment(scene, on.withIor(false)).run());
        }
        return results;
    }

    /** @return the run's result */
    public Result run() {
        return run((w, s) -> { });
    }

    /**
     * @param listener told about every cycle
     * @return the run's result
     */
    public Result run(CycleListener listener) {
        SimOutsideCommunication body = new SimOutsideCommunication(new PioneerWorld(scene,
                io.github.conaim.sim.PioneerModel.P3DX, io.github.conaim.sim.SensingMode.CACHED, settings.seed()));
        PioneerWorld world = body.world();
        int period = scene.world().cyclePeriodMs();
        AttentionParameters p = settings.attention();
        InhibitionOfReturn ior = settings.ior() ? new ExponentialInhibitionOfReturn(p.ior())
                : NoInhibitionOfReturn.lastingAs(p.ior());
        ValidationAgent agent = new ValidationAgent(body, p, ior);
        AttentionPathway a = agent.attention();
        Pioneer wanderer = world.robots().stream().filter(r -> r.role() == RobotRole.BRAITENBERG).findFirst()
                .orElse(null);
        double[] initialM = a.attentional().toArray();
        long cycles = Math.round(settings.seconds() * 1000.0 / period);
        List<ValidationSample> trace = new ArrayList<>((int) cycles);
        List<Winner> recorded = new ArrayList<>();
        if (cycles > 0) {
            if (cycles > Integer.MAX_VALUE) {
                throw new IllegalArgumentException("validation of " + settings.seconds() + " s is too long: " + cycles
                        + " cycles");
            }
            Episode e = Episode.begin(agent.agent(), body, 0, (int) cycles, new Episode.Observer() {
                private long before = a.recordedWinners();

                @Override
                public void afterMind(EpisodicAgent looking, int k) {
                    long t = looking.mind().getClock().millis() - period;
                    boolean isNew = a.recordedWinners() > before;
                    before = a.recordedWinners();
                    if (isNew) {
                        List<Winner> active = a.winners();
                        recorded.add(active.get(active.size() - 1));
                    }
                    ValidationSample s = sample(t, a, world, wanderer, isNew);
                    trace.add(s);
                    listener.cycle(world, s);
                }
            });
            while (e.cycle()) {
                // one cycle of looking
            }
        }
        ValidationMetrics m = ValidationMetrics.of(trace, recorded, initialM, p.ior(), period);
        return new Result(settings, scene.name(), trace, recorded, initialM, m);
    }

    private static ValidationSample sample(long t, AttentionPathway a, PioneerWorld world, Pioneer wanderer,
            boolean isNew) {
        double[][] maps = new double[MapKind.values().length][];
        maps[MapKind.DIRECTION.ordinal()] = values(a.direction());
        maps[MapKind.DISTANCE.ordinal()] = values(a.distance());
        maps[MapKind.COMBINED.ordinal()] = values(a.combined());
        maps[MapKind.SALIENCE.ordinal()] = values(a.salience());
        maps[MapKind.ATTENTIONAL.ordinal()] = values(a.attentional());
        Pose self = world.attentive().pose();
        if (wanderer == null) {
            return new ValidationSample(t, maps, a.winner(), isNew, null, Double.NaN, Double.NaN, -1);
        }
        Pose r = wanderer.pose();
        double bearing = SonarBearing.bearing(self, r.x(), r.y());
        int index = SonarBearing.inFront(bearing) ? SonarBearing.nearestIndex(bearing) : -1;
        return new ValidationSample(t, maps, a.winner(), isNew, r, bearing, Math.hypot(r.x() - self.x(), r.y() - self.y()),
                index);
    }

    private static double[] values(TimedMap m) {
        return m == null ? null : m.toArray();
    }
}

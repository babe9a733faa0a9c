package io.github.conaim.experiment.piaget;

import io.github.conaim.agent.Episode;
import io.github.conaim.experiment.Seeds;
import io.github.conaim.robot.SimulatedBody;
import io.github.conaim.robot.Pose;
import io.github.conaim.sim.PioneerWorld;
import io.github.conaim.sim.SimOutsideCommunication;
import io.github.conaim.sim.StimulusEvent;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneLoader;
import java.util.ArrayList;
import java.util.List;

/**
 * One condition of a Piagetian experiment with one seed: the random agent (substage 1)
 * on the test episodes, the reflex agent (always rotate towards the winner: what the attentional
 * pathway allows without learning, a reference), then the learned agent (substage 2) trained and
 * tested on the same test episodes (same start poses and stimulus seeds).
 *
 * <p><b>Metrics</b>, measured on the world's ground truth after every cycle:
 * <ul>
 *   <li>TOUCH, SOUND: the <em>heading error to the source</em>, |wrap(bearing of the source from the
 *       robot's centre − yaw)| in degrees, in each of the {@value PiagetExperiment#RESPONSE_CYCLES}
 *       cycles after each stimulus (a touch's contact point, a beep's source); the episode's value
 *       is the mean over those samples, the phase's value the mean over all its samples.</li>
 *   <li>TRACK: the <em>fraction of cycles in view</em>, the object's bearing within ±15° of the
 *       heading.</li>
 * </ul>
 * The learned agent's reward is the same "looking at" test: 1 when the error is within
 * ±{@value PiagetExperiment#TOLERANCE_DEG}° (TOUCH/SOUND: of the latest stimulus, during its
 * response window), else 0.
 */
public final class PiagetRun {

    /**
     * What one run produced.
     *
     * @param experiment  the experiment
     * @param condition   the condition id
     * @param seed        the seed
     * @param params      the parameters
     * @param random      the random agent's test value
     * @param learned     the learned agent's test value
     * @param reflex      the reflex agent's test value (always rotate towards the winner)
     * @param randomTest  the random agent's value per test episode
     * @param learnedTest the learned agent's value per test episode
     * @param train       the learned agent's value per training episode
     * @param cycles      cognitive cycles simulated
     */
    public record Output(PiagetExperiment experiment, String condition, long seed, PiagetParameters params,
            double random, double learned, double reflex, List<Double> randomTest, List<Double> learnedTest, List<Double> train,
            long cycles) {
    }

    private final PiagetExperiment experiment;
    private final PiagetExperiment.Condition condition;
    private final PiagetParameters params;
    private final Scene scene;
    private final long seed;
    private long cycles;

    /**
     * @param experiment the experiment
     * @param condition  one of its conditions
     * @param params     the parameters
     * @param seed       the run's seed
     */
    public PiagetRun(PiagetExperiment experiment, PiagetExperiment.Condition condition, PiagetParameters params,
            long seed) {
        this.experiment = experiment;
        this.condition = condition;
        this.params = params;
        this.scene = new SceneLoader().resolve(condition.scene());
        this.seed = seed;
    }

    /** Runs the random and the reflex agent, then trains and tests the learned agent. */
    public Output run() {
        Phase random = phase(PiagetAgent.Kind.RANDOM);
        Phase reflex = phase(PiagetAgent.Kind.REFLEX);
        Phase learned = phase(PiagetAgent.Kind.LEARNED);
        return new Output(experiment, condition.id(), seed, params, random.test.value(), learned.test.value(),
                reflex.test.value(),
                random.test.perEpisode, learned.test.perEpisode, learned.train.perEpisode, cycles);
    }

    private record Phase(Tally train, Tally test) {
    }

    private Phase phase(PiagetAgent.Kind kind) {
        SimOutsideCommunication body = SimOutsideCommunication.of(scene);
        PiagetAgent agent = new PiagetAgent(body, experiment.senses(), experiment.latch(), params, kind,
                Seeds.derive(seed, "learner-" + kind, 0));
        Tally train = new Tally();
        if (kind == PiagetAgent.Kind.LEARNED) {
            agent.train(params.trainEpisodes());
            for (int k = 0; k < params.trainEpisodes(); k++) {
                episode(agent, body, k, Seeds.derive(seed, "train", k), train);
            }
            agent.test();
        } else if (kind == PiagetAgent.Kind.REFLEX) {
            agent.reflex();
        } else {
            agent.test(); // the random agent's test ε is 1
        }
        Tally test = new Tally();
        for (int k = 0; k < params.testEpisodes(); k++) {
            episode(agent, body, params.trainEpisodes() + k, Seeds.derive(seed, "test", k), test);
        }
        return new Phase(train, test);
    }

    /** Sums of one phase. */
    private static final class Tally {
        final List<Double> perEpisode = new ArrayList<>();
        double sum;
        long count;

        double value() {
            return count == 0 ? Double.NaN : sum / count;
        }
    }

    private void episode(PiagetAgent agent, SimOutsideCommunication body, int k, long episodeSeed, Tally tally) {
        PioneerWorld world = body.world();
        if (scene.attentive().pose().isPresent()) {
            body.reset(scene.attentive().pose().get(), episodeSeed);
        } else {
            body.resetRandom(episodeSeed);
        }
        double[] sums = {0, 0};
        Episode e = Episode.begin(agent, body, k, params.episodeCycles(), new Episode.Observer() {
            @Override
            public void afterBody(SimulatedBody b, int t) {
                double[] m = measure(world);
                if (m != null) {
                    sums[0] += m[0];
                    sums[1]++;
                }
                agent.reward().set(m != null && m[1] > 0 ? 1.0 : 0.0);
            }
        });
        agent.reward().set(0.0);
        while (e.cycle()) {
            // one action per cycle
        }
        cycles += e.cycles();
        double sum = sums[0];
        long n = (long) sums[1];
        tally.sum += sum;
        tally.count += n;
        tally.perEpisode.add(n == 0 ? Double.NaN : sum / n);
    }

    /**
     * @return {sample, looking (1) or not (0)} for this cycle, or null when the cycle is not sampled
     *         (TOUCH/SOUND outside every response window)
     */
    private double[] measure(PioneerWorld world) {
        Pose p = world.attentive().pose();
        if (experiment.measure() == PiagetExperiment.Measure.OBJECT_IN_VIEW) {
            double[] o = world.moverPositions().get(0);
            double e = Math.toDegrees(Math.abs(wrap(Math.atan2(o[1] - p.y(), o[0] - p.x()) - p.yaw())));
            boolean in = e <= PiagetExperiment.TOLERANCE_DEG;
            return new double[] {in ? 1.0 : 0.0, in ? 1.0 : 0.0};
        }
        List<StimulusEvent> events = world.stimulusEvents();
        double windowMs = (double) PiagetExperiment.RESPONSE_CYCLES * params.cyclePeriodMs();
        long now = world.timeMs();
        for (int i = events.size() - 1; i >= 0; i--) {
            StimulusEvent ev = events.get(i);
            if (ev.timeMs() < now && now <= ev.timeMs() + windowMs) {
                double e = Math.toDegrees(Math.abs(wrap(Math.atan2(ev.y() - p.y(), ev.x() - p.x()) - p.yaw())));
                return new double[] {e, e <= PiagetExperiment.TOLERANCE_DEG ? 1.0 : 0.0};
            }
        }
        return null;
    }

    private static double wrap(double a) {
        double r = Math.IEEEremainder(a, 2 * Math.PI);
        return r <= -Math.PI ? r + 2 * Math.PI : r;
    }
}

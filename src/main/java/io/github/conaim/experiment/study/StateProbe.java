package io.github.conaim.experiment.study;

import io.github.conaim.agent.AgentSpec;
import io.github.conaim.agent.Environment;
import io.github.conaim.agent.LearningAgent;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.Seeds;
import io.github.conaim.learning.SplitMix64;
import io.github.conaim.learning.StateDiscretiser;
import io.github.conaim.learning.StateEncoder;
import io.github.conaim.learning.StateMode;
import io.github.conaim.sim.SimOutsideCommunication;
import io.github.conaim.sim.scene.Scene;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;

/**
 * Measures how much each state encoder tells about an imminent collision ({@link StateInformation}):
 * an attentive agent's body is driven by a named behaviour {@link Policy} through an
 * {@link Environment}, every cycle's readings (sonar, salience map, winner) are recorded, and each
 * encoder turns the same readings into states. Training episodes fit the per-state model; held-out
 * episodes, from other starts, score it. Deterministic in the seed.
 */
public final class StateProbe {

    /** The behaviour policy that drives the body while the states are recorded. */
    public enum Policy {
        /** A uniformly random action every cycle. */
        UNIFORM,
        /**
         * CST's exploration: the previous action again with probability 0.95, otherwise a uniformly
         * random one (runs of about 20 cycles).
         */
        STICKY
    }

    /**
     * An encoder under test.
     *
     * @param name     its label in the report
     * @param factory  builds it for the body
     * @param scaling  the salience scaling it is built with
     * @param thesis   whether it is one of the thesis's encoders
     * @param note     what it is
     */
    public record Probed(String name, StateEncoder.Factory factory, StateDiscretiser.SalienceScaling scaling,
            boolean thesis, String note) {
    }

    /**
     * One encoder's estimates over seeds.
     *
     * @param probed  the encoder
     * @param states  its state count
     * @param perSeed the estimates of each seed, in seed order
     */
    public record Row(Probed probed, int states, List<StateInformation.Result> perSeed) {
    }

    /**
     * What a probe measured.
     *
     * @param rows           one per encoder
     * @param steps          training and held-out steps recorded, per seed
     * @param collisionRate  the share of episodes that ended in a collision, per seed
     */
    public record Report(List<Row> rows, List<int[]> steps, List<Double> collisionRate) {
    }

    /** The step state of each recorded cycle: the normalised sonar, the salience map and the winner. */
    private record Sample(double[] sonar, double[] salience, int winner) implements StateEncoder.Readings {
    }

    private final Configuration configuration;
    private final ExperimentConfig params;
    private final Scene scene;
    private final Policy policy;
    private final int horizon;

    /**
     * @param configuration whose agent, actions and scene are used (an attentive experiment)
     * @param params        the parameters (wheels, rotations, levels τ and λ, the action limit)
     * @param scene         the scene
     * @param policy        the behaviour policy
     * @param horizon       k: the event is a collision within k actions
     */
    public StateProbe(Configuration configuration, ExperimentConfig params, Scene scene, Policy policy, int horizon) {
        this.configuration = Objects.requireNonNull(configuration, "configuration");
        if (!configuration.experiment().attentive()) {
            throw new IllegalArgumentException(configuration + " has no attention pathway to probe");
        }
        this.params = Objects.requireNonNull(params, "params");
        this.scene = Objects.requireNonNull(scene, "scene");
        this.policy = Objects.requireNonNull(policy, "policy");
        if (horizon < 1) {
            throw new IllegalArgumentException("horizon must be at least 1, got " + horizon);
        }
        this.horizon = horizon;
    }

    /**
     * The encoders of the report: the thesis's, those beyond it, and two diagnostic ones (the
     * winner alone, the clearance ahead alone).
     */
    public static List<Probed> encoders() {
        List<Probed> out = new ArrayList<>();
        StateDiscretiser.SalienceScaling mm = StateDiscretiser.SalienceScaling.MIN_MAX;
        out.add(new Probed("salience", StateMode.SALIENCE, mm, true, "eq. 7.1, min-max levels"));
        out.add(new Probed("salience (absolute)", StateMode.SALIENCE, StateDiscretiser.SalienceScaling.ABSOLUTE, false,
                "raw salience levels"));
        out.add(new Probed("sonar", StateMode.SONAR, mm, true, "8 sonar levels"));
        out.add(new Probed("salience + sonar", StateMode.SALIENCE_SONAR, mm, true, "salience digits, central count"));
        out.add(new Probed("focus", StateMode.FOCUS, mm, false, "winner x clearance ahead"));
        out.add(new Probed("focus x winner clearance", StateMode.FOCUS_WINNER_CLEARANCE, mm, false,
                "winner x clearance ahead x the winner's sonar level"));
        out.add(new Probed("focus x winner salience", StateMode.FOCUS_SALIENCE, mm, false,
                "winner x clearance ahead x the winner's salience level"));
        out.add(new Probed("sonar sectors", StateMode.SONAR_SECTORS, mm, false, "clearance left, ahead, right"));
        out.add(new Probed("nearest sonar", StateMode.SONAR_NEAREST, mm, false, "nearest sonar x its clearance"));
        out.add(new Probed("winner alone", shape -> new Diagnostic(shape, true), mm, false, "diagnostic"));
        out.add(new Probed("clearance ahead alone", shape -> new Diagnostic(shape, false), mm, false, "diagnostic"));
        return out;
    }

    /**
     * @param seeds            the seeds, one probe each
     * @param trainEpisodes    episodes that fit the model, per seed
     * @param heldOutEpisodes  episodes that score it, per seed
     * @return the estimates of every encoder
     */
    public Report run(List<Long> seeds, int trainEpisodes, int heldOutEpisodes) {
        if (trainEpisodes < 1 || heldOutEpisodes < 1) {
            throw new IllegalArgumentException("need at least one training and one held-out episode, got "
                    + trainEpisodes + " and " + heldOutEpisodes);
        }
        List<Probed> probed = encoders();
        Map<Probed, List<StateInformation.Result>> results = new LinkedHashMap<>();
        Map<Probed, Integer> counts = new LinkedHashMap<>();
        List<int[]> steps = new ArrayList<>();
        List<Double> rates = new ArrayList<>();
        for (long seed : seeds) {
            SimOutsideCommunication body = SimOutsideCommunication.of(scene);
            AgentSpec spec = params.agentSpec(new Configuration(configuration.experiment(), StateMode.SALIENCE));
            Environment env = LearningAgent.builder(spec, body).buildEnvironment(params.protocol().maxActions());
            double range = body.getSonarRange();
            List<Sample> train = new ArrayList<>();
            List<Boolean> trainEvents = new ArrayList<>();
            List<Sample> held = new ArrayList<>();
            List<Boolean> heldEvents = new ArrayList<>();
            int collided = 0;
            SplitMix64 random = new SplitMix64(Seeds.derive(seed, "probe-policy", 0));
            for (int k = 0; k < trainEpisodes + heldOutEpisodes; k++) {
                boolean isTrain = k < trainEpisodes;
                long start = Seeds.derive(seed, isTrain ? "probe-train" : "probe-held-out", k);
                if (episode(env, range, start, random, isTrain ? train : held, isTrain ? trainEvents : heldEvents)) {
                    collided++;
                }
            }
            steps.add(new int[] {train.size(), held.size()});
            rates.add((double) collided / (trainEpisodes + heldOutEpisodes));
            for (Probed p : probed) {
                StateEncoder e = p.factory().create(new StateEncoder.Shape(body.getSonarBearings().length,
                        params.learner().tau(), params.learner().lambda(), p.scaling()));
                counts.put(p, e.stateCount());
                results.computeIfAbsent(p, x -> new ArrayList<>()).add(StateInformation.estimate(encode(e, train),
                        bools(trainEvents), encode(e, held), bools(heldEvents)));
            }
        }
        List<Row> rows = new ArrayList<>();
        for (Probed p : probed) {
            rows.add(new Row(p, counts.get(p), List.copyOf(results.get(p))));
        }
        return new Report(rows, steps, rates);
    }

    /** One episode under the policy; @return whether it ended in a collision */
    private boolean episode(Environment env, double range, long start, SplitMix64 random, List<Sample> out,
            List<Boolean> events) {
        Environment.Observation o = env.reset(start).observation();
        int n = env.actions().size();
        int previous = -1;
        int first = out.size();
        Environment.StepResult r;
        do {
            out.add(sample(o, range));
            int a = policy == Policy.STICKY && previous >= 0 && random.nextDouble() < 0.95 ? previous
                    : random.nextInt(n);
            r = env.step(a);
            previous = a;
            o = r.observation();
        } while (!r.done());
        boolean[] marks = StateInformation.collisionWithin(out.size() - first, r.terminated(), horizon);
        for (boolean m : marks) {
            events.add(m);
        }
        return r.terminated();
    }

    private static Sample sample(Environment.Observation o, double range) {
        double[] metres = o.sonar();
        double[] n = new double[metres.length];
        for (int i = 0; i < n.length; i++) {
            n[i] = metres[i] / range;
        }
        double[] s = o.salience();
        return new Sample(n, s == null ? new double[n.length] : s, o.winner());
    }

    private static int[] encode(StateEncoder e, List<Sample> samples) {
        int[] out = new int[samples.size()];
        for (int i = 0; i < out.length; i++) {
            out[i] = e.encode(samples.get(i));
        }
        return out;
    }

    private static boolean[] bools(List<Boolean> v) {
        boolean[] out = new boolean[v.size()];
        for (int i = 0; i < out.length; i++) {
            out[i] = v.get(i);
        }
        return out;
    }

    /** The winner alone (n + 1 states) or the clearance level ahead alone (τ states). */
    private static final class Diagnostic implements StateEncoder {
        private final Shape shape;
        private final boolean winner;

        Diagnostic(Shape shape, boolean winner) {
            this.shape = shape;
            this.winner = winner;
        }

        @Override
        public Set<Input> inputs() {
            return winner ? Set.of(Input.WINNER) : Set.of(Input.SONAR);
        }

        @Override
        public int stateCount() {
            return winner ? shape.sonarCount() + 1 : shape.tau();
        }

        @Override
        public int encode(Readings r) {
            if (winner) {
                return r.winner() < 0 ? shape.sonarCount() : r.winner();
            }
            double m = 1.0;
            for (int i = shape.centralFrom(); i <= shape.centralTo(); i++) {
                m = Math.min(m, r.sonar()[i]);
            }
            return Math.min(shape.tau() - 1, Math.max(0, (int) Math.floor(m / shape.lambda()
                    + StateDiscretiser.BOUNDARY_TOLERANCE)));
        }
    }
}

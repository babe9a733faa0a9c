package io.github.conaim.agent;

import io.github.conaim.attention.ExponentialInhibitionOfReturn;
import io.github.conaim.attention.InhibitionOfReturn;
import io.github.conaim.attention.pioneer.AttentionPathway;
import io.github.conaim.attention.pioneer.TouchHearingAttention;
import io.github.conaim.behavior.BehaviorCodelet;
import io.github.conaim.behavior.DoNothingCodelet;
import io.github.conaim.behavior.MoveForwardCodelet;
import io.github.conaim.behavior.RotateAwayFromWinnerCodelet;
import io.github.conaim.behavior.RotateBehaviorCodelet;
import io.github.conaim.behavior.RotateTowardsWinnerCodelet;
import io.github.conaim.behavior.TurnLeftCodelet;
import io.github.conaim.behavior.TurnRightCodelet;
import io.github.conaim.behavior.WheelsCommandCodelet;
import io.github.conaim.behavior.WheelsContainer;
import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.Memory;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.EpisodeListener;
import io.github.conaim.learning.LearnerCodelet;
import io.github.conaim.learning.RewardFunction;
import io.github.conaim.learning.StateDiscretiserCodelet;
import io.github.conaim.learning.StateEncoder;
import io.github.conaim.learning.TabularLearner;
import io.github.conaim.learning.ThesisAction;
import io.github.conaim.robot.DifferentialDrive;
import io.github.conaim.robot.PoseSensor;
import io.github.conaim.robot.SimulatedBody;
import io.github.conaim.robot.SonarArray;
import io.github.conaim.sensory.pioneer.ReadingConvention;
import io.github.conaim.robot.codelets.GroundTruthCodelet;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * Wires the mind of thesis Fig. 7.2 for {@link LearningAgent}, {@link Environment} and the
 * looking robot, from what a {@link LearningAgent.Builder} gathered: the one place the SENSING,
 * LEARNING, BEHAVIOR and MOTOR phases of an agent are assembled. It knows neither of its callers.
 */
final class MindWiring {

    private MindWiring() {
    }

    /**
     * What a builder gathered.
     *
     * @param spec       what the agent is
     * @param body       the body it senses and drives
     * @param seed       the learner's seed
     * @param rewards    the reward function, or null for the spec's
     * @param behaviours behaviour factories by action name
     * @param ior        the inhibition of return, or null for SPEC §5's
     */
    record Assembly(AgentSpec spec, DifferentialDrive body, long seed, RewardFunction rewards,
            Map<String, BehaviourFactory> behaviours, InhibitionOfReturn ior) {
    }

    /**
     * What {@link #wire} assembled.
     *
     * @param learner null when the actions come from outside ({@link Environment})
     * @param q       null likewise
     */
    record Wiring(Mind mind, Senses senses, TouchHearingAttention touchHearing, MemoryObject state,
            MemoryObject action, StateEncoder encoder, TabularLearner q, LearnerCodelet learner,
            RewardFunction rewards, List<EpisodeListener> behaviourListeners) {
    }

    /**
     * Wires the mind of Fig. 7.2, top to bottom. With {@code learn} false the LEARNING phase has
     * only the state discretiser, and whoever holds the action memory chooses the actions.
     */
    static Wiring wire(Assembly b, boolean learn) {
        AgentSpec spec = b.spec();
        Mind mind = Mind.stepped(cyclePeriodMs(b.body()));

        // SENSING, PERCEPTION, ATTENTION
        double novelty = spec.rewards().novelty();
        double progress = spec.rewards().progress();
        boolean needsPose = novelty != 0 || progress != 0 || spec.actions().asList().stream().anyMatch(Action::needsWinner);
        Installed installed = installSenses(mind, b, true, needsPose);
        Senses senses = installed.senses();
        RewardFunction rewards = b.rewards() != null ? b.rewards() : spec.rewards().function();
        List<EpisodeListener> listeners = new ArrayList<>();
        if (novelty != 0) {
            NoveltyReward n = new NoveltyReward(rewards, novelty, senses.groundTruth());
            listeners.add(n);
            rewards = n;
        }
        if (progress != 0) {
            ProgressReward p = new ProgressReward(rewards, progress, senses.groundTruth());
            mind.insertCodelet(p.tracker(), CyclePhase.LEARNING);
            rewards = p;
        }

        // LEARNING: the state (eq. 7.1, or the spec's encoder), then the learner
        AgentSpec.Learner ls = spec.learner();
        int dimension = senses.sonarBearings().length;
        StateEncoder encoder = spec.encoder().create(new StateEncoder.Shape(dimension, ls.tau(), ls.lambda(),
                ls.salienceScaling()));
        MemoryObject state = installState(mind, b, senses, encoder);

        TabularLearner q = null;
        LearnerCodelet learner = null;
        if (learn) {
            TableSize.require(ls.tau(), encoder.stateCount(), spec.actions().size(), ls.semantics());
            q = TabularLearner.create(ls.semantics(), ls.cst(), ls.standard(), encoder.stateCount(), spec.actions(),
                    b.seed());
            q.setAlpha(ls.alpha());
            q.setGamma(ls.gamma());
            learner = new LearnerCodelet(q, spec.actions(), rewards);
        }
        MemoryObject action = mind.createMemoryObject(LearnerCodelet.ACTION_MEMORY);
        if (learn) {
            learner.addInput(state);
            learner.addOutput(action);
            mind.insertCodelet(learner, CyclePhase.LEARNING);
        }

        // BEHAVIOR: one codelet per action, into the wheels container
        WheelsContainer wheels = WheelsContainer.create(mind);
        if (learner != null) {
            listeners.forEach(learner::addEpisodeListener);
        }
        for (Action a : spec.actions().asList()) {
            BehaviourFactory f = b.behaviours().get(a.name());
            BehaviorCodelet c = f != null ? f.create(spec, senses) : builtIn(a, spec, senses);
            if (c == null || !c.getAction().equals(a)) {
                throw new IllegalArgumentException("the behaviour made for action " + a.name() + " carries out "
                        + (c == null ? "nothing" : c.getAction().name()));
            }
            c.addInput(action);
            c.addOutput(wheels);
            if (c instanceof EpisodeListener l) {
                listeners.add(l);
                if (learner != null) {
                    learner.addEpisodeListener(l);
                }
            }
            mind.insertCodelet(c, CyclePhase.BEHAVIOR);
        }

        // MOTOR: the container's choice to the wheels
        WheelsCommandCodelet motor = new WheelsCommandCodelet(b.body().getLeftWheel(), b.body().getRightWheel());
        motor.addInput(wheels);
        mind.insertCodelet(motor, CyclePhase.MOTOR);
        return new Wiring(mind, senses, installed.touchHearing(), state, action, encoder, q, learner, rewards,
                List.copyOf(listeners));
    }

    /**
     * Installs the state discretiser in LEARNING, reading what the encoder reads.
     *
     * @return the memory of the state it writes
     */
    private static MemoryObject installState(Mind mind, Assembly b, Senses senses, StateEncoder encoder) {
        AttentionPathway attention = senses.attention();
        Set<StateEncoder.Input> reads = encoder.inputs();
        if (attention == null && (reads.contains(StateEncoder.Input.SALIENCE)
                || reads.contains(StateEncoder.Input.WINNER))) {
            throw new IllegalArgumentException("the encoder " + encoder + " reads " + reads
                    + ", but a non-attentive agent has no salience map or winner");
        }
        StateDiscretiserCodelet stateCodelet = new StateDiscretiserCodelet(encoder,
                ((SonarArray) b.body()).getSonarRange());
        ReadingConvention readings = b.spec().attention().features().readings();
        if (readings.sonar() == ReadingConvention.SonarNoDetection.ZERO) { // the group's code: nothing in range reads 0
            double range = ((SonarArray) b.body()).getSonarRange();
            stateCodelet.setSonarReader(o -> o instanceof double[] d ? readings.sonar(d, range, new double[d.length])
                    : null);
        }
        stateCodelet.setSalienceMemoryName(AttentionPathway.SALIENCE_MAP);
        stateCodelet.setWinnerMemoryName(AttentionPathway.WINNER);
        MemoryObject state = mind.createMemoryObject(LearnerCodelet.STATE_MEMORY);
        if (reads.contains(StateEncoder.Input.SALIENCE)) {
            stateCodelet.addInput(attention.getSalienceMemory());
        }
        if (reads.contains(StateEncoder.Input.SONAR)) {
            stateCodelet.addInput(senses.sonar());
        }
        if (reads.contains(StateEncoder.Input.WINNER)) {
            stateCodelet.addInput(attention.getWinnerMemory());
        }
        for (String sense : encoder.senses()) {
            stateCodelet.addSenseInput(sense, senses.of(sense).reading());
        }
        stateCodelet.addOutput(state);
        mind.insertCodelet(stateCodelet, CyclePhase.LEARNING);
        return state;
    }

    record Installed(Senses senses, TouchHearingAttention touchHearing) {
    }

    /**
     * @return the simulated milliseconds one step of {@code body} advances, which the mind's cycle
     *         takes: the body's own period ({@link SimulatedBody#cyclePeriodMs()}), or
     *         {@link AgentSpec#DEFAULT_CYCLE_PERIOD_MS} for a body that does not fix one
     */
    static int cyclePeriodMs(DifferentialDrive body) {
        return body instanceof SimulatedBody sb ? sb.cyclePeriodMs().orElse(AgentSpec.DEFAULT_CYCLE_PERIOD_MS)
                : AgentSpec.DEFAULT_CYCLE_PERIOD_MS;
    }

    /**
     * The SENSING phase and, for an attentive spec, the attention pathway: installed once, here.
     * The pose is read when {@code readPose} and the body has one; {@code needsPose} makes it a
     * requirement.
     */
    static Installed installSenses(Mind mind, Assembly b, boolean readPose, boolean needsPose) {
        AgentSpec spec = b.spec();
        DifferentialDrive body = b.body();
        Memory groundTruth = null;
        if (readPose && body instanceof PoseSensor pose) {
            MemoryObject m = mind.createMemoryObject(GroundTruthCodelet.OUTPUT);
            GroundTruthCodelet getPose = new GroundTruthCodelet(pose, GroundTruthCodelet.OUTPUT);
            getPose.addOutput(m);
            mind.insertCodelet(getPose, CyclePhase.SENSING);
            groundTruth = m;
        } else if (needsPose) {
            throw missing(body, "a pose (PoseSensor)", "rotations towards or away from the winner and a novelty or progress reward");
        }
        SonarArray ranges = require(body, SonarArray.class, "range sensors (SonarArray)", "the learner's state");
        double[] bearings = ranges.getSonarBearings();
        if (!spec.attentive() && b.ior() != null) {
            throw new IllegalArgumentException("inhibition of return needs an attentive spec");
        }
        for (Sense sense : spec.senses()) {
            if (!sense.capability().isInstance(body)) {
                throw missing(body, sense.name() + " (" + sense.capability().getSimpleName() + ")",
                        "the sense " + sense.name());
            }
        }
        if (spec.attentive() && spec.attention().features().sonarCount() != bearings.length) {
            throw new IllegalArgumentException("the body " + body.getClass().getName() + " has " + bearings.length
                    + " range sensors but the attention parameters expect " + spec.attention().features().sonarCount());
        }
        Map<String, Sense.Installed> installed = new LinkedHashMap<>();
        for (Sense sense : spec.senses()) {
            installed.put(sense.name(), sense.install(mind, body));
        }
        Memory sonar = installed.get("sonar").reading();
        if (!spec.attentive()) {
            return new Installed(new Senses(groundTruth, sonar, null, bearings, installed), null);
        }
        List<Memory> maps = new ArrayList<>();
        List<Double> weights = new ArrayList<>();
        for (Sense.Installed i : installed.values()) {
            if (i.featureMap() != null) {
                maps.add(i.featureMap());
                weights.add(i.weight());
            }
        }
        InhibitionOfReturn ior = b.ior() != null ? b.ior() : new ExponentialInhibitionOfReturn(spec.attention().ior());
        AttentionPathway pathway = AttentionPathway.install(mind, sonar, installed.get("laser").reading(),
                spec.attention(), ior, maps, weights.stream().mapToDouble(Double::doubleValue).toArray());
        TouchHearingAttention touchHearing = TouchHearingAttention.of(pathway, featureMap(installed, "touch"),
                featureMap(installed, "hearing"));
        return new Installed(new Senses(groundTruth, sonar, pathway, bearings, installed), touchHearing);
    }

    private static MemoryObject featureMap(Map<String, Sense.Installed> installed, String sense) {
        Sense.Installed i = installed.get(sense);
        return i == null ? null : i.featureMap();
    }

    private static <T> T require(Object body, Class<T> capability, String what, String forWhat) {
        if (!capability.isInstance(body)) {
            throw missing(body, what, forWhat);
        }
        return capability.cast(body);
    }

    private static IllegalArgumentException missing(Object body, String what, String forWhat) {
        return new IllegalArgumentException("the body " + body.getClass().getName() + " has no " + what + ", which "
                + forWhat + " need");
    }

    private static BehaviorCodelet builtIn(Action a, AgentSpec spec, Senses senses) {
        if (!(a instanceof ThesisAction t)) {
            throw new IllegalArgumentException("action " + a.name() + " is not built in: give its behaviour to"
                    + " LearningAgent.Builder.behaviour");
        }
        AgentSpec.Wheels w = spec.wheels();
        AgentSpec.Rotation r = spec.rotation();
        switch (t) {
            case MOVE_FORWARD:
                return new MoveForwardCodelet(w.forward());
            case TURN_LEFT:
                return new TurnLeftCodelet(w.turnLeft());
            case TURN_RIGHT:
                return new TurnRightCodelet(w.turnRight());
            case DO_NOTHING:
                return new DoNothingCodelet();
            case ROTATE_TOWARDS_WINNER:
                return rotate(new RotateTowardsWinnerCodelet(r.controller(), r.latch()), senses);
            case ROTATE_AWAY_FROM_WINNER:
                return rotate(new RotateAwayFromWinnerCodelet(r.controller(), r.latch()), senses);
            default:
                throw new IllegalArgumentException("no behaviour for " + a.name());
        }
    }

    private static RotateBehaviorCodelet rotate(RotateBehaviorCodelet c, Senses senses) {
        c.setHeadings(senses.sonarBearings());
        c.setWinnerMemoryName(AttentionPathway.WINNER);
        c.addInput(senses.attention().getWinnerMemory());
        c.addInput(senses.groundTruth());
        return c;
    }
}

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
import io.github.conaim.behavior.WheelCommand;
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
import io.github.conaim.robot.SonarArray;
import io.github.conaim.robot.codelets.GroundTruthCodelet;
import io.github.conaim.robot.codelets.MotorCodelet;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;

/**
 * The learning agent of thesis Fig. 7.2, wired in a stepped {@link Mind} around one body. This is
 * the one place a mind is assembled (the EXP01–06 agents, the Piagetian agents and the
 * validation robot are configurations of its {@link Builder}); read it top to bottom:
 * <ol>
 *   <li>SENSING: the pose, when the body has one ({@link PoseSensor}), then the spec's
 *       {@link AgentSpec#senses()} in their order ({@link Sense}: sonar, laser, touch, hearing or
 *       one's own); an attentive agent gets the whole CONAIM bottom-up pathway
 *       ({@link AttentionPathway}: sonar and laser buffers, feature maps, combined and salience
 *       maps, winner-takes-all with inhibition of return), every sense's feature map joining the
 *       combined map;</li>
 *   <li>LEARNING: the state encoder (eq. 7.1 over the salience map, the range readings or both,
 *       an attentional encoder, or one's own: {@link AgentSpec#encoder()}), then the learner codelet, which rewards the last action, updates Q and chooses the
 *       next one;</li>
 *   <li>BEHAVIOR: one behaviour codelet per action, each writing its wheel speeds into the
 *       {@link WheelsContainer} with evaluation 1 when the learner chose it;</li>
 *   <li>MOTOR: the motor codelet, which applies the container's choice to the wheels.</li>
 * </ol>
 *
 * <p>A body offers the capabilities it has; {@link Builder#build()} asks for those the spec
 * needs (range sensors for the state, each sense's capability, a pose for the rotations) and
 * names what is missing. An {@link Episode} runs the agent: {@code Episode.run(agent, body, …)}.
 *
 * <pre>{@code
 * SimOutsideCommunication body = SimOutsideCommunication.of(new SceneLoader().loadStandard("static"));
 * AgentSpec spec = AgentSpec.thesis(true, StateMode.SALIENCE, ActionSet.GO_TO_SALIENCE);
 * LearningAgent agent = LearningAgent.builder(spec, body).seed(42L).build();
 * }</pre>
 */
public final class LearningAgent implements EpisodicAgent {

    /** Memory the ground-truth codelet writes. */
    public static final String GROUND_TRUTH = GroundTruthCodelet.OUTPUT;

    /**
     * What a behaviour of one's own can read: the memories the agent's senses fill.
     *
     * @param groundTruth   the pose memory, or null when the body has no {@link PoseSensor}
     * @param sonar         the range readings memory ({@code double[]}, metres), or null when the
     *                      agent reads no range sensors
     * @param attention     the attention pathway (salience map, winner…), or null for a
     *                      non-attentive agent
     * @param sonarBearings the range sensors' bearings in the robot frame, radians (a copy)
     * @param installed     what each sense installed, by its name, in the spec's order
     */
    public record Senses(Memory groundTruth, Memory sonar, AttentionPathway attention, double[] sonarBearings,
            Map<String, Sense.Installed> installed) {

        /** Copies the bearings and the map. */
        public Senses {
            sonarBearings = sonarBearings == null ? new double[0] : sonarBearings.clone();
            installed = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(installed));
        }

        /**
         * @param sense a sense's name, e.g. {@code "touch"}
         * @return the memories it installed
         * @throws IllegalArgumentException if the agent has no such sense
         */
        public Sense.Installed of(String sense) {
            Sense.Installed i = installed.get(sense);
            if (i == null) {
                throw new IllegalArgumentException("the agent has no sense " + sense + "; it has "
                        + installed.keySet());
            }
            return i;
        }

        /** @return a copy of the bearings */
        @Override
        public double[] sonarBearings() {
            return sonarBearings.clone();
        }
    }

    /**
     * Makes the behaviour codelet of an action that is not one of the thesis's six (or replaces
     * a built-in one). The builder binds the codelet's action input and wheels output; the
     * factory binds whatever else the behaviour reads (with {@code addInput}, from
     * {@link Senses}). If the codelet is an {@link EpisodeListener} it is told of each episode.
     */
    @FunctionalInterface
    public interface BehaviourFactory {
        /**
         * @param spec   the agent's spec
         * @param senses the memories the agent's senses fill
         * @return a new behaviour codelet whose {@link BehaviorCodelet#getAction()} is the action
         */
        BehaviorCodelet create(AgentSpec spec, Senses senses);
    }

    /**
     * Assembles an agent from its spec and the body it lives in. Every setting has a default:
     * seed 0, the spec's rewards and senses, the thesis's behaviours, SPEC §5's inhibition of
     * return.
     */
    public static final class Builder {
        private AgentSpec spec;
        private final DifferentialDrive body;
        private long seed;
        private RewardFunction rewards;
        private final Map<String, BehaviourFactory> behaviours = new HashMap<>();
        private InhibitionOfReturn ior;

        private Builder(AgentSpec spec, DifferentialDrive body) {
            this.spec = Objects.requireNonNull(spec, "spec");
            this.body = Objects.requireNonNull(body, "body");
        }

        /**
         * @param learnerSeed seed of the learner's generator
         * @return this builder
         */
        public Builder seed(long learnerSeed) {
            this.seed = learnerSeed;
            return this;
        }

        /**
         * @param f the reward of each executed action, in place of the spec's
         *          {@link AgentSpec#rewards()}
         * @return this builder
         */
        public Builder rewards(RewardFunction f) {
            this.rewards = Objects.requireNonNull(f, "rewards");
            return this;
        }

        /**
         * @param action  an action of the spec's set
         * @param factory makes its behaviour codelet
         * @return this builder
         */
        public Builder behaviour(Action action, BehaviourFactory factory) {
            behaviours.put(Objects.requireNonNull(action, "action").name(), Objects.requireNonNull(factory, "factory"));
            return this;
        }

        /**
         * Replaces the spec's touch and hearing senses with those the options enable: a
         * {@link Sense.Touch} and a {@link Sense.Hearing} with the options' weights and
         * parameters, after the other senses ({@link #build()} then needs the body's
         * {@link io.github.conaim.robot.Bumpers} and {@link io.github.conaim.robot.Microphones}).
         *
         * @param options which of touch and hearing join the salience map
         * @return this builder
         */
        public Builder touchAndHearing(TouchHearingAttention.Options options) {
            Objects.requireNonNull(options, "options");
            List<Sense> senses = new ArrayList<>();
            for (Sense s : spec.senses()) {
                if (!(s instanceof Sense.Touch) && !(s instanceof Sense.Hearing)) {
                    senses.add(s);
                }
            }
            if (options.touch()) {
                senses.add(new Sense.Touch(options.touchWeight(), options.features()));
            }
            if (options.hearing()) {
                senses.add(new Sense.Hearing(options.hearingWeight(), options.features()));
            }
            spec = spec.withSenses(senses);
            return this;
        }

        /**
         * @param course the attentional course of a winner, in place of SPEC §5's exponential
         *               one built from the spec's attention parameters
         * @return this builder
         */
        public Builder inhibitionOfReturn(InhibitionOfReturn course) {
            this.ior = Objects.requireNonNull(course, "course");
            return this;
        }

        /**
         * @return the learning agent, its mind stepped and not yet run
         * @throws IllegalArgumentException naming what the body lacks, or an action without a
         *                                  behaviour
         */
        public LearningAgent build() {
            return new LearningAgent(this);
        }

        /**
         * Builds a Gym-style environment around the spec's mind without its learner: the caller
         * chooses each action ({@link Environment#step}) from the observation.
         *
         * @param maxActions the action limit of an episode, after which a step is truncated
         * @return the environment; {@link Environment#reset(long)} starts its first episode
         * @throws IllegalArgumentException if the body is not a {@link io.github.conaim.robot.SimulatedBody},
         *                                  lacks a capability, or {@code maxActions} is not positive
         */
        public Environment buildEnvironment(int maxActions) {
            return new Environment(this, maxActions);
        }

        DifferentialDrive body() {
            return body;
        }

        AgentSpec spec() {
            return spec;
        }

        /**
         * Builds the looking robot of the attentional validation (thesis §6.6, Fig. 6.7): the
         * senses and the attention pathway of an attentive spec, no learner and no behaviours, and
         * a {@link MotorCodelet} that applies fixed wheel speeds held in memory
         * {@value MotorCodelet#INPUT}.
         *
         * @param wheels the fixed wheel speeds, e.g. (0, 0): the robot stands still
         * @return the looking agent, its mind stepped and not yet run
         * @throws IllegalArgumentException if the spec is not attentive or the body lacks a sense
         */
        public LookingAgent buildLooking(WheelCommand wheels) {
            Objects.requireNonNull(wheels, "wheels");
            if (!spec.attentive()) {
                throw new IllegalArgumentException("a looking agent needs an attentive spec");
            }
            Mind mind = Mind.stepped(spec.cyclePeriodMs());
            Senses senses = installSenses(mind, this, false, false).senses();
            MemoryObject fixed = mind.createMemoryObject(MotorCodelet.INPUT, new double[] {wheels.left(), wheels.right()});
            MotorCodelet motor = new MotorCodelet(body, MotorCodelet.INPUT);
            motor.addInput(fixed);
            mind.insertCodelet(motor, CyclePhase.MOTOR);
            return new LookingAgent(mind, senses.attention(), fixed);
        }
    }

    private final AgentSpec spec;
    private final Mind mind;
    private final TabularLearner q;
    private final LearnerCodelet learner;
    private final AttentionPathway attention;
    private final TouchHearingAttention touchHearing;
    private final Senses senses;

    private LearningAgent(Builder b) {
        Wiring w = wire(b, true);
        this.spec = b.spec;
        this.mind = w.mind();
        this.q = w.q();
        this.learner = w.learner();
        this.attention = w.senses().attention();
        this.touchHearing = w.touchHearing();
        this.senses = w.senses();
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
    static Wiring wire(Builder b, boolean learn) {
        AgentSpec spec = b.spec;
        Mind mind = Mind.stepped(spec.cyclePeriodMs());

        // SENSING, PERCEPTION, ATTENTION
        double novelty = spec.rewards().novelty();
        boolean needsPose = novelty != 0 || spec.actions().asList().stream().anyMatch(Action::needsWinner);
        Installed installed = installSenses(mind, b, true, needsPose);
        Senses senses = installed.senses();
        AttentionPathway attention = senses.attention();
        RewardFunction rewards = b.rewards != null ? b.rewards : spec.rewards().function();
        List<EpisodeListener> listeners = new ArrayList<>();
        if (novelty != 0) {
            NoveltyReward n = new NoveltyReward(rewards, novelty, senses.groundTruth());
            listeners.add(n);
            rewards = n;
        }

        // LEARNING: the state (eq. 7.1, or the spec's encoder), then the learner
        AgentSpec.Learner ls = spec.learner();
        int dimension = senses.sonarBearings.length;
        StateEncoder encoder = spec.encoder().create(new StateEncoder.Shape(dimension, ls.tau(), ls.lambda(),
                ls.salienceScaling()));
        Set<StateEncoder.Input> reads = encoder.inputs();
        if (attention == null && (reads.contains(StateEncoder.Input.SALIENCE)
                || reads.contains(StateEncoder.Input.WINNER))) {
            throw new IllegalArgumentException("the encoder " + encoder + " reads " + reads
                    + ", but a non-attentive agent has no salience map or winner");
        }
        StateDiscretiserCodelet stateCodelet = new StateDiscretiserCodelet(encoder,
                ((SonarArray) b.body).getSonarRange());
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
        stateCodelet.addOutput(state);
        mind.insertCodelet(stateCodelet, CyclePhase.LEARNING);

        TabularLearner q = null;
        LearnerCodelet learner = null;
        if (learn) {
            TableSize.require(ls.tau(), encoder.stateCount(), spec.actions().size(), ls.semantics());
            q = TabularLearner.create(ls.semantics(), ls.cst(), encoder.stateCount(), spec.actions(), b.seed);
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
            BehaviourFactory f = b.behaviours.get(a.name());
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
        WheelsCommandCodelet motor = new WheelsCommandCodelet(b.body.getLeftWheel(), b.body.getRightWheel());
        motor.addInput(wheels);
        mind.insertCodelet(motor, CyclePhase.MOTOR);
        return new Wiring(mind, senses, installed.touchHearing(), state, action, encoder, q, learner, rewards,
                List.copyOf(listeners));
    }

    private record Installed(Senses senses, TouchHearingAttention touchHearing) {
    }

    /**
     * The SENSING phase and, for an attentive spec, the attention pathway: installed once, here.
     * The pose is read when {@code readPose} and the body has one; {@code needsPose} makes it a
     * requirement.
     */
    private static Installed installSenses(Mind mind, Builder b, boolean readPose, boolean needsPose) {
        AgentSpec spec = b.spec;
        DifferentialDrive body = b.body;
        Memory groundTruth = null;
        if (readPose && body instanceof PoseSensor pose) {
            MemoryObject m = mind.createMemoryObject(GroundTruthCodelet.OUTPUT);
            GroundTruthCodelet getPose = new GroundTruthCodelet(pose, GroundTruthCodelet.OUTPUT);
            getPose.addOutput(m);
            mind.insertCodelet(getPose, CyclePhase.SENSING);
            groundTruth = m;
        } else if (needsPose) {
            throw missing(body, "a pose (PoseSensor)", "rotations towards or away from the winner and a novelty reward");
        }
        SonarArray ranges = require(body, SonarArray.class, "range sensors (SonarArray)", "the learner's state");
        double[] bearings = ranges.getSonarBearings();
        if (!spec.attentive() && b.ior != null) {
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
        InhibitionOfReturn ior = b.ior != null ? b.ior : new ExponentialInhibitionOfReturn(spec.attention().ior());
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
        c.setHeadings(senses.sonarBearings);
        c.addInput(senses.attention().getWinnerMemory());
        c.addInput(senses.groundTruth());
        return c;
    }

    /**
     * @param spec what the agent is
     * @param body the body the mind senses and drives: the capabilities the spec needs
     * @return a builder with the defaults
     */
    public static Builder builder(AgentSpec spec, DifferentialDrive body) {
        return new Builder(spec, body);
    }

    /**
     * Builds the agent's mind around a body: {@code builder(spec, body).seed(learnerSeed).build()}.
     *
     * @param spec        what the agent is
     * @param body        the body the mind senses and drives
     * @param learnerSeed seed of the learner's generator
     * @return the agent, its mind stepped and not yet run
     */
    public static LearningAgent build(AgentSpec spec, DifferentialDrive body, long learnerSeed) {
        return builder(spec, body).seed(learnerSeed).build();
    }

    /**
     * Builds the agent's mind around a body, with a reward function of one's own in place of the
     * spec's {@link AgentSpec#rewards()}.
     *
     * @param spec        what the agent is; its rewards are not used
     * @param body        the body the mind senses and drives
     * @param learnerSeed seed of the learner's generator
     * @param rewards     the reward of each executed action
     * @return the agent, its mind stepped and not yet run
     */
    public static LearningAgent build(AgentSpec spec, DifferentialDrive body, long learnerSeed,
            RewardFunction rewards) {
        return builder(spec, body).seed(learnerSeed).rewards(rewards).build();
    }

    /** Forgets the attention pathway's buffers and winners: {@link Episode} calls it before an episode. */
    @Override
    public void resetPerception() {
        if (attention != null) {
            attention.reset();
        }
    }

    /** @return what the agent is */
    public AgentSpec spec() {
        return spec;
    }

    /** @return the stepped mind */
    @Override
    public Mind mind() {
        return mind;
    }

    /** @return the Q-learner (its table, generator and semantics) */
    public TabularLearner q() {
        return q;
    }

    /** @return the learner codelet */
    @Override
    public LearnerCodelet learner() {
        return learner;
    }

    /** @return the memories the agent's senses fill, as its behaviours see them */
    public Senses senses() {
        return senses;
    }

    /** @return the attention pathway, or null for a non-attentive agent */
    public AttentionPathway attention() {
        return attention;
    }

    /**
     * @return the pathway with the touch and hearing senses' feature maps (null maps for a sense
     *         the spec does not list), or null for a non-attentive agent
     */
    public TouchHearingAttention touchAndHearing() {
        return touchHearing;
    }
}

package io.github.conaim.agent;

import io.github.conaim.attention.InhibitionOfReturn;
import io.github.conaim.attention.pioneer.AttentionPathway;
import io.github.conaim.attention.pioneer.TouchHearingAttention;
import io.github.conaim.behavior.WheelCommand;
import io.github.conaim.behavior.WheelsContainer;
import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.Memory;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.LearnerCodelet;
import io.github.conaim.learning.RewardFunction;
import io.github.conaim.learning.TabularLearner;
import io.github.conaim.robot.DifferentialDrive;
import io.github.conaim.robot.PoseSensor;
import io.github.conaim.robot.codelets.GroundTruthCodelet;
import io.github.conaim.robot.codelets.MotorCodelet;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;

/**
 * The learning agent of thesis Fig. 7.2, wired in a stepped {@link Mind} around one body. Its
 * {@link Builder} assembles every agent's mind (the EXP01–06 agents, the Piagetian agents, the
 * validation robot and the {@link Environment} are configurations of it; the package's
 * {@code MindWiring} does the wiring, top to bottom):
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
 * The learner's ε is the spec's ({@link AgentSpec.Exploration}); the runner tells the agent the
 * number of training episodes ({@link #exploreForTraining(int)}) and when testing begins
 * ({@link #exploreForTesting()}).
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
     * Assembles an agent from its spec and the body it lives in. Every setting has a default:
     * seed 0, the spec's rewards, senses and behaviours (the thesis's for the actions it gives none),
     * SPEC §5's inhibition of return.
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
         * @param factory makes its behaviour codelet, in place of the spec's
         *                ({@link AgentSpec#behaviours()}) or the thesis's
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
            return new Environment(assembly(), EnvSpec.custom(maxActions));
        }

        /**
         * Builds a Gym-style environment as {@link #buildEnvironment(int)} does, described by
         * {@code spec}: its {@link EnvSpec#maxEpisodeSteps()} is the action limit.
         *
         * @param spec what the environment is made as (the registry's id, profile and metadata)
         * @return the environment
         * @throws IllegalArgumentException as {@link #buildEnvironment(int)}
         */
        public Environment buildEnvironment(EnvSpec spec) {
            return new Environment(assembly(), java.util.Objects.requireNonNull(spec, "spec"));
        }

        private MindWiring.Assembly assembly() {
            Map<String, BehaviourFactory> all = new HashMap<>(spec.behaviours());
            all.putAll(behaviours);
            return new MindWiring.Assembly(spec, body, seed, rewards, Map.copyOf(all), ior);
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
            Mind mind = Mind.stepped(MindWiring.cyclePeriodMs(body));
            Senses senses = MindWiring.installSenses(mind, assembly(), false, false).senses();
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
        MindWiring.Wiring w = MindWiring.wire(b.assembly(), true);
        this.spec = b.spec;
        this.mind = w.mind();
        this.q = w.q();
        this.learner = w.learner();
        this.attention = w.senses().attention();
        this.touchHearing = w.touchHearing();
        this.senses = w.senses();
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

    /**
     * Sets the learner's ε for training episodes 0 … {@code episodes} − 1 from the spec's
     * {@link AgentSpec.Exploration}: linear from {@code epsilonStart} to {@code epsilonEnd}, applied
     * at each {@link LearnerCodelet#beginEpisode(int)} through
     * {@link LearnerCodelet#setTrainingSchedule}. With no training episode it leaves ε alone. Until
     * this or {@link #exploreForTesting()} is called the learner keeps its initial ε
     * ({@link io.github.conaim.learning.QLearning#DEFAULT_EPSILON}).
     *
     * @param episodes the run's number of training episodes, not negative
     */
    public void exploreForTraining(int episodes) {
        if (episodes < 0) {
            throw new IllegalArgumentException("the number of training episodes must not be negative, got " + episodes);
        }
        learner.setTrainingSchedule(episodes == 0 ? null : spec.learner().exploration().training(episodes));
    }

    /**
     * Sets the learner's ε for test episodes: the spec's {@link AgentSpec.Exploration#testEpsilon()},
     * the probability of a random action under every learner, applied at each
     * {@link LearnerCodelet#beginEpisode(int)} through {@link LearnerCodelet#setEpsilonSchedule}.
     */
    public void exploreForTesting() {
        learner.setEpsilonSchedule(spec.learner().exploration().test());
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

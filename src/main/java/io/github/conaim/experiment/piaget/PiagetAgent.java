package io.github.conaim.experiment.piaget;

import io.github.conaim.agent.AgentSpec;
import io.github.conaim.agent.EpisodicAgent;
import io.github.conaim.agent.LearningAgent;
import io.github.conaim.attention.pioneer.AttentionParameters;
import io.github.conaim.attention.pioneer.TouchHearingAttention;
import io.github.conaim.behavior.HeadingController;
import io.github.conaim.behavior.TargetLatch;
import io.github.conaim.core.Mind;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.LearnerCodelet;
import io.github.conaim.learning.QLearning;
import io.github.conaim.learning.RewardFunction;
import io.github.conaim.learning.StateMode;
import io.github.conaim.robot.OutsideCommunication;

/**
 * The mind of the Piagetian experiments: the attentional pathway with touch and/or
 * hearing ({@link TouchHearingAttention}), Q-learning over the salience map (state mode SALIENCE,
 * eq. 7.1), and four behaviours: rotate towards the winner, turn left, turn right, do nothing.
 * The robot never drives forward: these are "look at" experiments, it turns on the spot.
 *
 * <p><b>Reward</b> (not the thesis's action rewards, which reward any turn): an external
 * {@link EnvironmentReward} that the experiment sets after every physics cycle from the world's
 * ground truth, as a caregiver who answers the infant's looking would: 1 when the robot looks at
 * the stimulus (within the experiment's tolerance), else 0. The learner's state is still only the
 * salience map; the reward is never an input.
 *
 * <p><b>Substages.</b> {@link Kind#RANDOM} is substage 1 ("random moves"): the same mind with
 * ε = 1 (its spec's test ε) and a frozen table, so every cycle picks one of the four actions
 * uniformly. {@link Kind#LEARNED} is substage 2: ε decays linearly from {@code epsilonStart} to 0
 * over the training episodes, then tests greedily on the frozen table. The ε of each kind is its
 * spec's ({@link #spec(TargetLatch, PiagetParameters, Kind)}), applied by the agent
 * ({@link LearningAgent#exploreForTraining(int)}, {@link LearningAgent#exploreForTesting()}).
 */
public final class PiagetAgent implements EpisodicAgent {

    /** Substage 1 (random moves) or substage 2 (learned). */
    public enum Kind {
        /** Uniformly random actions: substage 1. */
        RANDOM,
        /** Q-learning over the salience map: substage 2. */
        LEARNED,
        /** Always rotate towards the winner: the attentional reflex alone, a reference for what the pathway allows. */
        REFLEX
    }

    /**
     * F1's score in these experiments [resolution]: RARITY (1 − count/N), not eq. 6.2's AGREEMENT.
     * On an open floor nothing changes in most directions; AGREEMENT scores every unchanged
     * direction 1, so the salience map is flat but positive, a winner is elected at index 0 by the
     * tie rule and inhibition of return then walks attention over nothing, and the min-max state
     * of eq. 7.1 cannot tell such a bump from a touch. RARITY scores unchanged directions 0: only
     * what changes (a moving object) and what touches or sounds is salient.
     */
    public static final io.github.conaim.sensory.pioneer.DirectionScore DIRECTION_SCORE =
            io.github.conaim.sensory.pioneer.DirectionScore.RARITY;

    /** The actions, in Q-table order. */
    public static final ActionSet ACTIONS = ActionSet.of(Action.ROTATE_TOWARDS_WINNER, Action.TURN_LEFT,
            Action.TURN_RIGHT, Action.DO_NOTHING);

    /** A reward the experiment sets before each cycle; collisions give 0. */
    public static final class EnvironmentReward implements RewardFunction {
        private double value;

        /** @param v the reward of the action just executed */
        public void set(double v) {
            value = v;
        }

        @Override
        public double reward(Step step) {
            return step.collided() ? 0.0 : value;
        }
    }

    private final LearningAgent agent;
    private final QLearning q;
    private final EnvironmentReward reward = new EnvironmentReward();

    /**
     * The agent builder's Piagetian configuration: attentive with the chosen touch and hearing,
     * state SALIENCE, the four {@link #ACTIONS} with the thesis's wheels, the standard learner.
     *
     * @param body     the body
     * @param options  which of touch and hearing join the salience map
     * @param latch    when the rotation's target is fixed
     * @param p        the learning parameters
     * @param kind     which agent: its exploration ({@link #spec(TargetLatch, PiagetParameters, Kind)})
     * @param seed     the learner's seed
     */
    public PiagetAgent(OutsideCommunication body, TouchHearingAttention.Options options, TargetLatch latch,
            PiagetParameters p, Kind kind, long seed) {
        agent = LearningAgent.builder(spec(latch, p, kind), body).seed(seed).rewards(reward).touchAndHearing(options)
                .build();
        q = (QLearning) agent.q();
    }

    /**
     * @param latch when the rotation's target is fixed
     * @param p     the learning parameters
     * @param kind  which agent: training ε of {@code p.learner()} for every kind, test ε
     *              1 for {@link Kind#RANDOM} (random moves) and 0 (greedy) otherwise
     * @return the spec of the Piagetian agent
     */
    public static AgentSpec spec(TargetLatch latch, PiagetParameters p, Kind kind) {
        AgentSpec.Learner learner = p.learner().withExploration(p.learner().exploration()
                .withTestEpsilon(kind == Kind.RANDOM ? 1.0 : 0.0));
        return new AgentSpec(true, StateMode.SALIENCE, ACTIONS, learner, AgentSpec.Rewards.THESIS,
                AgentSpec.Wheels.THESIS, new AgentSpec.Rotation(HeadingController.DEFAULT_MAX_ANGULAR_SPEED, latch),
                AttentionParameters.DEFAULTS.withDirectionScore(DIRECTION_SCORE));
    }

    /** Sets up training: learning on, the spec's ε decaying linearly over {@code episodes}. */
    public void train(int episodes) {
        agent.learner().setLearning(true);
        agent.exploreForTraining(episodes);
    }

    /** Sets up testing: frozen table, the spec's test ε (greedy; 1 for the random agent). */
    public void test() {
        agent.learner().setLearning(false);
        agent.exploreForTesting();
    }

    /** Sets up the reflex agent: frozen table where rotating towards the winner is best in every state. */
    public void reflex() {
        int a = ACTIONS.indexOf(Action.ROTATE_TOWARDS_WINNER);
        for (int s = 0; s < q.getStatesCount(); s++) {
            q.setQ(1.0, s, a);
        }
        test();
    }

    /** Forgets buffers and winners: call before each episode. */
    @Override
    public void resetPerception() {
        agent.resetPerception();
    }

    /** @return the mind */
    @Override
    public Mind mind() {
        return agent.mind();
    }

    /** @return the learner */
    @Override
    public LearnerCodelet learner() {
        return agent.learner();
    }

    /** @return the Q table */
    public QLearning q() {
        return q;
    }

    /** @return the reward the experiment sets */
    public EnvironmentReward reward() {
        return reward;
    }

    /** @return the attention pathway */
    public TouchHearingAttention attention() {
        return agent.touchAndHearing();
    }
}

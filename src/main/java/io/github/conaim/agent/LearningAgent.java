package io.github.conaim.agent;

import io.github.conaim.attention.pioneer.AttentionPathway;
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
import io.github.conaim.learning.LearnerCodelet;
import io.github.conaim.learning.RewardFunction;
import io.github.conaim.learning.StateDiscretiser;
import io.github.conaim.learning.StateDiscretiserCodelet;
import io.github.conaim.learning.StateMode;
import io.github.conaim.learning.TabularLearner;
import io.github.conaim.robot.OutsideCommunication;
import io.github.conaim.robot.codelets.GetSonarCodelet;
import io.github.conaim.robot.codelets.GroundTruthCodelet;
import io.github.conaim.sensory.TimedMap;
import java.util.Objects;

/**
 * The learning agent of thesis Fig. 7.2, wired in a stepped {@link Mind} around one body. This is
 * the one place the learning cycle is assembled; read it top to bottom:
 * <ol>
 *   <li>SENSING: the ground truth (pose) and, for a non-attentive agent, the sonars; an attentive
 *       agent gets the whole CONAIM bottom-up pathway ({@link AttentionPathway}: sonar and laser
 *       buffers, feature maps, combined and salience maps, winner-takes-all with inhibition of
 *       return);</li>
 *   <li>LEARNING: the state discretiser (eq. 7.1) over the salience map, the sonars or both, then
 *       the learner codelet, which rewards the last action, updates Q and chooses the next one;</li>
 *   <li>BEHAVIOR: one behaviour codelet per action, each writing its wheel speeds into the
 *       {@link WheelsContainer} with evaluation 1 when the learner chose it;</li>
 *   <li>MOTOR: the motor codelet, which applies the container's choice to the wheels.</li>
 * </ol>
 *
 * <p>An {@link Episode} runs it: {@code Episode.run(agent, body, …)}.
 *
 * <pre>{@code
 * SimOutsideCommunication body = SimOutsideCommunication.of(new SceneLoader().loadStandard("static"));
 * AgentSpec spec = AgentSpec.thesis(true, StateMode.SALIENCE, ActionSet.GO_TO_SALIENCE);
 * LearningAgent agent = LearningAgent.build(spec, body, 42L);
 * }</pre>
 */
public final class LearningAgent implements EpisodicAgent {

    /** Memory the ground-truth codelet writes. */
    public static final String GROUND_TRUTH = GroundTruthCodelet.OUTPUT;

    private final AgentSpec spec;
    private final Mind mind;
    private final TabularLearner q;
    private final LearnerCodelet learner;
    private final AttentionPathway attention;

    private LearningAgent(AgentSpec spec, OutsideCommunication body, long learnerSeed, RewardFunction rewards) {
        this.spec = Objects.requireNonNull(spec, "spec");
        Objects.requireNonNull(rewards, "rewards");
        Objects.requireNonNull(body, "body");
        this.mind = Mind.stepped(spec.cyclePeriodMs());

        MemoryObject groundTruth = mind.createMemoryObject(GroundTruthCodelet.OUTPUT);
        GroundTruthCodelet readPose = new GroundTruthCodelet(body, GroundTruthCodelet.OUTPUT);
        readPose.addOutput(groundTruth);
        mind.insertCodelet(readPose, CyclePhase.SENSING);
        Memory sonar;
        if (spec.attentive()) {
            attention = AttentionPathway.install(mind, body, spec.attention());
            sonar = attention.getSonarMemory();
        } else {
            attention = null;
            MemoryObject sonarMemory = mind.createMemoryObject(GetSonarCodelet.OUTPUT);
            GetSonarCodelet getSonar = new GetSonarCodelet(body, GetSonarCodelet.OUTPUT);
            getSonar.addOutput(sonarMemory);
            mind.insertCodelet(getSonar, CyclePhase.SENSING);
            sonar = sonarMemory;
        }

        StateMode mode = spec.stateMode();
        AgentSpec.Learner ls = spec.learner();
        StateDiscretiser discretiser = new StateDiscretiser(mode, ls.tau(), ls.lambda())
                .withSalienceScaling(ls.salienceScaling());
        StateDiscretiserCodelet stateCodelet = new StateDiscretiserCodelet(discretiser, body.getSonarRange());
        MemoryObject state = mind.createMemoryObject(LearnerCodelet.STATE_MEMORY);
        if (mode != StateMode.SONAR) {
            stateCodelet.addInput(attention.getSalienceMemory());
            stateCodelet.setSalienceReader(info -> ((TimedMap) info).toArray());
        }
        if (mode != StateMode.SALIENCE) {
            stateCodelet.addInput(sonar);
        }
        stateCodelet.addOutput(state);
        mind.insertCodelet(stateCodelet, CyclePhase.LEARNING);

        q = TabularLearner.create(ls.semantics(), ls.cst(), discretiser.stateCount(), spec.actions(), learnerSeed);
        q.setAlpha(ls.alpha());
        q.setGamma(ls.gamma());
        learner = new LearnerCodelet(q, spec.actions(), rewards);
        MemoryObject action = mind.createMemoryObject(LearnerCodelet.ACTION_MEMORY);
        learner.addInput(state);
        learner.addOutput(action);
        mind.insertCodelet(learner, CyclePhase.LEARNING);

        WheelsContainer wheels = WheelsContainer.create(mind);
        for (Action a : spec.actions().asList()) {
            BehaviorCodelet b = behaviour(a, spec);
            b.addInput(action);
            b.addOutput(wheels);
            if (b instanceof RotateBehaviorCodelet rotate) {
                rotate.addInput(attention.getWinnerMemory());
                rotate.addInput(groundTruth);
                learner.addEpisodeListener(rotate);
            }
            mind.insertCodelet(b, CyclePhase.BEHAVIOR);
        }
        WheelsCommandCodelet motor = new WheelsCommandCodelet(body.getLeftWheel(), body.getRightWheel());
        motor.addInput(wheels);
        mind.insertCodelet(motor, CyclePhase.MOTOR);
    }

    /**
     * Builds the agent's mind around a body.
     *
     * @param spec        what the agent is
     * @param body        the body the mind senses and drives
     * @param learnerSeed seed of the learner's generator
     * @return the agent, its mind stepped and not yet run
     */
    public static LearningAgent build(AgentSpec spec, OutsideCommunication body, long learnerSeed) {
        return new LearningAgent(spec, body, learnerSeed, spec.rewards().function());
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
    public static LearningAgent build(AgentSpec spec, OutsideCommunication body, long learnerSeed,
            RewardFunction rewards) {
        return new LearningAgent(spec, body, learnerSeed, rewards);
    }

    private static BehaviorCodelet behaviour(Action a, AgentSpec spec) {
        AgentSpec.Wheels w = spec.wheels();
        AgentSpec.Rotation r = spec.rotation();
        switch (a) {
            case MOVE_FORWARD:
                return new MoveForwardCodelet(w.forward());
            case TURN_LEFT:
                return new TurnLeftCodelet(w.turnLeft());
            case TURN_RIGHT:
                return new TurnRightCodelet(w.turnRight());
            case DO_NOTHING:
                return new DoNothingCodelet();
            case ROTATE_TOWARDS_WINNER:
                return new RotateTowardsWinnerCodelet(r.controller(), r.latch());
            case ROTATE_AWAY_FROM_WINNER:
                return new RotateAwayFromWinnerCodelet(r.controller(), r.latch());
            default:
                throw new IllegalArgumentException("no behaviour for " + a);
        }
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

    /** @return the attention pathway, or null for a non-attentive agent */
    public AttentionPathway attention() {
        return attention;
    }
}

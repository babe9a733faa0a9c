package io.github.conaim.experiment;

import io.github.conaim.attention.pioneer.AttentionParameters;
import io.github.conaim.attention.pioneer.AttentionPathway;
import io.github.conaim.behavior.BehaviorCodelet;
import io.github.conaim.behavior.DoNothingCodelet;
import io.github.conaim.behavior.HeadingController;
import io.github.conaim.behavior.MoveForwardCodelet;
import io.github.conaim.behavior.RotateAwayFromWinnerCodelet;
import io.github.conaim.behavior.RotateBehaviorCodelet;
import io.github.conaim.behavior.RotateTowardsWinnerCodelet;
import io.github.conaim.behavior.TargetLatch;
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
import io.github.conaim.learning.ActionRewards;
import io.github.conaim.learning.LearnerCodelet;
import io.github.conaim.learning.QLearning;
import io.github.conaim.learning.StateDiscretiser;
import io.github.conaim.learning.StateDiscretiserCodelet;
import io.github.conaim.learning.StateMode;
import io.github.conaim.robot.OutsideCommunication;
import io.github.conaim.robot.codelets.GetSonarCodelet;
import io.github.conaim.robot.codelets.GroundTruthCodelet;
import io.github.conaim.sensory.pioneer.DirectionScore;
import io.github.conaim.sensory.TimedMap;

/**
 * The learning agent of thesis Fig. 7.2, wired in a stepped {@link Mind} around one body:
 * sensing (sonar, laser, ground truth), the CONAIM bottom-up pathway for attentive agents, the
 * state discretiser and learner, one behaviour codelet per action writing into the
 * {@link WheelsContainer}, and the motor codelet that applies the container's choice.
 */
public final class LearningAgent {

    /** Memory the ground-truth codelet writes. */
    public static final String GROUND_TRUTH = RotateBehaviorCodelet.GROUND_TRUTH_MEMORY;

    private final Configuration configuration;
    private final Mind mind;
    private final QLearning q;
    private final LearnerCodelet learner;
    private final AttentionPathway attention;
    private final StateDiscretiserCodelet stateCodelet;

    /**
     * Builds the agent's mind.
     *
     * @param configuration the experiment and state mode
     * @param params        the run's parameters
     * @param body          the body the mind senses and drives
     * @param learnerSeed   seed of the learner's generator
     */
    public LearningAgent(Configuration configuration, ExperimentConfig params, OutsideCommunication body,
            long learnerSeed) {
        this.configuration = configuration;
        this.mind = Mind.stepped(params.cyclePeriodMs);
        ExperimentId exp = configuration.experiment();

        MemoryObject groundTruth = mind.createMemoryObject(GROUND_TRUTH);
        GroundTruthCodelet readPose = new GroundTruthCodelet(body, GROUND_TRUTH);
        readPose.addOutput(groundTruth);
        mind.insertCodelet(readPose, CyclePhase.SENSING);
        Memory sonar;
        if (exp.attentive()) {
            AttentionParameters ap = AttentionParameters.DEFAULTS
                    .withDirectionScore(DirectionScore.valueOf(params.directionScore));
            attention = AttentionPathway.install(mind, body, ap);
            sonar = attention.getSonarMemory();
        } else {
            attention = null;
            MemoryObject sonarMemory = mind.createMemoryObject(AttentionPathway.SONAR);
            GetSonarCodelet getSonar = new GetSonarCodelet(body, AttentionPathway.SONAR);
            getSonar.addOutput(sonarMemory);
            mind.insertCodelet(getSonar, CyclePhase.SENSING);
            sonar = sonarMemory;
        }

        StateMode mode = configuration.mode();
        StateDiscretiser discretiser = new StateDiscretiser(mode, params.tau, params.lambda);
        stateCodelet = new StateDiscretiserCodelet(discretiser, body.getSonarRange());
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

        q = new QLearning(discretiser.stateCount(), exp.actions().size(), learnerSeed);
        q.setAlpha(params.alpha);
        q.setGamma(params.gamma);
        learner = new LearnerCodelet(q, exp.actions(), new ActionRewards(params.rewardForward, params.rewardTurn,
                params.rewardDoNothing, params.rewardCollision));
        MemoryObject action = mind.createMemoryObject(LearnerCodelet.ACTION_MEMORY);
        learner.addInput(state);
        learner.addOutput(action);
        mind.insertCodelet(learner, CyclePhase.LEARNING);

        WheelsContainer wheels = WheelsContainer.create(mind);
        for (Action a : exp.actions().asList()) {
            BehaviorCodelet b = behaviour(a, params);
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

    private static BehaviorCodelet behaviour(Action a, ExperimentConfig p) {
        TargetLatch latch = TargetLatch.valueOf(p.rotateLatch);
        switch (a) {
            case MOVE_FORWARD:
                return new MoveForwardCodelet(new WheelCommand(p.forwardWheels[0], p.forwardWheels[1]));
            case TURN_LEFT:
                return new TurnLeftCodelet(new WheelCommand(p.turnLeftWheels[0], p.turnLeftWheels[1]));
            case TURN_RIGHT:
                return new TurnRightCodelet(new WheelCommand(p.turnRightWheels[0], p.turnRightWheels[1]));
            case DO_NOTHING:
                return new DoNothingCodelet();
            case ROTATE_TOWARDS_WINNER:
                return new RotateTowardsWinnerCodelet(new HeadingController(), latch);
            case ROTATE_AWAY_FROM_WINNER:
                return new RotateAwayFromWinnerCodelet(new HeadingController(), latch);
            default:
                throw new IllegalArgumentException("no behaviour for " + a);
        }
    }

    /** Forgets the attention pathway's buffers and winners: call before an episode. */
    public void resetPerception() {
        if (attention != null) {
            attention.reset();
        }
    }

    /** @return the configuration */
    public Configuration configuration() {
        return configuration;
    }

    /** @return the stepped mind */
    public Mind mind() {
        return mind;
    }

    /** @return the Q table */
    public QLearning q() {
        return q;
    }

    /** @return the learner codelet */
    public LearnerCodelet learner() {
        return learner;
    }

    /** @return the attention pathway, or null for a non-attentive agent */
    public AttentionPathway attention() {
        return attention;
    }
}

package io.github.conaim.experiment.validation;

import io.github.conaim.agent.AgentSpec;
import io.github.conaim.agent.LearningAgent;
import io.github.conaim.agent.LookingAgent;
import io.github.conaim.attention.InhibitionOfReturn;
import io.github.conaim.attention.pioneer.AttentionParameters;
import io.github.conaim.attention.pioneer.AttentionPathway;
import io.github.conaim.behavior.WheelCommand;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.StateMode;
import io.github.conaim.robot.OutsideCommunication;
import io.github.conaim.robot.codelets.MotorCodelet;

/**
 * The mind of the attentional modules validation (thesis §6.6, Fig. 6.7): the agent builder's
 * {@linkplain LearningAgent.Builder#buildLooking looking configuration}. The Get Sonar and Get
 * Laser codelets in SENSING, the whole bottom-up pathway of {@link AttentionPathway} (buffers, F1,
 * F2, combined, salience, decision making with IOR), and a {@link MotorCodelet} that applies the
 * fixed wheel speeds held by {@value #WHEELS}: {0, 0}, the robot stands still. No learner, no
 * behaviours: the thesis's validation robot only looks.
 */
public final class ValidationAgent {

    /** Memory holding the fixed wheel speeds {left, right}, rad/s; set at deployment, only read. */
    public static final String WHEELS = MotorCodelet.INPUT;

    private final LookingAgent agent;

    /**
     * @param body          the attentive robot; the mind steps its cycle period
     *                      ({@code SimulatedBody.cyclePeriodMs()}, 100 ms for a body that does not fix one)
     * @param params        the pathway's parameters
     * @param ior           the attentional course of a winner (SPEC §5's, or a control)
     */
    public ValidationAgent(OutsideCommunication body, AttentionParameters params, InhibitionOfReturn ior) {
        AgentSpec spec = AgentSpec.thesis(true, StateMode.SALIENCE, ActionSet.GO_TO_SALIENCE).withAttention(params);
        agent = LearningAgent.builder(spec, body).inhibitionOfReturn(ior).buildLooking(new WheelCommand(0.0, 0.0));
    }

    /** @return the looking agent the builder made, which {@link io.github.conaim.agent.Episode} runs */
    public LookingAgent agent() {
        return agent;
    }

    /** @return the stepped mind */
    public Mind mind() {
        return agent.mind();
    }

    /** @return the attention pathway's handles */
    public AttentionPathway attention() {
        return agent.attention();
    }

    /** @return the memory of the fixed wheel speeds */
    public MemoryObject wheels() {
        return agent.wheels();
    }
}

package io.github.conaim.experiment;

import io.github.conaim.attention.InhibitionOfReturn;
import io.github.conaim.attention.pioneer.AttentionParameters;
import io.github.conaim.attention.pioneer.AttentionPathway;
import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import io.github.conaim.robot.OutsideCommunication;
import io.github.conaim.robot.codelets.GetLaserCodelet;
import io.github.conaim.robot.codelets.GetSonarCodelet;
import io.github.conaim.robot.codelets.MotorCodelet;
import java.util.Objects;

/**
 * The mind of the attentional modules validation (thesis §6.6, Fig. 6.7), in a stepped
 * {@link Mind}: the Get Sonar and Get Laser codelets in SENSING, the whole bottom-up pathway of
 * {@link AttentionPathway} (buffers, F1, F2, combined, salience, decision making with IOR), and a
 * {@link MotorCodelet} that applies the fixed wheel speeds held by {@value #WHEELS}: {0, 0}, the
 * robot stands still. No learner, no behaviours, no ground truth: the thesis's validation robot
 * only looks.
 */
public final class ValidationAgent {

    /** Memory holding the fixed wheel speeds {left, right}, rad/s; set at deployment, only read. */
    public static final String WHEELS = MotorCodelet.INPUT;

    private final Mind mind;
    private final AttentionPathway attention;
    private final MemoryObject wheels;

    /**
     * @param body          the attentive robot
     * @param params        the pathway's parameters
     * @param ior           the attentional course of a winner (SPEC §5's, or a control)
     * @param cyclePeriodMs simulated milliseconds per cognitive cycle
     */
    public ValidationAgent(OutsideCommunication body, AttentionParameters params, InhibitionOfReturn ior,
            int cyclePeriodMs) {
        Objects.requireNonNull(body, "body");
        mind = Mind.stepped(cyclePeriodMs);
        MemoryObject sonar = mind.createMemoryObject(GetSonarCodelet.OUTPUT);
        MemoryObject laser = mind.createMemoryObject(GetLaserCodelet.OUTPUT);
        GetSonarCodelet getSonar = new GetSonarCodelet(body, GetSonarCodelet.OUTPUT);
        getSonar.addOutput(sonar);
        mind.insertCodelet(getSonar, CyclePhase.SENSING);
        GetLaserCodelet getLaser = new GetLaserCodelet(body, GetLaserCodelet.OUTPUT);
        getLaser.addOutput(laser);
        mind.insertCodelet(getLaser, CyclePhase.SENSING);
        attention = AttentionPathway.install(mind, sonar, laser, params, ior);
        wheels = mind.createMemoryObject(WHEELS, new double[] {0.0, 0.0});
        MotorCodelet motor = new MotorCodelet(body, WHEELS);
        motor.addInput(wheels);
        mind.insertCodelet(motor, CyclePhase.MOTOR);
    }

    /** @return the stepped mind */
    public Mind mind() {
        return mind;
    }

    /** @return the attention pathway's handles */
    public AttentionPathway attention() {
        return attention;
    }

    /** @return the memory of the fixed wheel speeds */
    public MemoryObject wheels() {
        return wheels;
    }
}

package io.github.conaim.robot.codelets;

import io.github.conaim.robot.PoseSensor;
import io.github.conaim.robot.Pose;

/** The thesis's Ground Truth codelet (§7.2): the robot's pose into the {@value #OUTPUT} memory. */
public final class GroundTruthCodelet extends SensorCodelet<Pose> {

    /** Default output memory name. */
    public static final String OUTPUT = "GROUND_TRUTH";

    /** @param body the robot's outside communication */
    public GroundTruthCodelet(PoseSensor body) {
        this(body, OUTPUT);
    }

    /**
     * @param body       the robot's outside communication
     * @param outputName the output memory's name
     */
    public GroundTruthCodelet(PoseSensor body, String outputName) {
        super(body.getGroundTruth(), outputName, "GroundTruthCodelet");
    }
}

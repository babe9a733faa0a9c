package io.github.conaim.robot.codelets;

import io.github.conaim.robot.OutsideCommunication;

/** The thesis's Get Laser codelet: the 180 laser readings (m) into the {@value #OUTPUT} memory. */
public final class GetLaserCodelet extends SensorCodelet<double[]> {

    /** Default output memory name. */
    public static final String OUTPUT = "LASER";

    /** @param body the robot's outside communication */
    public GetLaserCodelet(OutsideCommunication body) {
        this(body, OUTPUT);
    }

    /**
     * @param body       the robot's outside communication
     * @param outputName the output memory's name
     */
    public GetLaserCodelet(OutsideCommunication body, String outputName) {
        super(body.getLaser(), outputName, "GetLaserCodelet");
    }
}

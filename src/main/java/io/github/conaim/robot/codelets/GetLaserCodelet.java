package io.github.conaim.robot.codelets;

import io.github.conaim.robot.LaserScanner;

/** The thesis's Get Laser codelet: the 180 laser readings (m) into the {@value #OUTPUT} memory. */
public final class GetLaserCodelet extends SensorCodelet<double[]> {

    /** Default output memory name. */
    public static final String OUTPUT = "LASER";

    /** @param body the robot's outside communication */
    public GetLaserCodelet(LaserScanner body) {
        this(body, OUTPUT);
    }

    /**
     * @param body       the robot's outside communication
     * @param outputName the output memory's name
     */
    public GetLaserCodelet(LaserScanner body, String outputName) {
        super(body.getLaser(), outputName, "GetLaserCodelet");
    }
}

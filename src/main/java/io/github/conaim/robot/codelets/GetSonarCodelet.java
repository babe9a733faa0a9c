package io.github.conaim.robot.codelets;

import io.github.conaim.robot.SonarArray;

/** The thesis's Get Sonar codelet: the 8 front sonar readings (m) into the {@value #OUTPUT} memory. */
public final class GetSonarCodelet extends SensorCodelet<double[]> {

    /** Default output memory name. */
    public static final String OUTPUT = "SONAR";

    /** @param body the robot's outside communication */
    public GetSonarCodelet(SonarArray body) {
        this(body, OUTPUT);
    }

    /**
     * @param body       the robot's outside communication
     * @param outputName the output memory's name
     */
    public GetSonarCodelet(SonarArray body, String outputName) {
        super(body.getSonar(), outputName, "GetSonarCodelet");
    }
}

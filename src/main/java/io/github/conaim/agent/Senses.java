package io.github.conaim.agent;

import io.github.conaim.attention.pioneer.AttentionPathway;
import io.github.conaim.core.Memory;
import io.github.conaim.robot.PoseSensor;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;

/**
 * What a behaviour of one's own can read: the memories the agent's senses fill.
 *
 * @param groundTruth   the pose memory, or null when the body has no {@link PoseSensor}
 * @param sonar         the range readings memory ({@code double[]}, metres): the sonar sense's
 *                      reading
 * @param attention     the attention pathway (salience map, winner…), or null for a
 *                      non-attentive agent
 * @param sonarBearings the range sensors' bearings in the robot frame, radians (a copy)
 * @param installed     what each sense installed, by its name, in the spec's order
 */
public record Senses(Memory groundTruth, Memory sonar, AttentionPathway attention, double[] sonarBearings,
        Map<String, Sense.Installed> installed) {

    /** Copies the bearings and the map. */
    public Senses {
        sonarBearings = sonarBearings == null ? new double[0] : sonarBearings.clone();
        installed = Collections.unmodifiableMap(new LinkedHashMap<>(installed));
    }

    /**
     * @param sense a sense's name, e.g. {@code "touch"}
     * @return the memories it installed
     * @throws IllegalArgumentException if the agent has no such sense
     */
    public Sense.Installed of(String sense) {
        Sense.Installed i = installed.get(sense);
        if (i == null) {
            throw new IllegalArgumentException("the agent has no sense " + sense + "; it has "
                    + installed.keySet());
        }
        return i;
    }

    /** @return a copy of the bearings */
    @Override
    public double[] sonarBearings() {
        return sonarBearings.clone();
    }
}

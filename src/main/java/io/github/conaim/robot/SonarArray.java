package io.github.conaim.robot;

/**
 * A body's capability: a fan of range sensors (sonars, infrared…) of any count and geometry.
 * Readings are distances in metres, one per sensor, in the order of {@link #getSonarBearings()}.
 * The Pioneer's is SPEC §3's: 8 front sonars at +90°…−90° ({@link SonarHeadings}), range 1 m.
 */
public interface SonarArray {

    /** @return the range readings in metres, index 0 the first bearing */
    Sensor<double[]> getSonar();

    /** @return the maximum range in metres, used to normalise readings (SPEC §3: 1 m) */
    default double getSonarRange() {
        return 1.0;
    }

    /**
     * @return a copy of each sensor's bearing in the robot frame, radians counter-clockwise from
     *         the heading; the Pioneer's eight by default
     */
    default double[] getSonarBearings() {
        return SonarHeadings.radians();
    }
}

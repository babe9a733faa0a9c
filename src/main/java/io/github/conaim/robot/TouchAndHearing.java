package io.github.conaim.robot;

/**
 * Optional senses of a body beyond {@link OutsideCommunication} (the real Pioneer had
 * neither, thesis §7.2): a bumper ring of contact sensors and a left/right microphone pair. A body
 * that has them implements this interface next to {@code OutsideCommunication}, which stays
 * unchanged; minds test {@code body instanceof TouchAndHearing}.
 */
public interface TouchAndHearing {

    /** @return the bumper ring: per segment, in contact during the last cycle and time of last contact */
    Sensor<BumperReading> getBumper();

    /** @return the microphones: {left intensity, right intensity}, 0 in silence (intensity 1 = a level-1 source at 1 m) */
    Sensor<double[]> getMicrophones();

    /** @return the number of bumper segments */
    default int getBumperSegments() {
        return getBumper().getData().segments();
    }

    /**
     * @param k a bumper segment
     * @return the bearing of its centre in the robot frame, rad, counter-clockwise from the heading
     */
    double getBumperSegmentBearing(int k);
}

package io.github.conaim.robot;

/**
 * Touch, a sense of a body beyond {@link OutsideCommunication} (the real Pioneer had none, thesis
 * §7.2): a ring of bumper segments. A body that has it implements this interface next to its
 * other capabilities; the touch sense of an agent reads it.
 */
public interface Bumpers {

    /** @return the bumper ring: per segment, in contact during the last cycle and time of last contact */
    Sensor<BumperReading> getBumper();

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

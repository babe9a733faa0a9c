package io.github.conaim.robot;

/**
 * The headings of the Pioneer P3-DX's 8 front sonars in the robot frame (SPEC §3), index 0
 * leftmost: +90, +50, +30, +10, −10, −30, −50, −90 degrees. The salience map has one entry per
 * sonar direction, so the winner index ξ names one of these headings.
 */
public final class SonarHeadings {

    private static final double[] DEGREES = {90, 50, 30, 10, -10, -30, -50, -90};
    private static final double[] RADIANS = new double[DEGREES.length];

    static {
        for (int i = 0; i < DEGREES.length; i++) {
            RADIANS[i] = Math.toRadians(DEGREES[i]);
        }
    }

    private SonarHeadings() {
    }

    /** @return the number of front sonars, 8 */
    public static int count() {
        return DEGREES.length;
    }

    /** @return a copy of the headings in degrees */
    public static double[] degrees() {
        return DEGREES.clone();
    }

    /** @return a copy of the headings in radians */
    public static double[] radians() {
        return RADIANS.clone();
    }

    /**
     * @param index a sonar index, 0..7
     * @return its heading in radians, counter-clockwise positive
     * @throws IndexOutOfBoundsException if the index is not a front sonar
     */
    public static double radians(int index) {
        if (index < 0 || index >= RADIANS.length) {
            throw new IndexOutOfBoundsException("sonar index " + index + " outside [0, " + RADIANS.length + ")");
        }
        return RADIANS[index];
    }
}

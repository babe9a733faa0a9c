package io.github.conaim.experiment.validation;

import io.github.conaim.robot.SonarHeadings;
import io.github.conaim.robot.Pose;

/**
 * Where something lies as the attentive robot sees it: its bearing in the robot frame and the
 * front sonar direction (= salience-map index) nearest to that bearing. Used to tell whether the
 * attention winner points at the Braitenberg robot (thesis §6.6) from ground truth.
 */
public final class SonarBearing {

    private SonarBearing() {
    }

    /**
     * @param observer the attentive robot's pose
     * @param x        the target's x, m
     * @param y        the target's y, m
     * @return the target's bearing from the observer's heading, rad in (−π, π], counter-clockwise
     *         positive (left)
     */
    public static double bearing(Pose observer, double x, double y) {
        return wrap(Math.atan2(y - observer.y(), x - observer.x()) - observer.yaw());
    }

    /**
     * @param bearingRad a bearing in the robot frame, rad
     * @return the index 0..7 of the front sonar whose heading (+90, +50, +30, +10, −10, −30, −50,
     *         −90°) is nearest in angle; on a tie the lower (more leftward) index. Bearings behind
     *         the robot map to the nearest side sonar (0 or 7).
     */
    public static int nearestIndex(double bearingRad) {
        double b = wrap(bearingRad);
        double[] h = SonarHeadings.radians();
        int best = 0;
        double bestD = Double.POSITIVE_INFINITY;
        for (int i = 0; i < h.length; i++) {
            double d = Math.abs(wrap(b - h[i]));
            if (d < bestD) {
                bestD = d;
                best = i;
            }
        }
        return best;
    }

    /**
     * @param bearingRad a bearing in the robot frame, rad
     * @return whether it lies in the front half-plane the laser and the salience map cover, |b| ≤ π/2
     */
    public static boolean inFront(double bearingRad) {
        return Math.abs(wrap(bearingRad)) <= Math.PI / 2;
    }

    /** @return {@code a} wrapped to (−π, π] */
    public static double wrap(double a) {
        double w = Math.IEEEremainder(a, 2 * Math.PI);
        return w <= -Math.PI ? w + 2 * Math.PI : w;
    }
}

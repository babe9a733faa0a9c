package io.github.conaim.sim;

import io.github.conaim.robot.Pose;
import java.util.List;

/**
 * What to draw over a scene besides its walls, obstacles and robots.
 *
 * @param laserRays  draw the attentive robot's laser rays to their hits
 * @param sonarCones draw the robots' sonar cones to their readings
 * @param winner     the current attention winner's sonar index (0..7), or −1 for none; drawn as an
 *                   arrow from the attentive robot along that sonar's direction
 * @param salience   the 8 salience values to draw as a bar strip, or null for none
 * @param trajectory poses of the attentive robot to draw as a path (may be empty)
 * @param caption    text for the top-left corner (may be empty)
 */
public record Overlay(boolean laserRays, boolean sonarCones, int winner, double[] salience, List<Pose> trajectory,
        String caption) {

    /** Sensors drawn, nothing else. */
    public static final Overlay SENSORS = new Overlay(true, true, -1, null, List.of(), "");
    /** Only the scene and robots. */
    public static final Overlay NONE = new Overlay(false, false, -1, null, List.of(), "");

    /** Copies the salience array and the trajectory. */
    public Overlay {
        salience = salience == null ? null : salience.clone();
        trajectory = List.copyOf(trajectory);
        caption = caption == null ? "" : caption;
    }

    /** @return a copy of the salience values, or null */
    @Override
    public double[] salience() {
        return salience == null ? null : salience.clone();
    }

    /** @return a copy with the winner index set */
    public Overlay withWinner(int index) {
        return new Overlay(laserRays, sonarCones, index, salience, trajectory, caption);
    }

    /** @return a copy with the salience values set */
    public Overlay withSalience(double[] values) {
        return new Overlay(laserRays, sonarCones, winner, values, trajectory, caption);
    }

    /** @return a copy with the trajectory set */
    public Overlay withTrajectory(List<Pose> poses) {
        return new Overlay(laserRays, sonarCones, winner, salience, poses, caption);
    }

    /** @return a copy with the caption set */
    public Overlay withCaption(String text) {
        return new Overlay(laserRays, sonarCones, winner, salience, trajectory, text);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Overlay v && laserRays == v.laserRays && sonarCones == v.sonarCones && winner == v.winner
                && java.util.Arrays.equals(salience, v.salience) && trajectory.equals(v.trajectory)
                && caption.equals(v.caption);
    }

    @Override
    public int hashCode() {
        return java.util.Objects.hash(laserRays, sonarCones, winner, java.util.Arrays.hashCode(salience),
                trajectory, caption);
    }

    @Override
    public String toString() {
        return "Overlay[laser=" + laserRays + ", sonar=" + sonarCones + ", winner=" + winner + ", salience="
                + java.util.Arrays.toString(salience) + ", trajectory=" + trajectory.size() + " poses]";
    }
}

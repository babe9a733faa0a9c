package io.github.conaim.experiment.validation;

import io.github.conaim.robot.Pose;
import java.util.Arrays;
import java.util.Objects;

/**
 * One cognitive cycle of the attentional modules validation (thesis §6.6): the maps the pathway
 * computed at mind-clock time {@code tMs}, this cycle's winner, and where the Braitenberg robot
 * was at that moment (ground truth of the world, not seen by the mind).
 *
 * @param tMs           mind-clock time of the cycle, ms
 * @param maps          the maps of the cycle, indexed by {@link MapKind#ordinal()}, 8 values each
 *                      (null for a map the pathway did not write)
 * @param winner        argmax of L(t), or −1 when max L(t) ≤ 0
 * @param recorded      whether a new winner was recorded (appended to the active list) this cycle
 * @param robot         the Braitenberg robot's pose, or null when the scene has none
 * @param robotBearing  its bearing from the attentive robot's heading, rad in (−π, π]; NaN without one
 * @param robotDistance its distance from the attentive robot's origin, m; NaN without one
 * @param robotIndex    the salience-map index nearest its bearing ({@link SonarBearing#nearestIndex})
 *                      when it is in the front half-plane, else −1
 */
public record ValidationSample(long tMs, double[][] maps, int winner, boolean recorded, Pose robot,
        double robotBearing, double robotDistance, int robotIndex) {

    /** The maps of one cycle. */
    public enum MapKind {
        /** F1, direction (eqs. 6.1–6.4). */
        DIRECTION,
        /** F2, distance (eq. 6.5). */
        DISTANCE,
        /** C, the combined feature map. */
        COMBINED,
        /** L(t) = C(t) ⊙ M(t−1), the salience map. */
        SALIENCE,
        /** M(t), the attentional map after the cycle (used by the next cycle's L). */
        ATTENTIONAL;

        /** @return the lower-case name used in files */
        public String label() {
            return name().toLowerCase(java.util.Locale.ROOT);
        }
    }

    /** Deep-copies the maps. */
    public ValidationSample {
        Objects.requireNonNull(maps, "maps");
        if (maps.length != MapKind.values().length) {
            throw new IllegalArgumentException("a sample holds " + MapKind.values().length + " maps, got " + maps.length);
        }
        double[][] copy = new double[maps.length][];
        for (int k = 0; k < maps.length; k++) {
            copy[k] = maps[k] == null ? null : maps[k].clone();
        }
        maps = copy;
    }

    /** @return a deep copy of the maps */
    @Override
    public double[][] maps() {
        double[][] copy = new double[maps.length][];
        for (int k = 0; k < maps.length; k++) {
            copy[k] = maps[k] == null ? null : maps[k].clone();
        }
        return copy;
    }

    /** @return a copy of one map, or null if the pathway did not write it */
    public double[] map(MapKind kind) {
        double[] m = maps[kind.ordinal()];
        return m == null ? null : m.clone();
    }

    /** @return the number of values in a map, or −1 if the pathway did not write it */
    public int mapSize(MapKind kind) {
        double[] m = maps[kind.ordinal()];
        return m == null ? -1 : m.length;
    }

    /** @return value {@code i} of a map (NaN if the map is absent) */
    public double value(MapKind kind, int i) {
        double[] m = maps[kind.ordinal()];
        return m == null ? Double.NaN : m[i];
    }

    /** @return whether the cycle had a winner */
    public boolean hasWinner() {
        return winner >= 0;
    }

    /** @return whether the Braitenberg robot was in the front half-plane */
    public boolean robotInView() {
        return robotIndex >= 0;
    }

    /** @return whether this cycle's winner is the index nearest the Braitenberg robot's bearing */
    public boolean winnerAtRobot() {
        return winner >= 0 && winner == robotIndex;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof ValidationSample s && tMs == s.tMs && winner == s.winner && recorded == s.recorded
                && Objects.equals(robot, s.robot) && Double.compare(robotBearing, s.robotBearing) == 0
                && Double.compare(robotDistance, s.robotDistance) == 0 && robotIndex == s.robotIndex
                && Arrays.deepEquals(maps, s.maps);
    }

    @Override
    public int hashCode() {
        return Objects.hash(tMs, winner, recorded, robot, robotBearing, robotDistance, robotIndex)
                * 31 + Arrays.deepHashCode(maps);
    }

    @Override
    public String toString() {
        return "t=" + tMs + " winner=" + winner + (recorded ? " (new)" : "") + " robotIndex=" + robotIndex;
    }
}

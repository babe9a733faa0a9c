package io.github.conaim.attention.pioneer;

import io.github.conaim.core.Memory;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.sensory.FeatureMapCodelet;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;

/**
 * The top-down feature map of the Pioneer pathway (beyond the thesis; see
 * {@link TopDownParameters}): {@code T[n] = goal[n]}, the goal memory's weight of direction
 * {@code n}. The goal memory holds a {@code double[]} of one finite weight per direction, written
 * by the agent or the user at any time (e.g. {@link #towards(int, int)} or
 * {@link #mostFreeSpace(double[])}); while it holds nothing, T is all zeros.
 */
public class TopDownFeatureMapCodelet extends FeatureMapCodelet {

    private final Memory goal;

    /**
     * @param goal       the goal memory
     * @param featureMap the memory that receives T
     * @param dimension  the number of directions
     */
    public TopDownFeatureMapCodelet(Memory goal, MemoryObject featureMap, int dimension) {
        super(List.of(goal), featureMap, dimension);
        this.goal = Objects.requireNonNull(goal, "goal");
        setName("TopDownFeatureMap");
    }

    /**
     * @throws IllegalStateException naming the goal memory when it holds anything but a
     *                               {@code double[]} of one finite weight per direction
     */
    @Override
    protected boolean computeFeatures(double[] out) {
        Object info = goal.getI();
        if (info == null) {
            Arrays.fill(out, 0.0);
            return true;
        }
        if (!(info instanceof double[])) {
            throw new IllegalStateException("goal memory '" + goal.getName() + "' holds a " + info.getClass().getTypeName()
                    + ", expected a double[" + out.length + "]");
        }
        double[] g = (double[]) info;
        if (g.length != out.length) {
            throw new IllegalStateException("goal memory '" + goal.getName() + "' holds " + g.length
                    + " weights, the top-down map has " + out.length + " directions");
        }
        for (int n = 0; n < g.length; n++) {
            if (!Double.isFinite(g[n])) {
                throw new IllegalStateException("goal memory '" + goal.getName() + "': weight " + n + " is " + g[n]);
            }
        }
        System.arraycopy(g, 0, out, 0, g.length);
        return true;
    }

    /**
     * @param direction the goal's direction, 0-based
     * @param count     the number of directions
     * @return a goal of weight 1 at {@code direction}, 0 elsewhere
     */
    public static double[] towards(int direction, int count) {
        if (direction < 0 || direction >= count) {
            throw new IllegalArgumentException("direction " + direction + " outside [0, " + count + ")");
        }
        double[] g = new double[count];
        g[direction] = 1.0;
        return g;
    }

    /**
     * @param ranges one range reading per direction, m
     * @return a goal of weight 1 towards the longest reading (the first on ties), 0 elsewhere
     */
    public static double[] mostFreeSpace(double[] ranges) {
        int best = 0;
        for (int n = 1; n < ranges.length; n++) {
            if (ranges[n] > ranges[best]) {
                best = n;
            }
        }
        return towards(best, ranges.length);
    }
}

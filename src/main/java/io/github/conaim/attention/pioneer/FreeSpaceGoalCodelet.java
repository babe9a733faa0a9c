package io.github.conaim.attention.pioneer;

import io.github.conaim.core.BoundCodelet;
import io.github.conaim.core.Memory;
import io.github.conaim.core.MemoryObject;
import java.util.Objects;

/**
 * Writes the top-down goal of {@link TopDownParameters.Goal#MOST_FREE_SPACE} (beyond the thesis):
 * every run, weight 1 towards the sonar with the longest reading, 0 elsewhere. A run whose sonar
 * memory holds nothing writes nothing.
 */
final class FreeSpaceGoalCodelet extends BoundCodelet {

    private final Memory sonar;
    private final MemoryObject goal;
    private final int count;

    FreeSpaceGoalCodelet(Memory sonar, MemoryObject goal, int count) {
        this.sonar = Objects.requireNonNull(sonar, "sonar");
        this.goal = Objects.requireNonNull(goal, "goal");
        this.count = count;
        setName("FreeSpaceGoal");
        addInput(sonar);
        addOutput(goal);
    }

    /** @throws IllegalStateException naming the sonar memory when it holds no {@code double[count]} */
    @Override
    public void proc() {
        Object info = sonar.getI();
        if (info == null) {
            return;
        }
        if (!(info instanceof double[]) || ((double[]) info).length != count) {
            throw new IllegalStateException("sonar memory '" + sonar.getName() + "' holds "
                    + (info instanceof double[] ? ((double[]) info).length + " readings" : "a " + info.getClass().getTypeName())
                    + ", the goal needs a double[" + count + "]");
        }
        goal.setI(TopDownFeatureMapCodelet.mostFreeSpace((double[]) info));
    }
}

package io.github.conaim.agent;

import java.util.List;
import java.util.Objects;

/**
 * What {@link Environment#step(int)} accepts ({@link Environment#actionSpace()}): an index among
 * the spec's actions, in {@link Environment#actions()}' order.
 *
 * @param index the action index, {@code 0 … names.size() − 1}
 * @param names each index's action name
 */
public record ActionSpace(Space.Discrete index, List<String> names) {

    /** @throws IllegalArgumentException if the names do not match the index's values */
    public ActionSpace {
        Objects.requireNonNull(index, "index");
        names = List.copyOf(names);
        if (index.start() != 0 || index.count() != names.size()) {
            throw new IllegalArgumentException("an action space's index runs over 0 … " + (names.size() - 1)
                    + ", got " + index);
        }
    }

    /** @return how many actions there are */
    public int size() {
        return names.size();
    }

    /** @return whether {@code action} is an index of this space */
    public boolean contains(int action) {
        return index.contains(action);
    }

    /**
     * @param random the generator, e.g. {@link Environment#random()}
     * @return an action index, each as likely (Gymnasium's {@code Discrete.sample})
     */
    public int sample(java.util.random.RandomGenerator random) {
        return index.sample(random);
    }
}

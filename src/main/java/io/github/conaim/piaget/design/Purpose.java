package io.github.conaim.piaget.design;

import java.util.List;
import java.util.Objects;

/**
 * Step 1 of Fig. 5.1, "Define the purpose of the experiment": what is analysed and evaluated (its
 * basic proposition) and the corresponding activities of the sensorimotor catalog, which also give
 * its classification (ability and substage).
 *
 * @param proposition what the experiment analyses, in a sentence or two
 * @param activities  the catalog rows it corresponds to, at least one
 */
public record Purpose(String proposition, List<CatalogLink> activities) {

    /** Checks that there is a proposition and at least one activity. */
    public Purpose {
        Objects.requireNonNull(proposition, "proposition");
        activities = List.copyOf(activities);
        if (proposition.isBlank()) {
            throw new IllegalArgumentException("a purpose needs a proposition");
        }
        if (activities.isEmpty()) {
            throw new IllegalArgumentException("a purpose needs at least one catalog activity");
        }
    }
}

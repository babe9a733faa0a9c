package io.github.conaim.piaget.design;

import io.github.conaim.piaget.CatalogEntry;
import java.util.List;

/**
 * The result of {@link ExperimentDesign#check}: the catalog rows the purpose resolved to, every
 * problem found (each prefixed with its step), the deployment's comparison with the course, and
 * the declared modules that no codelet or memory of the course belongs to (allowed: e.g. the
 * procedural memory lives inside the Learner Codelet's Q table).
 *
 * @param designId           the design
 * @param activities         the resolved catalog rows
 * @param problems           every problem, empty when the design is consistent
 * @param deployment         the deployed mind against the course
 * @param modulesWithoutNode declared modules with no node of their own
 */
public record DesignCheck(String designId, List<CatalogEntry> activities, List<String> problems,
        CourseComparison deployment, List<ConaimModule> modulesWithoutNode) {

    /** Copies the lists. */
    public DesignCheck {
        activities = List.copyOf(activities);
        problems = List.copyOf(problems);
        modulesWithoutNode = List.copyOf(modulesWithoutNode);
    }

    /** @return whether no problem was found */
    public boolean ok() {
        return problems.isEmpty();
    }
}

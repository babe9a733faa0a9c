package io.github.conaim.piaget.design;

import io.github.conaim.core.Mind;

/**
 * Step 5 of Fig. 5.1, "Deploy to CST": builds the codelets and memories of an experiment as a
 * {@link Mind}. Each call builds a fresh mind. The design checks the mind it builds against its
 * temporal course with {@link MindGraph} and {@link CourseComparison}.
 *
 * <p>The designs in {@link ThesisDesigns} start with a {@link DeclaredDeployment} (the declared
 * structure only); the experiment package replaces it with the real wiring through a
 * {@link DeploymentProvider} or {@link DesignRegistry#withDeployment}.
 */
@FunctionalInterface
public interface Deployment {

    /** @return a new mind with the experiment's codelets and memories, not yet stepped */
    Mind build();

    /** @return what this deployment is, for the design's text (default: the class name) */
    default String description() {
        return getClass().getName();
    }
}

package io.github.conaim.piaget.design;

import java.util.Map;

/**
 * A service that supplies real deployments for declared designs, found with
 * {@link java.util.ServiceLoader}: list the implementing class in
 * {@code META-INF/services/io.github.conaim.piaget.design.DeploymentProvider}, and
 * {@link DesignRegistry#standard()} uses its deployments instead of the declared structures.
 * This is how the experiment package plugs its wiring in without this package depending on it.
 */
public interface DeploymentProvider {

    /** @return deployments by design id (e.g. "EXP02"); ids must name known designs */
    Map<String, Deployment> deployments();
}

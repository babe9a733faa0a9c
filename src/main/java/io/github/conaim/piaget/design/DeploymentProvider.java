package io.github.conaim.piaget.design;

import java.util.Map;

/**
 * Supplies real deployments for declared designs: {@link DesignRegistry#withProviders(java.util.List)}
 * uses its deployments instead of the declared structures. This is how a package above this one
 * (the experiments' {@code ThesisDeployments}) plugs its wiring in without this package depending on it.
 */
public interface DeploymentProvider {

    /** @return deployments by design id (e.g. "EXP02"); ids must name known designs */
    Map<String, Deployment> deployments();
}

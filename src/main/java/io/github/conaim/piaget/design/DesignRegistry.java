package io.github.conaim.piaget.design;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;

/**
 * The experiment designs by id, and which deployment each uses. Immutable: {@link #withDeployment}
 * and {@link #withDesign} return new registries.
 *
 * <p>{@link #declared()} holds {@link ThesisDesigns#all()} and then {@link PiagetDesigns#all()}
 * with their declared structures. {@link #withProviders} puts in the deployments of
 * {@link DeploymentProvider}s, in the order given; two providers giving the same design a
 * deployment is an error. The thesis's real minds are put in by
 * {@code io.github.conaim.experiment.thesis.ThesisDeployments.registry()}.
 * Ids are looked up ignoring case ("exp02" finds EXP02).
 */
public final class DesignRegistry {

    private static final org.slf4j.Logger LOG = org.slf4j.LoggerFactory.getLogger(DesignRegistry.class);

    private final Map<String, ExperimentDesign> designs;

    private DesignRegistry(Map<String, ExperimentDesign> designs) {
        this.designs = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(designs));
    }

    /** @return the thesis's designs with their declared structures */
    public static DesignRegistry declared() {
        Map<String, ExperimentDesign> m = new LinkedHashMap<>();
        ThesisDesigns.all().forEach(d -> m.put(d.id(), d));
        PiagetDesigns.all().forEach(d -> m.put(d.id(), d));
        return new DesignRegistry(m);
    }

    /**
     * @param providers deployment providers, applied in order
     * @return a copy using their deployments
     * @throws DesignException if a provider names an unknown design, or two provide the same one
     */
    public DesignRegistry withProviders(List<DeploymentProvider> providers) {
        DesignRegistry r = this;
        Map<String, String> by = new LinkedHashMap<>();
        for (DeploymentProvider p : providers) {
            for (Map.Entry<String, Deployment> e : p.deployments().entrySet()) {
                String id = r.get(e.getKey()).id();
                String previous = by.put(id, p.getClass().getName());
                if (previous != null) {
                    throw new DesignException("design " + id + " has deployments from two providers, " + previous
                            + " and " + p.getClass().getName());
                }
                r = r.withDeployment(id, e.getValue());
                LOG.debug("design {} deploys with {} from {}", id, e.getValue().description(), p.getClass().getName());
            }
        }
        return r;
    }

    /**
     * @param id         a known design's id
     * @param deployment its new deployment
     * @return a copy where that design deploys with {@code deployment}
     * @throws DesignException if the id is unknown
     */
    public DesignRegistry withDeployment(String id, Deployment deployment) {
        ExperimentDesign d = get(id);
        Map<String, ExperimentDesign> m = new LinkedHashMap<>(designs);
        m.put(d.id(), d.withDeployment(deployment));
        return new DesignRegistry(m);
    }

    /**
     * @param design a design
     * @return a copy that also holds it, replacing a design of the same id
     */
    public DesignRegistry withDesign(ExperimentDesign design) {
        Objects.requireNonNull(design, "design");
        Map<String, ExperimentDesign> m = new LinkedHashMap<>(designs);
        find(design.id()).ifPresent(old -> m.remove(old.id()));
        m.put(design.id(), design);
        return new DesignRegistry(m);
    }

    /** @return the designs, in registration order */
    public List<ExperimentDesign> designs() {
        return List.copyOf(designs.values());
    }

    /** @return the ids, in registration order */
    public List<String> ids() {
        return List.copyOf(designs.keySet());
    }

    /** @return the design with that id, ignoring case */
    public Optional<ExperimentDesign> find(String id) {
        if (id == null) {
            return Optional.empty();
        }
        ExperimentDesign exact = designs.get(id);
        if (exact != null) {
            return Optional.of(exact);
        }
        String k = id.trim().toUpperCase(Locale.ROOT);
        return designs.values().stream().filter(d -> d.id().toUpperCase(Locale.ROOT).equals(k)).findFirst();
    }

    /**
     * @param id a design id
     * @return the design
     * @throws DesignException naming the known ids if there is none
     */
    public ExperimentDesign get(String id) {
        return find(id).orElseThrow(() -> new DesignException("unknown design '" + id + "'; known designs: "
                + String.join(", ", ids())));
    }
}

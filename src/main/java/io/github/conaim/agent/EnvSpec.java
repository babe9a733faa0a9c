package io.github.conaim.agent;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Objects;

/**
 * What an {@link Environment} was made as, Gymnasium's {@code EnvSpec}: the id it is made by, the
 * parameter profile, the action limit of an episode and free-form metadata. The registry
 * ({@code experiment.gym.Environments}) makes environments by id and fills it; an environment
 * built directly ({@link LearningAgent.Builder#buildEnvironment(int)}) has id {@value #CUSTOM}.
 *
 * @param id              the id, e.g. {@code EXP02-focus}
 * @param profile         the parameter profile's name, e.g. {@code ATTENTIVE}, or {@value #CUSTOM}
 * @param maxEpisodeSteps the action limit: the step that reaches it is truncated
 * @param metadata        what else describes it (the experiment, mode, scene, …), in insertion
 *                        order; values are strings, numbers, booleans or lists of them
 */
public record EnvSpec(String id, String profile, int maxEpisodeSteps, Map<String, Object> metadata) {

    /** The id and profile of an environment not made by the registry. */
    public static final String CUSTOM = "custom";

    /** @throws IllegalArgumentException on a blank id or profile or a limit below 1 */
    public EnvSpec {
        if (id == null || id.isBlank()) {
            throw new IllegalArgumentException("an environment spec needs an id");
        }
        if (profile == null || profile.isBlank()) {
            throw new IllegalArgumentException("an environment spec needs a profile");
        }
        if (maxEpisodeSteps < 1) {
            throw new IllegalArgumentException("maxEpisodeSteps must be positive, got " + maxEpisodeSteps);
        }
        Map<String, Object> copy = new LinkedHashMap<>();
        metadata.forEach((k, v) -> copy.put(Objects.requireNonNull(k, "metadata key"),
                Objects.requireNonNull(v, "metadata value of " + k)));
        metadata = Collections.unmodifiableMap(copy);
    }

    /**
     * @param maxEpisodeSteps the action limit
     * @return the spec of an environment built directly: id and profile {@value #CUSTOM}, no metadata
     */
    public static EnvSpec custom(int maxEpisodeSteps) {
        return new EnvSpec(CUSTOM, CUSTOM, maxEpisodeSteps, Map.of());
    }
}

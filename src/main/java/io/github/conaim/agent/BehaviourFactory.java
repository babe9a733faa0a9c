package io.github.conaim.agent;

import io.github.conaim.behavior.BehaviorCodelet;
import io.github.conaim.learning.EpisodeListener;

/**
 * Makes the behaviour codelet of an action that is not one of the thesis's six (or replaces
 * a built-in one). The builder binds the codelet's action input and wheels output; the
 * factory binds whatever else the behaviour reads (with {@code addInput}, from
 * {@link Senses}). If the codelet is an {@link EpisodeListener} it is told of each episode.
 */
@FunctionalInterface
public interface BehaviourFactory {
    /**
     * @param spec   the agent's spec
     * @param senses the memories the agent's senses fill
     * @return a new behaviour codelet whose {@link BehaviorCodelet#getAction()} is the action
     */
    BehaviorCodelet create(AgentSpec spec, Senses senses);
}

/**
 * The cognitive cycle of a learning agent in one place. Start with {@link io.github.conaim.agent.AgentSpec}
 * (what an agent is: senses, state, actions, wheels, rotation, rewards, learner, cycle period, as an
 * immutable value), then {@link io.github.conaim.agent.LearningAgent} (the mind of thesis Fig. 7.2 wired
 * from a spec, read top to bottom) and {@link io.github.conaim.agent.Episode} (the one protocol that runs a
 * mind and a body through an episode, handling collisions, the action limit and the learner's final cycle).
 */
package io.github.conaim.agent;

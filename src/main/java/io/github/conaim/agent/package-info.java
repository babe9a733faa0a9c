/**
 * The cognitive cycle in one place. Start with {@link io.github.conaim.agent.AgentSpec} (what an
 * agent is: senses ({@link io.github.conaim.agent.Sense}), state, actions, wheels, rotation,
 * rewards, learner, cycle period, as an immutable value), then {@link io.github.conaim.agent.LearningAgent} and its
 * {@link io.github.conaim.agent.LearningAgent.Builder} (the mind of thesis Fig. 7.2 wired from a
 * spec; the Piagetian agents, the validation robot's
 * {@link io.github.conaim.agent.LookingAgent} and the Gym-style
 * {@link io.github.conaim.agent.Environment} are configurations of the same builder;
 * {@link io.github.conaim.agent.VectorEnvironment} steps several environments on a thread pool) and
 * {@link io.github.conaim.agent.Episode} (the one protocol that runs a mind and a body through an
 * episode, handling collisions, the action limit and the learner's final cycle).
 */
package io.github.conaim.agent;

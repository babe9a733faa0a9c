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
 * episode, handling collisions, the action limit and the learner's final cycle). Both, and the
 * environment, step through {@link io.github.conaim.agent.CycleDriver}, the one place a cycle's
 * order and the end rule are written. The environment's Gymnasium-style parts: the
 * {@link io.github.conaim.agent.Env} interface, dictionary observations and their spaces
 * ({@link io.github.conaim.agent.ObservationSpace}, {@link io.github.conaim.agent.Space}), the
 * wrappers ({@link io.github.conaim.agent.EnvWrapper} and its kinds,
 * {@link io.github.conaim.agent.TimeLimit}, {@link io.github.conaim.agent.RecordEpisodeStatistics},
 * {@link io.github.conaim.agent.NoveltyBonus}) and {@link io.github.conaim.agent.EnvSpec};
 * {@code experiment.gym.Environments} makes environments by id.
 */
package io.github.conaim.agent;

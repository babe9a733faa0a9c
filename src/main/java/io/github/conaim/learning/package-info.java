/**
 * Learning over the attentional space (thesis Chapter 7, SPEC §6): {@link io.github.conaim.learning.QLearning}
 * over primitive arrays with a checkpointable {@link io.github.conaim.learning.SplitMix64},
 * the ε schedule, the state discretiser of eq. 7.1, the actions and their rewards (eq. 7.2, 7.3),
 * and the {@link io.github.conaim.learning.LearnerCodelet} that closes the loop in a mind.
 * The codelet runs either {@link io.github.conaim.learning.LearnerSemantics}: STANDARD
 * ({@code QLearning}) or CST ({@link io.github.conaim.learning.CstQLearning}, the behaviour of CST
 * 1.6's own Q-learner, with the open points in {@link io.github.conaim.learning.CstOptions}), both
 * {@link io.github.conaim.learning.TabularLearner}s.
 */
package io.github.conaim.learning;

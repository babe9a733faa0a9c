/**
 * Environments made by name, Gymnasium's {@code gymnasium.make}: {@link
 * io.github.conaim.experiment.gym.Environments} makes an {@link io.github.conaim.agent.Environment}
 * (or a {@link io.github.conaim.agent.VectorEnvironment} of them) for a configuration id such as
 * {@code EXP02-focus}, over the thesis's configurations, the encoders beyond the thesis each
 * experiment can run, and the experiments of an {@link io.github.conaim.experiment.Experiments}
 * catalogue of one's own. It sits above {@code agent} (the environments) and {@code experiment}
 * (the configurations, profiles and scenes), which is why it is not in {@code agent}.
 */
package io.github.conaim.experiment.gym;

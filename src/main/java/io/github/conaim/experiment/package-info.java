/**
 * The thesis's experiments (SPEC §6–§7): what every part of a run shares. The learning
 * experiments as values ({@link io.github.conaim.experiment.Experiment}: the thesis's six, with 14
 * {@link io.github.conaim.experiment.Configuration}s, and one's own, by name in an
 * {@link io.github.conaim.experiment.Experiments} catalogue or from a JSON definition,
 * {@link io.github.conaim.experiment.ExperimentJson}), their parameters
 * ({@link io.github.conaim.experiment.ExperimentConfig}: a run's
 * {@link io.github.conaim.experiment.Protocol} and an agent's parameter records, written flat as
 * the fields of {@code config.json}, {@link io.github.conaim.experiment.ConfigField}), the parameter profiles
 * ({@link io.github.conaim.experiment.Profile}) and the seed derivation
 * ({@link io.github.conaim.experiment.Seeds}).
 *
 * <p>The subpackages, each using only those before it (and this one):
 * <ul>
 *   <li>{@link io.github.conaim.experiment.stats}: statistics over arrays (no other dependency);</li>
 *   <li>{@link io.github.conaim.experiment.run}: one run of one configuration and seed
 *       ({@link io.github.conaim.experiment.run.ExperimentRun}, with checkpoints and resume) and its
 *       per-episode metrics;</li>
 *   <li>{@link io.github.conaim.experiment.validation}: the §6.6 attention validation;</li>
 *   <li>{@link io.github.conaim.experiment.thesis}: the thesis's reference figures, what its table
 *       counts, and the real minds of its designs;</li>
 *   <li>{@link io.github.conaim.experiment.results}: finished runs, stored and read back;</li>
 *   <li>{@link io.github.conaim.experiment.study}: many runs: the reproduction, sweeps over designs
 *       of settings, the learning studies' analyses, the profile comparison, the state probe;</li>
 *   <li>{@link io.github.conaim.experiment.piaget}: the Piagetian TOUCH / SOUND / TRACK runs.</li>
 * </ul>
 *
 * <p>Start with {@link io.github.conaim.experiment.run.ExperimentRun}: it trains and tests the
 * {@link io.github.conaim.agent.LearningAgent} of a configuration, episode by episode through
 * {@link io.github.conaim.agent.Episode} (the mind steps, then the body). Reports and plots are
 * drawn by the application ({@code io.github.conaim.app.report}).
 */
package io.github.conaim.experiment;

/**
 * The thesis's experiments, runnable and stored (SPEC §6–§7): the six learning experiments
 * ({@link io.github.conaim.experiment.ExperimentId}, 14 {@link io.github.conaim.experiment.Configuration}s)
 * with their parameters ({@link io.github.conaim.experiment.ExperimentConfig}), one run of one
 * configuration and seed ({@link io.github.conaim.experiment.ExperimentRun}, with checkpoints and
 * resume), sweeps in parallel ({@link io.github.conaim.experiment.Reproduction},
 * {@link io.github.conaim.experiment.Job}), the stored results
 * ({@link io.github.conaim.experiment.ResultsStore}, {@link io.github.conaim.experiment.RunResult}),
 * the §6.6 attention validation ({@link io.github.conaim.experiment.ValidationExperiment}) and the
 * thesis's reference figures.
 *
 * <p>Start with {@link io.github.conaim.experiment.ExperimentRun}: it trains and tests the
 * {@link io.github.conaim.agent.LearningAgent} of a configuration, episode by episode through
 * {@link io.github.conaim.agent.Episode} (the mind steps, then the body). Reports and plots are
 * drawn by the application ({@code io.github.conaim.app.report}).
 */
package io.github.conaim.experiment;

/**
 * One learning run of one configuration with one seed (SPEC §6):
 * {@link io.github.conaim.experiment.run.ExperimentRun} trains and tests the agent of a
 * configuration, writing training {@link io.github.conaim.experiment.run.Checkpoint}s it can resume
 * from; per episode an {@link io.github.conaim.experiment.run.EpisodeTracker} gathers the
 * {@link io.github.conaim.experiment.run.EpisodeMetrics} ({@link io.github.conaim.experiment.run.MetricsCsv}
 * writes and reads them), a test run records its {@link io.github.conaim.experiment.run.TimedPose}
 * trajectory and {@link io.github.conaim.experiment.run.AttentionSample}s. A run's
 * {@link io.github.conaim.experiment.run.ExperimentRun.Output} is what
 * {@code experiment.results} stores. {@link io.github.conaim.experiment.run.GreedyDrive} drives a
 * checkpoint's table greedily, cycle by cycle, for a viewer.
 *
 * <p>Uses {@code experiment} (configurations, parameters, seeds) and the library below it.
 */
package io.github.conaim.experiment.run;

/**
 * Finished runs, stored one folder each and read back (the layout is in docs/results.md):
 * {@link io.github.conaim.experiment.results.RunResult} is what a run leaves behind,
 * {@link io.github.conaim.experiment.results.ResultsStore} writes and reads its folder
 * ({@code config.json}, {@code summary.json} with its {@link io.github.conaim.experiment.results.PhaseStats}
 * and thesis measure, the metrics and trajectories), {@link io.github.conaim.experiment.results.ResultsScan}
 * finds the complete ({@link io.github.conaim.experiment.results.StoredRun}) and unfinished
 * ({@link io.github.conaim.experiment.results.IncompleteRun}) runs under a folder,
 * {@link io.github.conaim.experiment.results.StoredIdentity} tells which job made a stored run and
 * {@link io.github.conaim.experiment.results.ResultsLock} keeps two processes from writing one folder.
 *
 * <p>Uses {@code experiment}, {@code experiment.run} (what a run outputs) and
 * {@code experiment.thesis} (the thesis measure a summary reports).
 */
package io.github.conaim.experiment.results;

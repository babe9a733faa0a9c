/**
 * The results layer of the learning experiments (SPEC §6–§7): how a finished run is stored
 * ({@link io.github.conaim.experiment.ResultsStore}, one folder per configuration and seed),
 * the plots drawn from stored runs ({@link io.github.conaim.app.report.Plots}, with the
 * {@link io.github.conaim.app.report.TrajectoryRenderer} hook for the world's renderer), and
 * the reproduction report that compares them with the thesis
 * ({@link io.github.conaim.app.report.ReproductionReport}). Uses the optional XChart
 * dependency; nothing outside {@code cli} depends on this package.
 */
package io.github.conaim.app.report;

import io.github.conaim.experiment.*;

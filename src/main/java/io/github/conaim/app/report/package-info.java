/**
 * Reports and plots drawn from stored runs (application code, using the optional XChart
 * dependency): the reproduction report that compares the learning runs with the thesis
 * ({@link io.github.conaim.app.report.ReproductionReport}, start here; its text in
 * {@link io.github.conaim.app.report.ReportMarkdown}, its tables in
 * {@link io.github.conaim.app.report.ThesisTable}), the plots ({@link io.github.conaim.app.report.Plots},
 * with the {@link io.github.conaim.app.report.TrajectoryRenderer} hook for the trajectories; every
 * figure is written as PNG and SVG by {@link io.github.conaim.app.report.Figures}),
 * the §6.6 validation report ({@link io.github.conaim.app.report.ValidationReport}) and the
 * Piagetian report ({@link io.github.conaim.app.report.PiagetReport}). The runs themselves are read
 * with {@code io.github.conaim.experiment.results.ResultsStore}.
 *
 * <p>XChart is an optional dependency of the library: a build that uses these classes adds
 * {@code org.knowm.xchart:xchart}. Without it, every entry point that draws throws
 * {@link io.github.conaim.app.report.Plotting.UnavailableException} (an
 * {@code IllegalStateException}) with {@link io.github.conaim.app.report.Plotting#MISSING}, before
 * it writes anything; the command line prints that line and exits 2.
 */
package io.github.conaim.app.report;

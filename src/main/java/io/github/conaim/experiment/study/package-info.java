/**
 * Many runs and what they tell: the reproduction of EXP01–EXP06 over seeds in parallel
 * ({@link io.github.conaim.experiment.study.Reproduction}, one {@link io.github.conaim.experiment.study.Job}
 * per configuration and seed), sweeps over designs of settings
 * ({@link io.github.conaim.experiment.study.Sweep}, {@link io.github.conaim.experiment.study.SweepDesign},
 * {@link io.github.conaim.experiment.study.DesignSize}), the learning studies' analyses
 * ({@link io.github.conaim.experiment.study.StudyAnalysis},
 * {@link io.github.conaim.experiment.study.ConfirmatoryAnalysis}, with the analytic task check
 * {@link io.github.conaim.experiment.study.TaskValue}), the profiles scored against the thesis's
 * table ({@link io.github.conaim.experiment.study.ProfileComparison}) and how much a state tells
 * about a collision ({@link io.github.conaim.experiment.study.StateProbe},
 * {@link io.github.conaim.experiment.study.StateInformation}).
 *
 * <p>The top of the experiment layer: uses {@code experiment}, {@code experiment.run},
 * {@code experiment.results}, {@code experiment.thesis} and {@code experiment.stats}.
 */
package io.github.conaim.experiment.study;

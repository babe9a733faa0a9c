/**
 * The thesis as a reference: its test-phase figures ({@link io.github.conaim.experiment.thesis.ThesisReference}),
 * what its results table counts for a configuration and the measured counterpart
 * ({@link io.github.conaim.experiment.thesis.ThesisMeasure}, over any
 * {@link io.github.conaim.experiment.thesis.ThesisMeasure.TestCounts}), and the real minds of its
 * designs for the methodology's step 5 ({@link io.github.conaim.experiment.thesis.ThesisDeployments}).
 *
 * <p>Uses {@code experiment} and {@code experiment.validation} (the validation design's mind), not
 * the stored results, which use it.
 */
package io.github.conaim.experiment.thesis;

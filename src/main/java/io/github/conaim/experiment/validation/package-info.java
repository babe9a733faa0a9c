/**
 * The attentional modules validation of thesis §6.6 (SPEC §7):
 * {@link io.github.conaim.experiment.validation.ValidationExperiment} runs the still, attentive
 * Pioneer ({@link io.github.conaim.experiment.validation.ValidationAgent}) among walls, objects and a
 * Braitenberg robot, one {@link io.github.conaim.experiment.validation.ValidationSample} per cycle;
 * {@link io.github.conaim.experiment.validation.ValidationMetrics} measures a run from its trace and
 * {@link io.github.conaim.experiment.validation.SonarBearing} tells where the Braitenberg robot lies
 * as the sonars see it.
 *
 * <p>Uses {@code experiment.run} (the attention samples it shares with the learning runs' traces).
 */
package io.github.conaim.experiment.validation;

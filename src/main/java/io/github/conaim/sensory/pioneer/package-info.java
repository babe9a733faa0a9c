/**
 * The Pioneer's feature maps (thesis §6.4–§6.5, SPEC §4): direction F1
 * ({@link io.github.conaim.sensory.pioneer.DirectionFeatureMapCodelet}, scored by a
 * {@link io.github.conaim.sensory.pioneer.DirectionScore}) and distance F2
 * ({@link io.github.conaim.sensory.pioneer.DistanceFeatureMapCodelet}), as plain functions in
 * {@link io.github.conaim.sensory.pioneer.PioneerFeatures} with their parameters in
 * {@link io.github.conaim.sensory.pioneer.PioneerFeatureParameters}; and the touch and hearing maps
 * of the Piagetian experiments. Start with {@link io.github.conaim.sensory.pioneer.PioneerFeatures}.
 */
package io.github.conaim.sensory.pioneer;

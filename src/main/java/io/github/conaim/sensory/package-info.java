/**
 * CONAIM's sensory side (thesis §6.1, Fig. 6.2), independent of any robot: sensory memory
 * ({@link io.github.conaim.sensory.SensorBufferCodelet} filling a
 * {@link io.github.conaim.sensory.SensorBuffer} of {@link io.github.conaim.sensory.Snapshot}s),
 * feature map extractors ({@link io.github.conaim.sensory.FeatureMapCodelet}) and the combined
 * feature map ({@link io.github.conaim.sensory.CombinedFeatureMapCodelet},
 * {@link io.github.conaim.sensory.WeightedCombinedFeatureMapCodelet}). Every map is a
 * {@link io.github.conaim.sensory.TimedMap}: immutable values plus the mind-clock time that
 * computed them.
 *
 * <p>Start with {@link io.github.conaim.sensory.FeatureMapCodelet} to add a feature; the Pioneer's
 * own feature maps are in {@code io.github.conaim.sensory.pioneer}.
 */
package io.github.conaim.sensory;

/**
 * The Pioneer's bottom-up attentional pathway wired in one call (thesis Fig. 6.7, SPEC §4–§5):
 * sensing, sensor buffers, the direction (F1) and distance (F2) feature maps, the weighted
 * combined map, the salience map and the decision maker, each in its declared cycle phase.
 *
 * <p>Start with {@link io.github.conaim.attention.pioneer.AttentionPathway}: {@code install(mind,
 * body, AttentionParameters.DEFAULTS)}, then each cycle {@code mind.step()} followed by
 * {@code body.step()}, and read {@code winner()}, {@code salience()} and the other maps.
 * {@link io.github.conaim.attention.pioneer.AttentionParameters} holds every parameter with the
 * SPEC's defaults; {@link io.github.conaim.attention.pioneer.TouchHearingAttention} adds the touch
 * and hearing feature maps of the Piagetian experiments (off by default).
 *
 * <p>Beyond the thesis: {@link io.github.conaim.attention.pioneer.TopDownParameters} (off by
 * default) gives the pathway a top-down feature map, a goal memory weighting the 8 directions
 * ({@link io.github.conaim.attention.pioneer.TopDownFeatureMapCodelet}), joining the combined map
 * with its own weight; the winners it causes are {@code ENDOGENOUS}.
 */
package io.github.conaim.attention.pioneer;

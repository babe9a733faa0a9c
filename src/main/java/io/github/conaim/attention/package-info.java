/**
 * CONAIM's bottom-up attention, independent of any robot (thesis §3.2.1, §6.1; SPEC §5): the
 * salience map {@code L = C ⊙ M} ({@link io.github.conaim.attention.SalienceMapCodelet}), the
 * winner-takes-all decision maker that keeps the active winners and computes the attentional map
 * {@code M} ({@link io.github.conaim.attention.DecisionMakingCodelet},
 * {@link io.github.conaim.attention.AttentionalMap}, {@link io.github.conaim.attention.Winner}),
 * and pluggable inhibition of return ({@link io.github.conaim.attention.InhibitionOfReturn}: the
 * SPEC's {@link io.github.conaim.attention.ExponentialInhibitionOfReturn} with
 * {@link io.github.conaim.attention.IorParameters}, or the
 * {@link io.github.conaim.attention.NoInhibitionOfReturn} control).
 *
 * <p>Start with {@link io.github.conaim.attention.DecisionMakingCodelet}; to use the whole pathway
 * on the Pioneer in one call, see {@link io.github.conaim.attention.pioneer.AttentionPathway}.
 */
package io.github.conaim.attention;

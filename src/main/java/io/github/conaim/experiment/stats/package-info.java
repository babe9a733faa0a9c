/**
 * The statistics the studies and reports use, as pure functions over arrays:
 * {@link io.github.conaim.experiment.stats.Statistics} (means with Student-t intervals, Welch
 * intervals of a difference, Mann–Whitney U, medians, a seeded bootstrap of a ratio of means) and
 * {@link io.github.conaim.experiment.stats.WindowStatistics} (mean ± std per window of episodes,
 * as the thesis plots them). Depends on no other package of the library.
 */
package io.github.conaim.experiment.stats;

package io.github.conaim.attention;

import java.util.Objects;

/**
 * SPEC §5's attentional course. With Δ = now − firing time and the kernel
 * {@code k(x) = e^(−x/τM) − e^(−x/τS)} for x > 0 (0 otherwise):
 * <ul>
 *   <li>Δ &lt; pre: no contribution;</li>
 *   <li>pre ≤ Δ ≤ pre + exc: excitation, {@code δ = +k(Δ − pre)};</li>
 *   <li>pre + exc &lt; Δ ≤ pre + exc + inh: inhibition of return, {@code δ = −k(Δ − pre − exc)};</li>
 *   <li>Δ &gt; pre + exc + inh: over.</li>
 * </ul>
 * δ spreads to index i as {@code δ · exp(−(i − ξ)² / (2σ²))}, so the winner's own index gets δ.
 * With the defaults k peaks at x = ln(τM/τS)·τM·τS/(τM − τS) ≈ 255.8 ms, at ≈ 0.697.
 *
 * <p>Immutable and thread-safe.
 */
public final class ExponentialInhibitionOfReturn implements InhibitionOfReturn {

    private final IorParameters p;
    private final double twoSigmaSquared;
    private final double[] spreadTable; // spread(d) for the distances of usual map sizes
    private static final int SPREAD_TABLE_SIZE = 64;

    /** The SPEC §5 defaults. */
    public ExponentialInhibitionOfReturn() {
        this(IorParameters.DEFAULTS);
    }

    /** @param parameters the course's parameters */
    public ExponentialInhibitionOfReturn(IorParameters parameters) {
        this.p = Objects.requireNonNull(parameters, "parameters");
        this.twoSigmaSquared = 2.0 * p.sigma() * p.sigma();
        this.spreadTable = new double[SPREAD_TABLE_SIZE];
        for (int d = 0; d < SPREAD_TABLE_SIZE; d++) {
            spreadTable[d] = Math.exp(-((double) d * d) / twoSigmaSquared);
        }
    }

    /**
     * @param x time since the start of the excitation or of the inhibition, ms
     * @return {@code e^(−x/τM) − e^(−x/τS)} for x > 0, else 0
     */
    public double kernel(double x) {
        return x > 0 ? Math.exp(-x / p.tauMMs()) - Math.exp(-x / p.tauSMs()) : 0.0;
    }

    /**
     * @param elapsedMs Δ, time since the firing, ms
     * @return δ, the signed contribution at the winner's own index (0 before pre and after the end)
     */
    public double amplitude(long elapsedMs) {
        long pre = p.preMs();
        long excEnd = pre + p.excitationMs();
        if (elapsedMs < pre || elapsedMs > p.courseMs()) {
            return 0.0;
        }
        if (elapsedMs <= excEnd) {
            return kernel(elapsedMs - pre);
        }
        return -kernel(elapsedMs - excEnd);
    }

    /**
     * @param distance |i − ξ|, in indices
     * @return the Gaussian spread weight {@code exp(−distance² / (2σ²))}
     */
    public double spread(int distance) {
        int d = Math.abs(distance);
        return d < SPREAD_TABLE_SIZE ? spreadTable[d] : Math.exp(-((double) d * d) / twoSigmaSquared);
    }

    @Override
    public boolean isOver(Winner winner, long now) {
        return now - winner.firingTime() > p.courseMs();
    }

    @Override
    public void contribute(Winner winner, long now, double[] map) {
        double delta = amplitude(now - winner.firingTime());
        if (delta == 0.0) {
            return;
        }
        int j = winner.index();
        for (int i = 0; i < map.length; i++) {
            map[i] += i == j ? delta : delta * spread(i - j);
        }
    }

    /** @return the parameters */
    public IorParameters getParameters() {
        return p;
    }
}

package io.github.conaim.attention;

/**
 * The parameters of the default attentional course, {@link ExponentialInhibitionOfReturn}
 * (SPEC §5 [resolution]; the thesis gives no numbers). The durations are the group's code's;
 * τS 100 ms and τM 1000 ms are in neither public code, which has 1 ms and 20 ms, and σ 0.5 is the
 * 2018 code's (500 in the 2021 jar): docs/resolutions.md, "What the thesis's code did". Times are
 * mind-clock milliseconds, σ is in map indices.
 *
 * @param preMs        delay after firing before the excitation begins
 * @param excitationMs length of the excitation
 * @param inhibitionMs length of the inhibition of return; the course ends after it
 * @param tauSMs       τS, the fast time constant of the kernel
 * @param tauMMs       τM, the slow time constant of the kernel
 * @param sigma        σ of the Gaussian spread to neighbouring indices
 */
public record IorParameters(long preMs, long excitationMs, long inhibitionMs, double tauSMs, double tauMMs,
        double sigma) {

    /** SPEC §5 default. */
    public static final long DEFAULT_PRE_MS = 2000;
    /** SPEC §5 default. */
    public static final long DEFAULT_EXCITATION_MS = 2000;
    /** SPEC §5 default. */
    public static final long DEFAULT_INHIBITION_MS = 4000;
    /** SPEC §5 default. */
    public static final double DEFAULT_TAU_S_MS = 100.0;
    /** SPEC §5 default. */
    public static final double DEFAULT_TAU_M_MS = 1000.0;
    /** SPEC §5 default. */
    public static final double DEFAULT_SIGMA = 0.5;

    /** Every parameter at its SPEC §5 default. */
    public static final IorParameters DEFAULTS = new IorParameters(DEFAULT_PRE_MS, DEFAULT_EXCITATION_MS,
            DEFAULT_INHIBITION_MS, DEFAULT_TAU_S_MS, DEFAULT_TAU_M_MS, DEFAULT_SIGMA);

    /** @throws IllegalArgumentException naming the parameter that is out of range */
    public IorParameters {
        if (preMs < 0 || excitationMs < 0 || inhibitionMs < 0) {
            throw new IllegalArgumentException("pre, excitation and inhibition must be non-negative, got "
                    + preMs + ", " + excitationMs + ", " + inhibitionMs + " ms");
        }
        if (!(tauSMs > 0) || !(tauMMs > 0) || !Double.isFinite(tauSMs) || !Double.isFinite(tauMMs)) {
            throw new IllegalArgumentException("tauS and tauM must be positive and finite, got " + tauSMs + ", " + tauMMs);
        }
        if (!(sigma > 0) || !Double.isFinite(sigma)) {
            throw new IllegalArgumentException("sigma must be positive and finite, got " + sigma);
        }
    }

    /** @return pre + excitation + inhibition: a winner older than this leaves the active list */
    public long courseMs() {
        return preMs + excitationMs + inhibitionMs;
    }
}

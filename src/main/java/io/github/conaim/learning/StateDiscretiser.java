package io.github.conaim.learning;

import java.util.Objects;
import java.util.Set;

/**
 * The state of eq. 7.1 and Fig. 7.5 (SPEC §6): a vector of values becomes one integer.
 *
 * <ol>
 *   <li>Each value becomes n_i in [0, 1]: for {@link StateMode#SALIENCE} by min–max normalisation
 *       over the map, {@code n_i = (s_i − min S)/(max S − min S)}, all 0 when max = min; for
 *       {@link StateMode#SONAR} the normalised reading itself (clamped to [0, 1]).</li>
 *   <li>Each n_i becomes a level {@code N_i = min(τ − 1, ⌊n_i/λ⌋)}: with τ = 5, λ = 0.2 the levels
 *       are [0, 0.2), [0.2, 0.4), [0.4, 0.6), [0.6, 0.8), [0.8, 1]. A value on a boundary (0.2, 0.4…)
 *       belongs to the upper level; {@code n_i/λ} is taken within {@value #BOUNDARY_TOLERANCE} of the
 *       integer above it, so that the decimal 0.6 (stored as 0.5999…) is level 3, not 2.</li>
 *   <li>{@code E = Σ_i N_i·τ^i}, index 0 the least significant digit.</li>
 * </ol>
 * Beyond the thesis, {@link SalienceScaling#ABSOLUTE} skips the min–max step for the salience
 * map and takes the levels of the raw values: {@code N_i = min(τ − 1, ⌊s_i/λ⌋)}, 0 for negative
 * values ({@link #withSalienceScaling(SalienceScaling)}; the default is the thesis's
 * {@link SalienceScaling#MIN_MAX}).
 * {@link StateMode#SALIENCE_SONAR} appends a digit of weight τ^8: how many of the central sonars
 * (indices 2..5) read ≤ 0.5 normalised (SPEC §6 [resolution]).
 */
public final class StateDiscretiser implements StateEncoder {

    /** How salience values become the n_i of the levels. */
    public enum SalienceScaling {
        /** Eq. 7.1: min–max normalisation over the map (the thesis). */
        MIN_MAX,
        /**
         * Beyond the thesis: no normalisation, the level of the raw salience value,
         * {@code N_i = min(τ − 1, ⌊s_i/λ⌋)}, clamped at 0 below. A flat map is no longer state 0,
         * and the state tells how salient the map is, not only where.
         */
        ABSOLUTE
    }

    /** Thesis §7.4: levels per dimension. */
    public static final int DEFAULT_TAU = 5;
    /** Thesis §7.4: width of one level. */
    public static final double DEFAULT_LAMBDA = 0.2;
    /** Dimension of the salience map and of the front sonar ring. */
    public static final int DEFAULT_DIMENSION = 8;
    /** SPEC §6: first central front sonar of the 9th digit. */
    public static final int DEFAULT_CENTRAL_FROM = 2;
    /** SPEC §6: last central front sonar of the 9th digit, inclusive. */
    public static final int DEFAULT_CENTRAL_TO = 5;
    /** Thesis §7.5: a central sonar counts when it reads at most this (normalised). */
    public static final double DEFAULT_NEAR_THRESHOLD = 0.5;
    /** Slack on n/λ so that values meant to lie on a level boundary reach the upper level. */
    public static final double BOUNDARY_TOLERANCE = 1e-9;

    private final StateMode mode;
    private final int tau;
    private final double lambda;
    private final int dimension;
    private final int centralFrom;
    private final int centralTo;
    private final double nearThreshold;
    private final int stateCount;
    private final SalienceScaling scaling;

    /** The thesis discretiser: τ = 5, λ = 0.2, 8 dimensions, central sonars 2..5, threshold 0.5. */
    public StateDiscretiser(StateMode mode) {
        this(mode, DEFAULT_TAU, DEFAULT_LAMBDA);
    }

    /**
     * @param mode   what the state is computed from
     * @param tau    levels per dimension, ≥ 2
     * @param lambda width of one level, positive
     */
    public StateDiscretiser(StateMode mode, int tau, double lambda) {
        this(mode, tau, lambda, DEFAULT_DIMENSION, DEFAULT_CENTRAL_FROM, DEFAULT_CENTRAL_TO, DEFAULT_NEAR_THRESHOLD);
    }

    /**
     * The number of states of the default discretiser of {@code mode} with {@code tau} levels,
     * without building it: τ^8, or τ^9 with the sonar digit of {@link StateMode#SALIENCE_SONAR}.
     *
     * @return the count, or {@link Long#MAX_VALUE} when it overflows a long
     */
    public static long stateCount(StateMode mode, int tau) {
        return stateCount(mode, tau, DEFAULT_DIMENSION);
    }

    /**
     * The number of states of a thesis discretiser over {@code dimension} values, without building it.
     *
     * @return the count, or {@link Long#MAX_VALUE} when it overflows a long
     */
    static long stateCount(StateMode mode, int tau, int dimension) {
        int digits = dimension + (mode == StateMode.SALIENCE_SONAR ? 1 : 0);
        long count = 1;
        for (int i = 0; i < digits; i++) {
            if (tau != 0 && count > Long.MAX_VALUE / Math.abs(tau)) {
                return Long.MAX_VALUE;
            }
            count *= tau;
        }
        return count;
    }

    /**
     * @param mode          what the state is computed from
     * @param tau           levels per dimension, ≥ 2
     * @param lambda        width of one level, positive and finite
     * @param dimension     length of the salience map and sonar vectors, positive
     * @param centralFrom   first sonar of the 9th digit ({@link StateMode#SALIENCE_SONAR})
     * @param centralTo     last sonar of the 9th digit, inclusive
     * @param nearThreshold a central sonar counts when its normalised reading is ≤ this
     * @throws IllegalArgumentException when a parameter is out of range or the state count
     *                                  overflows an int
     */
    public StateDiscretiser(StateMode mode, int tau, double lambda, int dimension, int centralFrom, int centralTo,
            double nearThreshold) {
        this.mode = Objects.requireNonNull(mode, "mode");
        if (mode.beyondThesis()) {
            throw new IllegalArgumentException("mode " + mode + " is not one of eq. 7.1's: build it with "
                    + "StateMode." + mode + ".create(shape)");
        }
        if (tau < 2) {
            throw new IllegalArgumentException("tau must be at least 2, got " + tau);
        }
        if (!(lambda > 0.0) || !Double.isFinite(lambda)) {
            throw new IllegalArgumentException("lambda must be positive and finite, got " + lambda);
        }
        if (dimension <= 0) {
            throw new IllegalArgumentException("dimension must be positive, got " + dimension);
        }
        if (!Double.isFinite(nearThreshold)) {
            throw new IllegalArgumentException("nearThreshold must be finite, got " + nearThreshold);
        }
        int digits = dimension;
        if (mode == StateMode.SALIENCE_SONAR) {
            if (centralFrom < 0 || centralTo < centralFrom || centralTo >= dimension) {
                throw new IllegalArgumentException("central sonars " + centralFrom + ".." + centralTo
                        + " are not a range inside [0, " + dimension + ")");
            }
            int central = centralTo - centralFrom + 1;
            if (central >= tau) {
                throw new IllegalArgumentException("the sonar digit counts 0.." + central
                        + " central sonars, which needs tau > " + central + ", got " + tau);
            }
            digits++;
        }
        long count = 1;
        for (int i = 0; i < digits; i++) {
            count *= tau;
            if (count > Integer.MAX_VALUE) {
                throw new IllegalArgumentException(tau + "^" + digits + " states do not fit in an int");
            }
        }
        this.tau = tau;
        this.lambda = lambda;
        this.dimension = dimension;
        this.centralFrom = centralFrom;
        this.centralTo = centralTo;
        this.nearThreshold = nearThreshold;
        this.stateCount = (int) count;
        this.scaling = SalienceScaling.MIN_MAX;
    }

    private StateDiscretiser(StateDiscretiser d, SalienceScaling scaling) {
        this.mode = d.mode;
        this.tau = d.tau;
        this.lambda = d.lambda;
        this.dimension = d.dimension;
        this.centralFrom = d.centralFrom;
        this.centralTo = d.centralTo;
        this.nearThreshold = d.nearThreshold;
        this.stateCount = d.stateCount;
        this.scaling = Objects.requireNonNull(scaling, "scaling");
    }

    /**
     * @param scaling how salience values become levels; {@link SalienceScaling#ABSOLUTE} is beyond the thesis
     * @return this discretiser with that scaling (the state count is unchanged)
     */
    public StateDiscretiser withSalienceScaling(SalienceScaling scaling) {
        return new StateDiscretiser(this, scaling);
    }

    /** @return how salience values become levels */
    public SalienceScaling salienceScaling() {
        return scaling;
    }

    /** @return the number of states: τ^8, or τ^9 for {@link StateMode#SALIENCE_SONAR} */
    @Override
    public int stateCount() {
        return stateCount;
    }

    /** @return the mode */
    public StateMode mode() {
        return mode;
    }

    /** @return τ */
    public int tau() {
        return tau;
    }

    /** @return λ */
    public double lambda() {
        return lambda;
    }

    @Override
    public Set<Input> inputs() {
        return mode.inputs();
    }

    @Override
    public int encode(Readings readings) {
        return encode(readings.salience(), readings.sonar());
    }

    /**
     * The state of the current inputs, whatever the mode.
     *
     * @param salience         the salience map (used by SALIENCE and SALIENCE_SONAR; may be null for SONAR)
     * @param sonarNormalised  the sonar readings divided by the sonar range (used by SONAR and
     *                         SALIENCE_SONAR; may be null for SALIENCE)
     * @return E in [0, {@link #stateCount()})
     * @throws IllegalArgumentException naming the input and index of a NaN or infinite value, or a
     *                                  missing or wrong-length input
     */
    public int encode(double[] salience, double[] sonarNormalised) {
        switch (mode) {
            case SALIENCE:
                return encodeSalience(salience);
            case SONAR:
                return encodeSonar(sonarNormalised);
            case SALIENCE_SONAR:
                return encodeSalienceSonar(salience, sonarNormalised);
            default:
                throw new IllegalStateException("unknown mode " + mode);
        }
    }

    private int encodeSalience(double[] s) {
        check(s, "salience");
        if (scaling == SalienceScaling.ABSOLUTE) {
            int e = 0;
            int weight = 1;
            for (int i = 0; i < dimension; i++) {
                e += level(s[i]) * weight; // level() clamps to [0, τ − 1]
                weight *= tau;
            }
            return e;
        }
        double min = s[0];
        double max = s[0];
        for (double v : s) {
            min = Math.min(min, v);
            max = Math.max(max, v);
        }
        if (max == min) {
            return 0; // a flat map: every n_i is 0 (SPEC §6)
        }
        double range = max - min;
        int e = 0;
        int weight = 1;
        for (int i = 0; i < dimension; i++) {
            e += level((s[i] - min) / range) * weight;
            weight *= tau;
        }
        return e;
    }

    private int encodeSonar(double[] n) {
        check(n, "sonar");
        int e = 0;
        int weight = 1;
        for (int i = 0; i < dimension; i++) {
            e += level(Math.min(1.0, Math.max(0.0, n[i]))) * weight;
            weight *= tau;
        }
        return e;
    }

    private int encodeSalienceSonar(double[] s, double[] n) {
        int e = encodeSalience(s);
        check(n, "sonar");
        int near = 0;
        for (int i = centralFrom; i <= centralTo; i++) {
            if (n[i] <= nearThreshold) {
                near++;
            }
        }
        int weight = 1;
        for (int i = 0; i < dimension; i++) {
            weight *= tau;
        }
        return e + near * weight;
    }

    /** @return N = min(τ − 1, ⌊n/λ⌋) for n in [0, 1] */
    int level(double n) {
        return level(n, tau, lambda);
    }

    /**
     * @return N = min(τ − 1, ⌊n/λ⌋), 0 for negative n; {@code n/λ} taken within
     *         {@value #BOUNDARY_TOLERANCE} of the integer above it
     */
    static int level(double n, int tau, double lambda) {
        int k = (int) Math.floor(n / lambda + BOUNDARY_TOLERANCE);
        return Math.min(tau - 1, Math.max(0, k));
    }

    private void check(double[] v, String what) {
        requireReadings(v, dimension, what, "mode " + mode);
    }

    /**
     * The check every encoder makes of the readings it reads.
     *
     * @param v      the readings
     * @param n      how many there must be
     * @param what   their name, e.g. {@code sonar}
     * @param reader who reads them, for the message, e.g. {@code mode SONAR}
     * @throws IllegalArgumentException when they are missing, of another length, or not finite
     */
    static void requireReadings(double[] v, int n, String what, String reader) {
        if (v == null) {
            throw new IllegalArgumentException(reader + " needs the " + what + " values, got none");
        }
        if (v.length != n) {
            throw new IllegalArgumentException(what + " has " + v.length + " values, expected " + n);
        }
        for (int i = 0; i < v.length; i++) {
            if (!Double.isFinite(v[i])) {
                throw new IllegalArgumentException(what + "[" + i + "] is " + v[i] + ", not a finite number");
            }
        }
    }

    @Override
    public String toString() {
        return "StateDiscretiser[" + mode + ", tau=" + tau + ", lambda=" + lambda + ", states=" + stateCount
                + (scaling == SalienceScaling.MIN_MAX ? "" : ", scaling=" + scaling) + "]";
    }
}

package io.github.conaim.attention.pioneer;

import io.github.conaim.attention.IorParameters;
import io.github.conaim.attention.WinnerScope;
import io.github.conaim.sensory.SensorBufferCodelet;
import io.github.conaim.sensory.WeightedCombinedFeatureMapCodelet;
import io.github.conaim.sensory.pioneer.DirectionScore;
import io.github.conaim.sensory.pioneer.PioneerFeatureParameters;
import java.util.Arrays;
import java.util.Objects;

/**
 * Every parameter of the Pioneer's bottom-up attentional pathway, with SPEC §4–§5 defaults.
 * Immutable; change one with a {@code with...} method.
 *
 * @param bufferSize     snapshots kept by each sensor buffer (SPEC §5: 50)
 * @param features       the feature maps' parameters (ranges, slices, direction score)
 * @param featureWeights the initial weights of F1 (direction) and F2 (distance) in the combined
 *                       map (SPEC §5: 1.0 each); they go into the weights memory, which may be
 *                       changed later
 * @param ior            the attentional course of a winner
 * @param topDown        the top-down map, beyond the thesis ({@link TopDownParameters#OFF} by
 *                       default: the thesis pathway)
 * @param winnerScope    which salience maps the winner-takes-all looks at ({@link WinnerScope#CURRENT_MAP}
 *                       by default; {@link WinnerScope#BUFFER} looks at the last {@code bufferSize})
 */
public record AttentionParameters(int bufferSize, PioneerFeatureParameters features, double[] featureWeights,
        IorParameters ior, TopDownParameters topDown, WinnerScope winnerScope) {

    /** Feature maps of the Pioneer pathway: direction and distance. */
    public static final int FEATURE_MAP_COUNT = 2;

    /** Every parameter at its SPEC default. */
    public static final AttentionParameters DEFAULTS = new AttentionParameters(SensorBufferCodelet.DEFAULT_CAPACITY,
            PioneerFeatureParameters.DEFAULTS, WeightedCombinedFeatureMapCodelet.defaultWeights(FEATURE_MAP_COUNT),
            IorParameters.DEFAULTS, TopDownParameters.OFF, WinnerScope.CURRENT_MAP);

    /** @throws IllegalArgumentException naming the parameter that is out of range */
    public AttentionParameters {
        if (bufferSize < 2) {
            // the direction map needs the reading at t−1
            throw new IllegalArgumentException("bufferSize must be at least 2, got " + bufferSize);
        }
        Objects.requireNonNull(features, "features");
        Objects.requireNonNull(ior, "ior");
        Objects.requireNonNull(topDown, "topDown");
        Objects.requireNonNull(winnerScope, "winnerScope");
        featureWeights = Objects.requireNonNull(featureWeights, "featureWeights").clone();
        if (featureWeights.length != FEATURE_MAP_COUNT) {
            throw new IllegalArgumentException("featureWeights needs " + FEATURE_MAP_COUNT
                    + " weights (direction, distance), got " + featureWeights.length);
        }
        for (double w : featureWeights) {
            if (!Double.isFinite(w)) {
                throw new IllegalArgumentException("feature weights must be finite, got " + Arrays.toString(featureWeights));
            }
        }
    }

    /**
     * The parameters with the winner-takes-all over the current map.
     *
     * @param bufferSize     snapshots kept by each sensor buffer
     * @param features       the feature maps' parameters
     * @param featureWeights the initial weights of F1 and F2
     * @param ior            the attentional course of a winner
     * @param topDown        the top-down map
     */
    public AttentionParameters(int bufferSize, PioneerFeatureParameters features, double[] featureWeights,
            IorParameters ior, TopDownParameters topDown) {
        this(bufferSize, features, featureWeights, ior, topDown, WinnerScope.CURRENT_MAP);
    }

    /**
     * The thesis pathway's parameters, with no top-down map.
     *
     * @param bufferSize     snapshots kept by each sensor buffer
     * @param features       the feature maps' parameters
     * @param featureWeights the initial weights of F1 and F2
     * @param ior            the attentional course of a winner
     */
    public AttentionParameters(int bufferSize, PioneerFeatureParameters features, double[] featureWeights,
            IorParameters ior) {
        this(bufferSize, features, featureWeights, ior, TopDownParameters.OFF, WinnerScope.CURRENT_MAP);
    }

    /** @return a copy of the weights of F1 and F2 */
    @Override
    public double[] featureWeights() {
        return featureWeights.clone();
    }

    /** @return these parameters with another buffer size */
    public AttentionParameters withBufferSize(int size) {
        return new AttentionParameters(size, features, featureWeights, ior, topDown, winnerScope);
    }

    /** @return these parameters with other feature parameters */
    public AttentionParameters withFeatures(PioneerFeatureParameters f) {
        return new AttentionParameters(bufferSize, f, featureWeights, ior, topDown, winnerScope);
    }

    /** @return these parameters with another direction score */
    public AttentionParameters withDirectionScore(DirectionScore score) {
        return withFeatures(features.withDirectionScore(score));
    }

    /** @return these parameters with other initial weights of F1 and F2 */
    public AttentionParameters withFeatureWeights(double direction, double distance) {
        return new AttentionParameters(bufferSize, features, new double[] {direction, distance}, ior, topDown,
                winnerScope);
    }

    /** @return these parameters with another attentional course */
    public AttentionParameters withIor(IorParameters i) {
        return new AttentionParameters(bufferSize, features, featureWeights, i, topDown, winnerScope);
    }

    /**
     * @param t the top-down map's parameters (beyond the thesis)
     * @return these parameters with that top-down map
     */
    public AttentionParameters withTopDown(TopDownParameters t) {
        return new AttentionParameters(bufferSize, features, featureWeights, ior, t, winnerScope);
    }

    /** @return these parameters with another winner-takes-all scope */
    public AttentionParameters withWinnerScope(WinnerScope scope) {
        return new AttentionParameters(bufferSize, features, featureWeights, ior, topDown, scope);
    }

    /** @return these parameters with another reading convention of the feature maps */
    public AttentionParameters withReadings(io.github.conaim.sensory.pioneer.ReadingConvention r) {
        return withFeatures(features.withReadings(r));
    }

    @Override
    public boolean equals(Object o) {
        if (this == o) {
            return true;
        }
        if (!(o instanceof AttentionParameters)) {
            return false;
        }
        AttentionParameters p = (AttentionParameters) o;
        return bufferSize == p.bufferSize && features.equals(p.features) && Arrays.equals(featureWeights, p.featureWeights)
                && ior.equals(p.ior) && topDown.equals(p.topDown) && winnerScope == p.winnerScope;
    }

    @Override
    public int hashCode() {
        int h = Objects.hash(bufferSize, features, Arrays.hashCode(featureWeights), ior);
        h = topDown.equals(TopDownParameters.OFF) ? h : 31 * h + topDown.hashCode();
        return winnerScope == WinnerScope.CURRENT_MAP ? h : 31 * h + winnerScope.hashCode();
    }

    @Override
    public String toString() {
        return "AttentionParameters[bufferSize=" + bufferSize + ", features=" + features + ", featureWeights="
                + Arrays.toString(featureWeights) + ", ior=" + ior
                + (topDown.equals(TopDownParameters.OFF) ? "" : ", topDown=" + topDown)
                + (winnerScope == WinnerScope.CURRENT_MAP ? "" : ", winnerScope=" + winnerScope) + "]";
    }
}

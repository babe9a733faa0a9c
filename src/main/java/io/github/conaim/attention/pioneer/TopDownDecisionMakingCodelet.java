package io.github.conaim.attention.pioneer;

import io.github.conaim.attention.AttentionalMap;
import io.github.conaim.attention.DecisionMakingCodelet;
import io.github.conaim.attention.InhibitionOfReturn;
import io.github.conaim.attention.Winner;
import io.github.conaim.core.Memory;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.sensory.TimedMap;

/**
 * The decision maker of a pathway with a top-down map: a winner is {@link Winner.Origin#ENDOGENOUS}
 * when the top-down map caused it, i.e. when the salience map without the top-down term,
 * {@code L[n] − w_T · T[n] · M(t−1)[n]}, would have chosen another winner (or none); else
 * {@link Winner.Origin#EXOGENOUS}.
 */
final class TopDownDecisionMakingCodelet extends DecisionMakingCodelet {

    private final Memory topDown;
    private final Memory weights;
    private final int weightIndex;
    private final MemoryObject attentionalMemory;
    private final double[] bottomUp;

    TopDownDecisionMakingCodelet(Memory salience, MemoryObject attentional, MemoryObject winners, MemoryObject winner,
            InhibitionOfReturn ior, int dimension, Memory topDown, Memory weights, int weightIndex) {
        super(salience, attentional, winners, winner, ior, dimension);
        this.topDown = topDown;
        this.weights = weights;
        this.weightIndex = weightIndex;
        this.attentionalMemory = attentional;
        this.bottomUp = new double[dimension];
    }

    @Override
    protected Winner.Origin originOf(int xi, TimedMap salience) {
        Object t = topDown.getI();
        Object w = weights.getI();
        if (!(t instanceof TimedMap) || !(w instanceof double[]) || ((double[]) w).length <= weightIndex) {
            return Winner.Origin.EXOGENOUS;
        }
        TimedMap td = (TimedMap) t;
        double wt = ((double[]) w)[weightIndex];
        Object m = attentionalMemory.getI();
        TimedMap previous = m instanceof TimedMap ? (TimedMap) m : null;
        for (int n = 0; n < bottomUp.length; n++) {
            double mn = previous == null ? AttentionalMap.BASELINE : previous.get(n);
            bottomUp[n] = salience.get(n) - wt * td.get(n) * mn;
        }
        int without = selectWinner(new TimedMap(bottomUp, salience.getTimestamp()));
        return without == xi ? Winner.Origin.EXOGENOUS : Winner.Origin.ENDOGENOUS;
    }
}

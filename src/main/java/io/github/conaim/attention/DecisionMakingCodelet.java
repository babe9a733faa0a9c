package io.github.conaim.attention;

import io.github.conaim.core.BoundCodelet;
import io.github.conaim.core.Memory;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.sensory.TimedMap;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * CONAIM's bottom-up decision maker (thesis §3.2.1, §6.1, §6.6; SPEC §5). At each cycle, at
 * mind-clock time t, after the {@link SalienceMapCodelet} has written L(t) = C(t) ⊙ M(t−1):
 * <ol>
 *   <li>winner-takes-all: ξ = argmax L(t), lowest index on ties ({@link #selectWinner}); ξ = −1
 *       when max L(t) ≤ 0; or, with {@link WinnerScope#BUFFER}, the argmax over the last maps
 *       ({@link #setWinnerScope}). ξ is written into the winner memory;</li>
 *   <li>a winner (ξ, t, EXOGENOUS) is recorded, appended to the active list, when ξ ≥ 0 and ξ
 *       differs from the index of the most recent winner of the active list as the previous cycle
 *       left it (with an empty list any ξ ≥ 0 is recorded);</li>
 *   <li>M(t) is computed at t from the active winners by the {@link InhibitionOfReturn}; winners
 *       whose course is over leave the list meanwhile. M(t) goes to the attentional memory, for
 *       the next cycle's salience map, and the active list, as an immutable list, to the winners
 *       memory.</li>
 * </ol>
 * A run with no salience map yet writes nothing.
 */
public class DecisionMakingCodelet extends BoundCodelet {

    private final Memory salience;
    private final MemoryObject attentional;
    private final MemoryObject winners;
    private final MemoryObject winner;
    private final InhibitionOfReturn ior;
    private final List<Winner> active = new ArrayList<>();
    private final double[] scratch;
    private long recorded;
    private WinnerScope scope = WinnerScope.CURRENT_MAP;
    private double[][] window; // WinnerScope.BUFFER: the last maps, a ring
    private int windowStart;
    private int windowSize;

    /**
     * @param salience    the memory holding L, a {@link TimedMap}
     * @param attentional the memory that receives M, a {@link TimedMap}
     * @param winners     the memory that receives the active winners, a {@code List<Winner>}
     * @param winner      the memory that receives this cycle's ξ, an {@code Integer} (−1 for none)
     * @param ior         the attentional course of a winner
     * @param dimension   the maps' dimension
     */
    public DecisionMakingCodelet(Memory salience, MemoryObject attentional, MemoryObject winners, MemoryObject winner,
            InhibitionOfReturn ior, int dimension) {
        if (dimension <= 0) {
            throw new IllegalArgumentException("map dimension must be positive, got " + dimension);
        }
        this.salience = Objects.requireNonNull(salience, "salience");
        this.attentional = Objects.requireNonNull(attentional, "attentional");
        this.winners = Objects.requireNonNull(winners, "winners");
        this.winner = Objects.requireNonNull(winner, "winner");
        this.ior = Objects.requireNonNull(ior, "ior");
        this.scratch = new double[dimension];
        setName("DecisionMaking");
        addInput(salience);
        addOutput(attentional);
        addOutput(winners);
        addOutput(winner);
    }

    @Override
    public void proc() {
        Object info = salience.getI();
        if (info == null) {
            return;
        }
        if (!(info instanceof TimedMap)) {
            throw new IllegalStateException("salience memory '" + salience.getName() + "' holds a "
                    + info.getClass().getTypeName() + ", expected a TimedMap");
        }
        TimedMap l = (TimedMap) info;
        if (l.size() != scratch.length) {
            throw new IllegalStateException("salience map '" + salience.getName() + "' has dimension " + l.size()
                    + ", the attentional map " + scratch.length);
        }
        long now = getMindClock().millis();
        int xi = scope == WinnerScope.BUFFER ? selectOverWindow(l) : selectWinner(l);
        winner.setI(xi);
        if (xi >= 0 && (active.isEmpty() || active.get(active.size() - 1).index() != xi)) {
            active.add(new Winner(xi, now, originOf(xi, l)));
            recorded++;
        }
        AttentionalMap.compute(active, now, ior, scratch);
        attentional.setI(new TimedMap(scratch, now));
        winners.setI(List.copyOf(active));
    }

    /**
     * Winner-takes-all; override for another decision function (thesis §6.1: "this procedure may
     * be extended by the user").
     *
     * @param salience L(t)
     * @return the index of the greatest element, lowest on ties, or −1 when the greatest is ≤ 0
     *         (or every element is NaN)
     */
    protected int selectWinner(TimedMap salience) {
        int xi = salience.argmax();
        return xi >= 0 && salience.get(xi) > 0 ? xi : -1;
    }

    /**
     * Chooses which maps the winner-takes-all looks at.
     *
     * @param s      the scope
     * @param length with {@link WinnerScope#BUFFER}, how many maps, the current one included (the
     *               sensor buffers' size); at least 1
     * @return this codelet
     */
    public DecisionMakingCodelet setWinnerScope(WinnerScope s, int length) {
        if (length < 1) {
            throw new IllegalArgumentException("the winner's window must hold at least 1 map, got " + length);
        }
        this.scope = Objects.requireNonNull(s, "scope");
        this.window = s == WinnerScope.BUFFER ? new double[length][scratch.length] : null;
        this.windowStart = 0;
        this.windowSize = 0;
        return this;
    }

    /** @return the winner-takes-all's scope */
    public WinnerScope getWinnerScope() {
        return scope;
    }

    /**
     * {@link WinnerScope#BUFFER}: keeps L(t) in the window (the oldest map leaves a full one) and
     * returns the index of the first greatest positive value over the window, oldest map first.
     */
    private int selectOverWindow(TimedMap l) {
        int slot;
        if (windowSize < window.length) {
            slot = (windowStart + windowSize) % window.length;
            windowSize++;
        } else {
            slot = windowStart;
            windowStart = (windowStart + 1) % window.length;
        }
        double[] m = window[slot];
        for (int i = 0; i < m.length; i++) {
            m[i] = l.get(i);
        }
        double max = 0.0;
        int xi = -1;
        for (int k = 0; k < windowSize; k++) {
            double[] map = window[(windowStart + k) % window.length];
            for (int i = 0; i < map.length; i++) {
                if (map[i] > max) {
                    max = map[i];
                    xi = i;
                }
            }
        }
        return xi;
    }

    /**
     * What caused a winner to be recorded; called before the attentional memory is updated, so
     * that it still holds M(t−1). This decision maker is bottom-up: every winner is
     * {@link Winner.Origin#EXOGENOUS}. A top-down pathway overrides it.
     *
     * @param xi       the winner's index
     * @param salience L(t)
     * @return the winner's origin
     */
    protected Winner.Origin originOf(int xi, TimedMap salience) {
        return Winner.Origin.EXOGENOUS;
    }

    /** @return a copy of the active winners, oldest first */
    public List<Winner> getActiveWinners() {
        return List.copyOf(active);
    }

    /** @return how many winners this codelet has recorded since it was built or reset */
    public long getRecordedCount() {
        return recorded;
    }

    /**
     * Forgets every winner (and, with {@link WinnerScope#BUFFER}, the window of maps) and puts M back
     * to all ones, as before the first cycle (e.g. when an
     * episode restarts).
     */
    public void reset() {
        active.clear();
        recorded = 0;
        windowStart = 0;
        windowSize = 0;
        attentional.setI(TimedMap.filled(scratch.length, AttentionalMap.BASELINE, getMindClock().millis()));
        winners.setI(List.of());
        winner.setI(-1);
    }
}

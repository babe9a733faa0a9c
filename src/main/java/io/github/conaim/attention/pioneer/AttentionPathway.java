package io.github.conaim.attention.pioneer;

import io.github.conaim.attention.DecisionMakingCodelet;
import io.github.conaim.attention.ExponentialInhibitionOfReturn;
import io.github.conaim.attention.InhibitionOfReturn;
import io.github.conaim.attention.SalienceMapCodelet;
import io.github.conaim.attention.Winner;
import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.Memory;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import io.github.conaim.robot.LaserScanner;
import io.github.conaim.robot.OutsideCommunication;
import io.github.conaim.robot.SonarArray;
import io.github.conaim.robot.codelets.GetLaserCodelet;
import io.github.conaim.robot.codelets.GetSonarCodelet;
import io.github.conaim.sensory.SensorBufferCodelet;
import io.github.conaim.sensory.TimedMap;
import io.github.conaim.sensory.WeightedCombinedFeatureMapCodelet;
import io.github.conaim.sensory.pioneer.DirectionFeatureMapCodelet;
import io.github.conaim.sensory.pioneer.DistanceFeatureMapCodelet;
import java.util.List;
import java.util.Objects;

/**
 * Wires the Pioneer's bottom-up attentional pathway (thesis Fig. 6.7, SPEC §4–§5) into a mind,
 * in one call, with declared phases:
 * <pre>
 * SENSING     (only with {@link #install(Mind, OutsideCommunication, AttentionParameters)})
 *             Get sonar, Get laser               → SONAR, LASER
 * PERCEPTION  sonar buffer, laser buffer          → SONAR_BUFFER, LASER_BUFFER
 *             direction F1, distance F2           → DIRECTION_FM, DISTANCE_FM
 * ATTENTION   combined C = Σ w_k F_k              → COMBINED_FM   (weights in FEATURE_WEIGHTS)
 *             salience L(t) = C(t) ⊙ M(t−1)       → SALIENCE_MAP
 *             decision making: WTA, winners, M(t) → WINNER, WINNERS, ATTENTIONAL_MAP
 * </pre>
 * Each map memory holds a {@link TimedMap} of 8 values; WINNERS holds an immutable
 * {@code List<Winner>} (the active list after the cycle), WINNER an {@code Integer} (this cycle's
 * argmax of L, −1 when max L ≤ 0), FEATURE_WEIGHTS a {@code double[2]} (direction, distance)
 * that may be rewritten while the mind runs. ATTENTIONAL_MAP starts as all ones.
 *
 * <p>Beyond the thesis, with {@link AttentionParameters#topDown()} on (it is off by default, and
 * off the pathway is exactly the thesis's): a top-down feature map T ({@value #TOP_DOWN_FEATURE_MAP},
 * from the goal memory {@value #TOP_DOWN_GOAL}, a {@code double[8]} the agent or the user writes,
 * see {@link #setGoal(double[])}) joins C last, {@code C = Σ w_k F_k + w_T · T}, its weight last in
 * FEATURE_WEIGHTS; a winner the top-down term caused (bottom-up alone would have chosen another)
 * is recorded {@code ENDOGENOUS}.
 *
 * <p>Step order, as every runner in {@code experiment} does it: the mind first, then the body.
 * {@code mind.step()} senses the readings the body took at its last step (or reset), runs the
 * pathway and lets behaviours set the wheels; {@code body.step()} then advances the world one
 * cycle with those wheel speeds and senses again, for the next {@code mind.step()}.
 *
 * <pre>{@code
 * Mind mind = Mind.stepped(Mind.DEFAULT_CYCLE_PERIOD_MS);
 * AttentionPathway attention = AttentionPathway.install(mind, body, AttentionParameters.DEFAULTS);
 * for (int i = 0; i < 50; i++) {
 *     mind.step();
 *     body.step();
 * }
 * int focus = attention.winner();
 * }</pre>
 */
public final class AttentionPathway {

    /** Memory name: the sonar's sensor buffer. */
    public static final String SONAR_BUFFER = "SONAR_BUFFER";
    /** Memory name: the laser's sensor buffer. */
    public static final String LASER_BUFFER = "LASER_BUFFER";
    /** Memory name: F1, the direction feature map. */
    public static final String DIRECTION_FEATURE_MAP = "DIRECTION_FM";
    /** Memory name: F2, the distance feature map. */
    public static final String DISTANCE_FEATURE_MAP = "DISTANCE_FM";
    /** Memory name: the weights of F1 and F2. */
    public static final String FEATURE_WEIGHTS = "FEATURE_WEIGHTS";
    /** Memory name: C, the combined feature map. */
    public static final String COMBINED_FEATURE_MAP = "COMBINED_FM";
    /** Memory name: L, the salience map. */
    public static final String SALIENCE_MAP = "SALIENCE_MAP";
    /** Memory name: M, the attentional map. */
    public static final String ATTENTIONAL_MAP = "ATTENTIONAL_MAP";
    /** Memory name: the active winners. */
    public static final String WINNERS = "WINNERS";
    /** Memory name: this cycle's winner index. */
    public static final String WINNER = "WINNER";
    /** Memory name: the top-down goal, a {@code double[8]} (only with a top-down map). */
    public static final String TOP_DOWN_GOAL = "TOP_DOWN_GOAL";
    /** Memory name: T, the top-down feature map (only with a top-down map). */
    public static final String TOP_DOWN_FEATURE_MAP = "TOP_DOWN_FM";

    private final Memory sonar;
    private final Memory laser;
    private final SensorBufferCodelet<double[]> sonarBuffer;
    private final SensorBufferCodelet<double[]> laserBuffer;
    private final MemoryObject direction;
    private final MemoryObject distance;
    private final MemoryObject weights;
    private final MemoryObject combined;
    private final MemoryObject salience;
    private final MemoryObject attentional;
    private final MemoryObject winners;
    private final MemoryObject winner;
    private final DecisionMakingCodelet decisionMaking;
    private final MemoryObject goal;
    private final MemoryObject topDown;

    private AttentionPathway(Mind mind, Memory sonar, Memory laser, AttentionParameters p, InhibitionOfReturn ior,
            List<? extends Memory> extraMaps, double[] extraWeights) {
        this.sonar = Objects.requireNonNull(sonar, "sonar");
        this.laser = Objects.requireNonNull(laser, "laser");
        int n = p.features().sonarCount();
        long now = mind.getClock().millis();
        sonarBuffer = SensorBufferCodelet.ofRanges(sonar, mind.createMemoryObject(SONAR_BUFFER), p.bufferSize());
        laserBuffer = SensorBufferCodelet.ofRanges(laser, mind.createMemoryObject(LASER_BUFFER), p.bufferSize());
        direction = mind.createMemoryObject(DIRECTION_FEATURE_MAP);
        distance = mind.createMemoryObject(DISTANCE_FEATURE_MAP);
        double[] w = p.featureWeights();
        if (extraWeights.length > 0) {
            w = java.util.Arrays.copyOf(w, w.length + extraWeights.length);
            System.arraycopy(extraWeights, 0, w, p.featureWeights().length, extraWeights.length);
        }
        boolean withTopDown = p.topDown().enabled();
        if (withTopDown) { // beyond the thesis: the top-down map's weight comes last
            w = java.util.Arrays.copyOf(w, w.length + 1);
            w[w.length - 1] = p.topDown().weight();
            goal = mind.createMemoryObject(TOP_DOWN_GOAL);
            topDown = mind.createMemoryObject(TOP_DOWN_FEATURE_MAP);
        } else {
            goal = null;
            topDown = null;
        }
        weights = mind.createMemoryObject(FEATURE_WEIGHTS, w);
        combined = mind.createMemoryObject(COMBINED_FEATURE_MAP);
        salience = mind.createMemoryObject(SALIENCE_MAP);
        attentional = mind.createMemoryObject(ATTENTIONAL_MAP, TimedMap.filled(n, 1.0, now));
        winners = mind.createMemoryObject(WINNERS, List.<Winner>of());
        winner = mind.createMemoryObject(WINNER, -1);

        mind.insertCodelet(sonarBuffer, CyclePhase.PERCEPTION);
        mind.insertCodelet(laserBuffer, CyclePhase.PERCEPTION);
        mind.insertCodelet(new DirectionFeatureMapCodelet(sonarBuffer.getBufferMemory(), laserBuffer.getBufferMemory(),
                direction, p.features()), CyclePhase.PERCEPTION);
        mind.insertCodelet(new DistanceFeatureMapCodelet(laserBuffer.getBufferMemory(), distance, p.features()),
                CyclePhase.PERCEPTION);
        List<Memory> maps = new java.util.ArrayList<>(List.of(direction, distance));
        maps.addAll(extraMaps);
        if (withTopDown) {
            if (p.topDown().goal() == TopDownParameters.Goal.MOST_FREE_SPACE) {
                mind.insertCodelet(new FreeSpaceGoalCodelet(sonar, goal, n), CyclePhase.PERCEPTION);
            }
            mind.insertCodelet(new TopDownFeatureMapCodelet(goal, topDown, n), CyclePhase.PERCEPTION);
            maps.add(topDown);
        }
        mind.insertCodelet(new WeightedCombinedFeatureMapCodelet(maps, weights, combined, n), CyclePhase.ATTENTION);
        mind.insertCodelet(new SalienceMapCodelet(combined, attentional, salience, n), CyclePhase.ATTENTION);
        decisionMaking = withTopDown
                ? new TopDownDecisionMakingCodelet(salience, attentional, winners, winner, ior, n, topDown, weights,
                        w.length - 1)
                : new DecisionMakingCodelet(salience, attentional, winners, winner, ior, n);
        decisionMaking.setWinnerScope(p.winnerScope(), p.bufferSize());
        mind.insertCodelet(decisionMaking, CyclePhase.ATTENTION);
    }

    /**
     * Installs the pathway over sensor memories some other codelet fills.
     *
     * @param mind   the mind
     * @param sonar  the memory holding the sonar readings, {@code double[8]} in metres
     * @param laser  the memory holding the laser readings, {@code double[180]} in metres
     * @param params the pathway's parameters
     * @return handles to the pathway's memories
     */
    public static AttentionPathway install(Mind mind, Memory sonar, Memory laser, AttentionParameters params) {
        return install(mind, sonar, laser, params, new ExponentialInhibitionOfReturn(params.ior()));
    }

    /**
     * Installs the pathway with another attentional course than SPEC §5's.
     *
     * @param mind   the mind
     * @param sonar  the memory holding the sonar readings
     * @param laser  the memory holding the laser readings
     * @param params the pathway's parameters ({@code params.ior()} is not used)
     * @param ior    the attentional course
     * @return handles to the pathway's memories
     */
    public static AttentionPathway install(Mind mind, Memory sonar, Memory laser, AttentionParameters params,
            InhibitionOfReturn ior) {
        Objects.requireNonNull(mind, "mind");
        Objects.requireNonNull(params, "params");
        Objects.requireNonNull(ior, "ior");
        return new AttentionPathway(mind, sonar, laser, params, ior, List.of(), new double[0]);
    }

    /**
     * Installs the pathway with further feature maps in the combined map, after F1 and F2 (e.g.
     * the touch and hearing maps of {@link TouchHearingAttention}). The weights memory then holds
     * {@code params.featureWeights()} followed by {@code extraWeights}. The codelets that fill the
     * extra maps are the caller's (PERCEPTION phase, so they run before the combined map).
     *
     * @param mind         the mind
     * @param sonar        the memory holding the sonar readings
     * @param laser        the memory holding the laser readings
     * @param params       the pathway's parameters
     * @param ior          the attentional course
     * @param extraMaps    memories holding further {@link TimedMap}s of the same dimension
     * @param extraWeights their initial weights, one per map
     * @return handles to the pathway's memories
     */
    public static AttentionPathway install(Mind mind, Memory sonar, Memory laser, AttentionParameters params,
            InhibitionOfReturn ior, List<? extends Memory> extraMaps, double[] extraWeights) {
        Objects.requireNonNull(mind, "mind");
        Objects.requireNonNull(params, "params");
        Objects.requireNonNull(ior, "ior");
        if (extraMaps.size() != extraWeights.length) {
            throw new IllegalArgumentException(extraMaps.size() + " extra feature maps but " + extraWeights.length
                    + " weights");
        }
        for (double x : extraWeights) {
            if (!Double.isFinite(x)) {
                throw new IllegalArgumentException("feature weights must be finite, got " + x);
            }
        }
        return new AttentionPathway(mind, sonar, laser, params, ior, List.copyOf(extraMaps), extraWeights.clone());
    }

    /**
     * Installs the pathway and, in the SENSING phase, the codelets that read the body's sonar and
     * laser into memories {@value GetSonarCodelet#OUTPUT} and {@value GetLaserCodelet#OUTPUT}.
     *
     * @param mind   the mind
     * @param body   the body whose sensors are read every cycle
     * @param params the pathway's parameters
     * @return handles to the pathway's memories
     */
    public static AttentionPathway install(Mind mind, OutsideCommunication body, AttentionParameters params) {
        Objects.requireNonNull(body, "body");
        Readings r = installSensing(mind, body, body);
        return install(mind, r.sonar(), r.laser(), params);
    }

    /**
     * The memories the sensing codelets of {@link #installSensing} fill.
     *
     * @param sonar memory {@value GetSonarCodelet#OUTPUT}, the range readings in metres
     * @param laser memory {@value GetLaserCodelet#OUTPUT}, the laser readings in metres
     */
    public record Readings(MemoryObject sonar, MemoryObject laser) {
    }

    /**
     * Installs, in the SENSING phase, the codelets that read a body's range sensors and laser into
     * memories {@value GetSonarCodelet#OUTPUT} and {@value GetLaserCodelet#OUTPUT}: the pathway's inputs.
     *
     * @param mind  the mind
     * @param sonar the body's range sensors
     * @param laser the body's laser
     * @return the two memories
     */
    public static Readings installSensing(Mind mind, SonarArray sonar, LaserScanner laser) {
        Objects.requireNonNull(mind, "mind");
        MemoryObject sonarMemory = mind.createMemoryObject(GetSonarCodelet.OUTPUT);
        MemoryObject laserMemory = mind.createMemoryObject(GetLaserCodelet.OUTPUT);
        GetSonarCodelet getSonar = new GetSonarCodelet(Objects.requireNonNull(sonar, "sonar"), GetSonarCodelet.OUTPUT);
        getSonar.addOutput(sonarMemory);
        mind.insertCodelet(getSonar, CyclePhase.SENSING);
        GetLaserCodelet getLaser = new GetLaserCodelet(Objects.requireNonNull(laser, "laser"), GetLaserCodelet.OUTPUT);
        getLaser.addOutput(laserMemory);
        mind.insertCodelet(getLaser, CyclePhase.SENSING);
        return new Readings(sonarMemory, laserMemory);
    }

    /**
     * Forgets the buffered readings and the winners, as before the first cycle (e.g. at the start
     * of an episode). Call between cycles.
     */
    public void reset() {
        sonarBuffer.getBuffer().clear();
        laserBuffer.getBuffer().clear();
        decisionMaking.reset();
    }

    // ---------------------------------------------------------------- current values

    /** @return F1, or null before the first cycle */
    public TimedMap direction() {
        return (TimedMap) direction.getI();
    }

    /** @return F2, or null before the first cycle */
    public TimedMap distance() {
        return (TimedMap) distance.getI();
    }

    /** @return C, or null before the first cycle */
    public TimedMap combined() {
        return (TimedMap) combined.getI();
    }

    /** @return L(t) of the last cycle, or null before the first cycle */
    public TimedMap salience() {
        return (TimedMap) salience.getI();
    }

    /** @return M(t) of the last cycle (all ones before the first) */
    public TimedMap attentional() {
        return (TimedMap) attentional.getI();
    }

    /** @return the active winners after the last cycle, oldest first */
    @SuppressWarnings("unchecked")
    public List<Winner> winners() {
        return (List<Winner>) winners.getI();
    }

    /** @return the last cycle's argmax of L, or −1 when max L ≤ 0 or before the first cycle */
    public int winner() {
        return (Integer) winner.getI();
    }

    /** @return how many winners have been recorded since install or reset */
    public long recordedWinners() {
        return decisionMaking.getRecordedCount();
    }

    // ---------------------------------------------------------------- memories and codelets

    /** @return the sonar readings' memory */
    public Memory getSonarMemory() {
        return sonar;
    }

    /** @return the laser readings' memory */
    public Memory getLaserMemory() {
        return laser;
    }

    /** @return the sonar buffer codelet */
    public SensorBufferCodelet<double[]> getSonarBuffer() {
        return sonarBuffer;
    }

    /** @return the laser buffer codelet */
    public SensorBufferCodelet<double[]> getLaserBuffer() {
        return laserBuffer;
    }

    /** @return the memory holding F1 */
    public MemoryObject getDirectionMemory() {
        return direction;
    }

    /** @return the memory holding F2 */
    public MemoryObject getDistanceMemory() {
        return distance;
    }

    /** @return the memory holding the weights of F1 and F2 */
    public MemoryObject getWeightsMemory() {
        return weights;
    }

    /** @return the memory holding C */
    public MemoryObject getCombinedMemory() {
        return combined;
    }

    /** @return the memory holding L */
    public MemoryObject getSalienceMemory() {
        return salience;
    }

    /** @return the memory holding M */
    public MemoryObject getAttentionalMemory() {
        return attentional;
    }

    /** @return the memory holding the active winners */
    public MemoryObject getWinnersMemory() {
        return winners;
    }

    /** @return the memory holding this cycle's winner index */
    public MemoryObject getWinnerMemory() {
        return winner;
    }

    /**
     * Sets the top-down goal (beyond the thesis): one weight per direction, e.g.
     * {@link TopDownFeatureMapCodelet#towards(int, int)}; null for no goal.
     *
     * @param weights the goal, one finite weight per direction, or null
     * @throws IllegalStateException    if the pathway has no top-down map
     * @throws IllegalArgumentException if {@code weights} has another length than the map
     */
    public void setGoal(double[] weights) {
        if (goal == null) {
            throw new IllegalStateException("this pathway has no top-down map (AttentionParameters.topDown() is off)");
        }
        int n = ((TimedMap) attentional.getI()).size();
        if (weights != null && weights.length != n) {
            throw new IllegalArgumentException("goal memory '" + TOP_DOWN_GOAL + "' needs " + n + " weights, got "
                    + weights.length);
        }
        goal.setI(weights == null ? null : weights.clone());
    }

    /** @return the goal memory, or null without a top-down map */
    public MemoryObject getGoalMemory() {
        return goal;
    }

    /** @return the memory holding T, or null without a top-down map */
    public MemoryObject getTopDownMemory() {
        return topDown;
    }

    /** @return T of the last cycle, or null without a top-down map or before the first cycle */
    public TimedMap topDown() {
        return topDown == null ? null : (TimedMap) topDown.getI();
    }

    /** @return the decision-making codelet */
    public DecisionMakingCodelet getDecisionMaking() {
        return decisionMaking;
    }
}

package io.github.conaim.learning;

import java.util.EnumSet;
import java.util.Set;

/**
 * The built-in state encoders: the thesis's three modes (§7.5, SPEC §6) and attentional encoders
 * beyond the thesis, each a {@link StateEncoder.Factory}. {@link #beyondThesis()} tells them apart.
 * With the Pioneer's 8 sonars and τ = 5 the state counts are 5^8, 5^8, 5^9, 45, 225, 225, 125, 41 and 100.
 */
public enum StateMode implements NamedEncoder {
    /** The 8 salience values, min–max normalised (eq. 7.1): 5^8 states. */
    SALIENCE(false, EnumSet.of(StateEncoder.Input.SALIENCE)),
    /** The 8 normalised sonar readings: 5^8 states. */
    SONAR(false, EnumSet.of(StateEncoder.Input.SONAR)),
    /** The 8 salience digits plus a 9th: how many central sonars read ≤ 0.5: 5^9 states. */
    SALIENCE_SONAR(false, EnumSet.of(StateEncoder.Input.SALIENCE, StateEncoder.Input.SONAR)),
    /**
     * Beyond the thesis: the focus of attention, the winner's index (or none), crossed with the
     * clearance level ahead, the level of the nearest central sonar: (8 + 1) × 5 = 45 states.
     */
    FOCUS(true, EnumSet.of(StateEncoder.Input.WINNER, StateEncoder.Input.SONAR)),
    /** Beyond the thesis: {@link #FOCUS} crossed with the level of the winner's own sonar: 225 states. */
    FOCUS_WINNER_CLEARANCE(true, EnumSet.of(StateEncoder.Input.WINNER, StateEncoder.Input.SONAR)),
    /** Beyond the thesis: {@link #FOCUS} crossed with the absolute level of the winner's salience: 225 states. */
    FOCUS_SALIENCE(true, EnumSet.of(StateEncoder.Input.WINNER, StateEncoder.Input.SONAR,
            StateEncoder.Input.SALIENCE)),
    /**
     * Beyond the thesis, for any agent: the clearance levels left, ahead and right
     * ({@link CompactSonarEncoder.Layout#SECTORS}): τ³ = 125 states.
     */
    SONAR_SECTORS(true, EnumSet.of(StateEncoder.Input.SONAR)),
    /**
     * Beyond the thesis, for any agent: the nearest sonar's index × its clearance level, or nothing
     * in range ({@link CompactSonarEncoder.Layout#NEAREST}), the sonar's counterpart of {@link #FOCUS}:
     * 8 × 5 + 1 = 41 states.
     */
    SONAR_NEAREST(true, EnumSet.of(StateEncoder.Input.SONAR)),
    /**
     * Beyond the thesis: the sector (left, ahead, right, or none on a flat map) of the most salient
     * direction, that direction's clearance level and the clearance level ahead
     * ({@link SalientClearanceEncoder}): 4τ² = 100 states.
     */
    SALIENT_CLEARANCE(true, EnumSet.of(StateEncoder.Input.SALIENCE, StateEncoder.Input.SONAR));

    private final boolean beyondThesis;
    private final Set<StateEncoder.Input> inputs;

    StateMode(boolean beyondThesis, Set<StateEncoder.Input> inputs) {
        this.beyondThesis = beyondThesis;
        this.inputs = inputs;
    }

    /** @return whether the encoder goes beyond the thesis (the thesis has only the first three) */
    @Override
    public boolean beyondThesis() {
        return beyondThesis;
    }

    /** @return what the encoder reads (a copy) */
    public Set<StateEncoder.Input> inputs() {
        return EnumSet.copyOf(inputs);
    }

    /** @return whether the encoder needs the attention pathway (the salience map or the winner) */
    @Override
    public boolean needsAttention() {
        return inputs.contains(StateEncoder.Input.SALIENCE) || inputs.contains(StateEncoder.Input.WINNER);
    }

    /**
     * The number of states with {@code tau} levels and {@code sonarCount} sensors, without building
     * the encoder.
     *
     * @return the count, or {@link Long#MAX_VALUE} when it overflows a long
     */
    @Override
    public long stateCount(int tau, int sonarCount) {
        switch (this) {
            case FOCUS:
                return FocusEncoder.stateCount(FocusEncoder.Detail.NONE, sonarCount, tau);
            case FOCUS_WINNER_CLEARANCE:
                return FocusEncoder.stateCount(FocusEncoder.Detail.WINNER_CLEARANCE, sonarCount, tau);
            case FOCUS_SALIENCE:
                return FocusEncoder.stateCount(FocusEncoder.Detail.WINNER_SALIENCE, sonarCount, tau);
            case SONAR_SECTORS:
                return CompactSonarEncoder.stateCount(CompactSonarEncoder.Layout.SECTORS, sonarCount, tau);
            case SONAR_NEAREST:
                return CompactSonarEncoder.stateCount(CompactSonarEncoder.Layout.NEAREST, sonarCount, tau);
            case SALIENT_CLEARANCE:
                return SalientClearanceEncoder.stateCount(tau);
            default:
                return StateDiscretiser.stateCount(this, tau, sonarCount);
        }
    }

    @Override
    public StateEncoder create(StateEncoder.Shape shape) {
        switch (this) {
            case FOCUS:
                return new FocusEncoder(FocusEncoder.Detail.NONE, shape);
            case FOCUS_WINNER_CLEARANCE:
                return new FocusEncoder(FocusEncoder.Detail.WINNER_CLEARANCE, shape);
            case FOCUS_SALIENCE:
                return new FocusEncoder(FocusEncoder.Detail.WINNER_SALIENCE, shape);
            case SONAR_SECTORS:
                return new CompactSonarEncoder(CompactSonarEncoder.Layout.SECTORS, shape);
            case SONAR_NEAREST:
                return new CompactSonarEncoder(CompactSonarEncoder.Layout.NEAREST, shape);
            case SALIENT_CLEARANCE:
                return new SalientClearanceEncoder(shape);
            default:
                int n = shape.sonarCount();
                StateDiscretiser d = n == StateDiscretiser.DEFAULT_DIMENSION
                        ? new StateDiscretiser(this, shape.tau(), shape.lambda())
                        : new StateDiscretiser(this, shape.tau(), shape.lambda(), n, shape.centralFrom(),
                                shape.centralTo(), StateDiscretiser.DEFAULT_NEAR_THRESHOLD);
                return d.withSalienceScaling(shape.scaling());
        }
    }
}

package io.github.conaim.experiment.piaget;

import com.fasterxml.jackson.annotation.JsonCreator;
import com.fasterxml.jackson.annotation.JsonIgnore;
import com.fasterxml.jackson.annotation.JsonProperty;
import com.fasterxml.jackson.annotation.JsonPropertyOrder;
import io.github.conaim.agent.AgentSpec;
import io.github.conaim.learning.CstOptions;
import io.github.conaim.learning.LearnerSemantics;
import io.github.conaim.learning.StateDiscretiser;
import java.util.Objects;

/**
 * The learning and episode parameters of a Piagetian experiment run: the agent's
 * {@link AgentSpec.Learner} (the standard learner; its exploration's {@code epsilonStart} starts
 * training, which decays to its {@code epsilonEnd}) and the run's protocol values.
 *
 * <p>A stored run writes them flat, as {@code trainEpisodes}, {@code testEpisodes},
 * {@code episodeCycles}, {@code epsilonStart}, {@code alpha}, {@code gamma}, {@code tau},
 * {@code lambda} and {@code cyclePeriodMs} ({@link #of}); the other values of the learner are
 * SPEC §6's ({@link AgentSpec.Learner#THESIS}).
 *
 * @param learner        the Q-learner's parameters and exploration
 * @param trainEpisodes  training episodes of the learned agent
 * @param testEpisodes   greedy test episodes (and episodes of the random agent)
 * @param episodeCycles  cognitive cycles (actions) per episode
 * @param cyclePeriodMs  simulated ms per cycle (the scene's)
 */
@JsonPropertyOrder({"trainEpisodes", "testEpisodes", "episodeCycles", "epsilonStart", "alpha", "gamma", "tau", "lambda",
        "cyclePeriodMs"})
public record PiagetParameters(@JsonIgnore AgentSpec.Learner learner, int trainEpisodes, int testEpisodes,
        int episodeCycles, int cyclePeriodMs) {

    /** @throws IllegalArgumentException naming the parameter out of range */
    public PiagetParameters {
        Objects.requireNonNull(learner, "learner");
        if (trainEpisodes < 1 || testEpisodes < 1 || episodeCycles < 1 || cyclePeriodMs < 1) {
            throw new IllegalArgumentException("episodes, test episodes, cycles per episode and the cycle period must be"
                    + " positive, got " + trainEpisodes + ", " + testEpisodes + ", " + episodeCycles + ", "
                    + cyclePeriodMs);
        }
        if (!(learner.alpha() > 0)) {
            throw new IllegalArgumentException("epsilonStart and gamma must be in [0, 1], alpha in (0, 1]");
        }
    }

    /**
     * The parameters as a stored run writes them: the standard learner of SPEC §6 with these values.
     *
     * @throws IllegalArgumentException naming the parameter out of range
     */
    @JsonCreator
    public static PiagetParameters of(@JsonProperty("trainEpisodes") int trainEpisodes,
            @JsonProperty("testEpisodes") int testEpisodes, @JsonProperty("episodeCycles") int episodeCycles,
            @JsonProperty("epsilonStart") double epsilonStart, @JsonProperty("alpha") double alpha,
            @JsonProperty("gamma") double gamma, @JsonProperty("tau") int tau, @JsonProperty("lambda") double lambda,
            @JsonProperty("cyclePeriodMs") int cyclePeriodMs) {
        if (!(epsilonStart >= 0 && epsilonStart <= 1) || !(alpha > 0 && alpha <= 1) || !(gamma >= 0 && gamma <= 1)) {
            throw new IllegalArgumentException("epsilonStart and gamma must be in [0, 1], alpha in (0, 1]");
        }
        AgentSpec.Exploration thesis = AgentSpec.Exploration.THESIS;
        return new PiagetParameters(new AgentSpec.Learner(LearnerSemantics.STANDARD, CstOptions.DEFAULTS, alpha, gamma,
                tau, lambda, StateDiscretiser.SalienceScaling.MIN_MAX, new AgentSpec.Exploration(epsilonStart,
                        thesis.epsilonEnd(), thesis.testEpsilon())), trainEpisodes, testEpisodes, episodeCycles,
                cyclePeriodMs);
    }

    /** @return ε at the first training episode, the learner's */
    @JsonProperty("epsilonStart")
    public double epsilonStart() {
        return learner.exploration().epsilonStart();
    }

    /** @return the learning rate, the learner's */
    @JsonProperty("alpha")
    public double alpha() {
        return learner.alpha();
    }

    /** @return the discount, the learner's */
    @JsonProperty("gamma")
    public double gamma() {
        return learner.gamma();
    }

    /** @return the discretisation levels of eq. 7.1, the learner's */
    @JsonProperty("tau")
    public int tau() {
        return learner.tau();
    }

    /** @return the level width of eq. 7.1, the learner's */
    @JsonProperty("lambda")
    public double lambda() {
        return learner.lambda();
    }

    /** @return these parameters with other episode counts */
    public PiagetParameters withEpisodes(int train, int test) {
        return new PiagetParameters(learner, train, test, episodeCycles, cyclePeriodMs);
    }
}

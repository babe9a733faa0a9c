package io.github.conaim.experiment;

import static io.github.conaim.experiment.ExperimentConfigChecks.bad;
import static io.github.conaim.experiment.ExperimentConfigChecks.count;

import io.github.conaim.core.Mind;
import io.github.conaim.core.io.Range;
import io.github.conaim.sim.PioneerWorld;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.WorldSettings;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The protocol of a learning run (SPEC §6, thesis §7.5): how long it trains and tests, how often it
 * checkpoints, how its curves are windowed, where episodes start and how long a cycle of the
 * world is. The agent's own parameters are an {@link io.github.conaim.agent.AgentSpec}'s.
 *
 * <p>Every component is checked on construction; an error names the {@code config.json} field
 * and the value ({@code field 'episodes' must not be negative, got -3}), which a reader of a file
 * prefixes with the file.
 *
 * @param episodes          training episodes (§7.5: 1000); 0 tests an untrained agent
 * @param maxActions        most actions per training episode (§7.5: 700)
 * @param testRuns          test runs after training (SPEC §6: 3); 0 allowed
 * @param testMaxActions    most actions per test run (SPEC §6: 3000)
 * @param testLearning      whether the table keeps learning during the test runs (SPEC §6
 *                          resolution: false, frozen)
 * @param checkpointEvery   training episodes between checkpoints
 * @param windowSize        episodes per window in the mean ± std reports and plots
 * @param minStartClearance smallest distance from a random start pose to the nearest laser hit, m:
 *                          the world applies {@link PioneerWorld#START_CLEARANCE} and takes no other
 *                          value yet, so only that one is valid
 * @param cyclePeriodMs     simulated milliseconds per cognitive cycle (one action per cycle; SPEC
 *                          §1: 100): a run sets it on its scene's world ({@link #runScene}); the body
 *                          that world simulates steps that period, and the agent's mind takes it
 *                          from the body
 */
public record Protocol(int episodes, int maxActions, int testRuns, int testMaxActions, boolean testLearning,
        int checkpointEvery, int windowSize, double minStartClearance, int cyclePeriodMs) {

    private static final Logger LOG = LoggerFactory.getLogger(Protocol.class);

    /** SPEC §6 and thesis §7.5: 1000 episodes of at most 700 actions, 3 frozen tests of 3000, 100 ms cycles. */
    public static final Protocol THESIS = new Protocol(1000, 700, 3, 3000, false, 50, 50, PioneerWorld.START_CLEARANCE,
            Mind.DEFAULT_CYCLE_PERIOD_MS);

    /** @throws IllegalArgumentException naming the {@code config.json} field and the value out of range */
    public Protocol {
        require(count("episodes", episodes, true, Range.EPISODES));
        require(count("maxActions", maxActions, false, Range.COUNT));
        require(count("testRuns", testRuns, true, Range.TEST_RUNS));
        require(count("testMaxActions", testMaxActions, false, Range.COUNT));
        require(count("cyclePeriodMs", cyclePeriodMs, false, Range.CYCLE_PERIOD_MS));
        require(count("checkpointEvery", checkpointEvery, false, Range.COUNT));
        require(count("windowSize", windowSize, false, Range.COUNT));
        if (Double.compare(minStartClearance, PioneerWorld.START_CLEARANCE) != 0) {
            // the field is kept so that stored configurations say what was used
            require(bad("minStartClearance", minStartClearance, "must be " + PioneerWorld.START_CLEARANCE
                    + " (the world's fixed start clearance; other values are not supported yet)"));
        }
    }

    private static void require(String problem) {
        if (problem != null) {
            throw new IllegalArgumentException(problem);
        }
    }

    /**
     * The scene as a run of this protocol simulates it: one cycle of the world is
     * {@link #cyclePeriodMs()} (the scene's sub-step count and noise are kept). Without this the
     * mind's clock, which times the attentional course, and the physics would disagree.
     *
     * @return {@code scene}, or a copy with this cycle period
     * @throws IllegalArgumentException naming this field if the scene's sub-steps would be too long
     */
    public Scene runScene(Scene scene) {
        WorldSettings w = scene.world();
        if (w.cyclePeriodMs() == cyclePeriodMs) {
            return scene;
        }
        LOG.info("{}: a cycle of the world is {} ms, as in the parameters (the scene says {} ms)", scene.name(),
                cyclePeriodMs, w.cyclePeriodMs());
        String steps = WorldSettings.subStepProblem(cyclePeriodMs, w.subSteps());
        if (steps != null) {
            throw new IllegalArgumentException("parameters: field 'cyclePeriodMs' with scene " + scene.name() + ": "
                    + steps);
        }
        return scene.withCyclePeriodMs(cyclePeriodMs);
    }
}

package io.github.conaim.agent;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.CstOptions;
import io.github.conaim.learning.CstQLearning;
import io.github.conaim.learning.LearnerCodelet;
import io.github.conaim.learning.LearnerSemantics;
import io.github.conaim.learning.LinearEpsilonSchedule;
import io.github.conaim.learning.QLearning;
import io.github.conaim.learning.StateMode;
import io.github.conaim.sim.SimOutsideCommunication;
import io.github.conaim.sim.scene.SceneLoader;
import org.junit.jupiter.api.Test;

/** The learner's ε comes from the spec's {@link AgentSpec.Exploration}, through the built agent. */
class ExplorationTest {

    private static LearningAgent agent(AgentSpec.Learner learner) {
        AgentSpec spec = AgentSpec.thesis(false, StateMode.SONAR, ActionSet.NON_ATTENTIVE).withLearner(learner);
        return LearningAgent.build(spec, SimOutsideCommunication.of(new SceneLoader().loadStandard("static")), 1L);
    }

    @Test
    void theThesisExplorationIsSpecSix() {
        assertEquals(new AgentSpec.Exploration(0.95, 0.0, 0.0), AgentSpec.Exploration.THESIS);
        assertEquals(AgentSpec.Exploration.THESIS, AgentSpec.Learner.THESIS.exploration());
        assertEquals(LinearEpsilonSchedule.DEFAULT_START, AgentSpec.Exploration.THESIS.epsilonStart());
        assertEquals(QLearning.DEFAULT_EPSILON, AgentSpec.Exploration.THESIS.epsilonStart());
    }

    @Test
    void theSpecsScheduleReachesTheLearner() {
        AgentSpec.Exploration e = new AgentSpec.Exploration(0.6, 0.1, 0.25);
        LearningAgent agent = agent(AgentSpec.Learner.THESIS.withExploration(e));
        LearnerCodelet learner = agent.learner();
        assertEquals(QLearning.DEFAULT_EPSILON, learner.getLearner().getEpsilon(), "before any schedule");
        agent.exploreForTraining(5);
        learner.beginEpisode(0);
        assertEquals(0.6, learner.getLearner().getEpsilon(), "the first training episode");
        learner.beginEpisode(2);
        assertEquals(0.35, learner.getLearner().getEpsilon(), 1e-12, "halfway");
        learner.beginEpisode(4);
        assertEquals(0.1, learner.getLearner().getEpsilon(), "the last training episode");
        agent.exploreForTesting();
        learner.beginEpisode(5);
        assertEquals(0.25, learner.getLearner().getEpsilon(), "a test episode");
    }

    @Test
    void noTrainingEpisodeLeavesEpsilonAlone() {
        LearningAgent agent = agent(AgentSpec.Learner.THESIS.withExploration(new AgentSpec.Exploration(0.3, 0.2, 0)));
        agent.exploreForTraining(0);
        agent.learner().beginEpisode(0);
        assertEquals(QLearning.DEFAULT_EPSILON, agent.learner().getLearner().getEpsilon());
        assertThrows(IllegalArgumentException.class, () -> agent.exploreForTraining(-1));
    }

    @Test
    void theCstLearnerMapsTheTrainingValueByItsOptionsAndTheTestValueAsAProbability() {
        CstOptions straight = CstOptions.DEFAULTS.withEMeaning(CstOptions.EMeaning.GREEDY_IS_EPSILON);
        LearningAgent agent = agent(AgentSpec.Learner.THESIS.withSemantics(LearnerSemantics.CST, straight)
                .withExploration(new AgentSpec.Exploration(0.8, 0.2, 0.1)));
        CstQLearning q = (CstQLearning) agent.q();
        agent.exploreForTraining(3);
        agent.learner().beginEpisode(0);
        assertEquals(0.8, q.getE(), "e = the schedule's value");
        agent.learner().beginEpisode(2);
        assertEquals(0.2, q.getE());
        agent.exploreForTesting();
        agent.learner().beginEpisode(3);
        assertEquals(0.1, q.getEpsilon(), 1e-12, "a test ε is the probability of a random action");
    }

    @Test
    void aBadScheduleIsRefusedNamingTheField() {
        assertRefused("epsilonStart", () -> new AgentSpec.Exploration(1.5, 0, 0));
        assertRefused("epsilonStart", () -> new AgentSpec.Exploration(Double.NaN, 0, 0));
        assertRefused("epsilonStart", () -> new AgentSpec.Exploration(-0.1, 0, 0));
        assertRefused("epsilonEnd", () -> new AgentSpec.Exploration(0.5, Double.NaN, 0));
        assertRefused("epsilonEnd", () -> new AgentSpec.Exploration(0.5, 2, 0));
        assertRefused("testEpsilon", () -> new AgentSpec.Exploration(0.5, 0, Double.NaN));
        assertRefused("testEpsilon", () -> AgentSpec.Exploration.THESIS.withTestEpsilon(-1));
        assertThrows(NullPointerException.class, () -> AgentSpec.Learner.THESIS.withExploration(null));
    }

    private static void assertRefused(String field, Runnable make) {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, make::run);
        assertTrue(e.getMessage().startsWith(field + " must be in [0, 1]"), e.getMessage());
    }
}

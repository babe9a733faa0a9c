package io.github.conaim.experiment.gym;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.agent.EnvSpec;
import io.github.conaim.agent.Environment;
import io.github.conaim.agent.LearningAgent;
import io.github.conaim.agent.VectorEnvironment;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.Experiments;
import io.github.conaim.experiment.Profile;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.StateMode;
import io.github.conaim.sim.SimOutsideCommunication;
import java.util.List;
import org.junit.jupiter.api.Test;

class EnvironmentsTest {

    @Test
    void anIdMakesWhatARunOfThatConfigurationTrainsOn() {
        Environment made = Environments.make("exp02-FOCUS", Profile.THESIS);
        EnvSpec spec = made.envSpec();
        assertEquals("EXP02-focus", spec.id());
        assertEquals("THESIS", spec.profile());
        assertEquals(700, spec.maxEpisodeSteps());
        assertEquals(700, made.maxActions());
        assertEquals("EXP02", spec.metadata().get("experiment"));
        assertEquals("focus", spec.metadata().get("mode"));
        assertEquals(false, spec.metadata().get("thesis"));
        assertEquals(List.of("rgb_array"), spec.metadata().get("render_modes"));

        // the six lines the registry replaces
        Configuration c = new Configuration(Experiment.EXP02, StateMode.FOCUS);
        ExperimentConfig params = Profile.THESIS.config();
        Environment byHand = LearningAgent.builder(params.agentSpec(c),
                SimOutsideCommunication.of(params.protocol().runScene(Experiment.EXP02.loadScene())))
                .buildEnvironment(params.protocol().maxActions());
        assertEquals(byHand.observationSpace(), made.observationSpace());
        assertEquals(byHand.reset(3L), made.reset(3L));
        for (int t = 0; t < 30; t++) {
            int a = t % made.actionSpace().size();
            assertEquals(byHand.step(a), made.step(a), "step " + t);
        }
    }

    @Test
    void withoutAProfileTheDefaultOne() {
        assertEquals(Profile.DEFAULT.name(), Environments.make("EXP01-sonar").envSpec().profile());
    }

    @Test
    void anUnknownIdListsTheKnownOnes() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> Environments.make("EXP07-focus"));
        assertTrue(e.getMessage().startsWith("unknown environment id 'EXP07-focus'; known: EXP01-sonar, "), e.getMessage());
        assertTrue(e.getMessage().contains("EXP02-focus"), e.getMessage());
        assertTrue(e.getMessage().contains("EXP06-salience-sonar"), e.getMessage());
    }

    @Test
    void theIdsAreTheThesisFourteenThenTheEncodersBeyondIt() {
        List<String> ids = Environments.thesis().ids();
        List<String> all = Configuration.allWithBeyondThesis().stream().map(Configuration::slug).toList();
        assertEquals(all, ids);
        assertTrue(ids.containsAll(Configuration.all().stream().map(Configuration::slug).toList()));
    }

    @Test
    void oneOwnExperimentIsMadeByNameFromItsCatalogue() {
        Experiment mine = Experiment.builder("MINE").scene("dynamic").attentive(false).modes(StateMode.SONAR)
                .actions(ActionSet.NON_ATTENTIVE).build();
        Environments registry = Environments.of(Experiments.thesis().with(mine));
        Environment env = registry.environment("mine-sonar", Profile.SPEC);
        assertEquals("MINE-sonar", env.envSpec().id());
        assertEquals("dynamic", env.envSpec().metadata().get("scene"));
        assertTrue(env.observationSpace().contains(env.reset(1L).observation()));
        assertThrows(IllegalArgumentException.class, () -> Environments.make("MINE-sonar"));
    }

    @Test
    void makeVectorGivesNEnvironmentsOfOneId() {
        try (VectorEnvironment v = Environments.makeVector("EXP01-sonar", 2)) {
            assertEquals(2, v.size());
            assertEquals(2, v.reset(5L).observations().size());
        }
    }
}

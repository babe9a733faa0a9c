package io.github.conaim.experiment.study;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.Profile;
import io.github.conaim.learning.StateMode;
import io.github.conaim.sim.scene.SceneLoader;
import java.util.List;
import java.util.Map;
import java.util.stream.Collectors;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The state-information probe end to end at small scale (one seed, 60 training and 30 held-out
 * episodes of CST's sticky random policy in the static scene, the spec profile): the finding of
 * docs/state-information.md — the thesis's min–max salience state tells almost nothing about a
 * collision within 5 actions, while every state holding the clearance ahead tells it well, with
 * the attentional focus or without it — holds there too.
 */
class StateProbeTest {

    static Map<String, StateInformation.Result> bySeed1;

    @BeforeAll
    static void probe() {
        StateProbe p = new StateProbe(new Configuration(Experiment.EXP02, StateMode.SALIENCE), Profile.SPEC.config(),
                new SceneLoader().loadStandard("static"), StateProbe.Policy.STICKY, 5);
        StateProbe.Report r = p.run(List.of(1L), 60, 30);
        bySeed1 = r.rows().stream().collect(Collectors.toMap(row -> row.probed().name(), row -> row.perSeed().get(0)));
        assertEquals(1, r.steps().size());
        assertTrue(r.collisionRate().get(0) > 0.5, "the sticky random policy collides: " + r.collisionRate());
    }

    private static double auc(String name) {
        return bySeed1.get(name).auc();
    }

    @Test
    void theMinMaxSalienceStateCarriesLittleCollisionInformation() {
        assertTrue(auc("salience") < 0.65, "salience AUC " + auc("salience"));
    }

    @Test
    void statesWithTheClearanceAheadCarryIt() {
        for (String name : List.of("focus", "sonar sectors", "nearest sonar", "clearance ahead alone")) {
            assertTrue(auc(name) > 0.85, name + " AUC " + auc(name));
            assertTrue(auc(name) > auc("salience") + 0.2, name + " against salience");
        }
        assertTrue(auc("winner alone") < 0.65, "the winner alone: " + auc("winner alone"));
    }

    @Test
    void compactStatesAreAllVisitedAndSeenAgainHeldOut() {
        StateInformation.Result nearest = bySeed1.get("nearest sonar");
        assertTrue(nearest.distinctStates() <= 41 && nearest.distinctStates() >= 20, "visited " + nearest.distinctStates());
        assertTrue(nearest.unseenShare() < 0.01, "unseen " + nearest.unseenShare());
        assertTrue(bySeed1.get("salience").unseenShare() > 0.1, "5^8 states: many held-out steps meet new ones");
    }

    @Test
    void aNonAttentiveConfigurationIsRefused() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> new StateProbe(
                new Configuration(Experiment.EXP01, StateMode.SONAR_NEAREST), Profile.SPEC.config(),
                new SceneLoader().loadStandard("static"), StateProbe.Policy.STICKY, 5));
        assertEquals("EXP01-sonar-nearest has no attention pathway to probe", e.getMessage());
    }
}

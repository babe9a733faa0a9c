package io.github.conaim.experiment.study;

import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.Profile;
import io.github.conaim.learning.StateMode;
import io.github.conaim.sim.scene.SceneLoader;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;

/**
 * H3 of docs/thesis-code-protocol.md at small scale (one seed, 30 training and 15 held-out
 * episodes): with the group's code's F1 (N/count) and IOR constants (τS 1 ms, τM 20 ms, σ 500)
 * the thesis's min–max salience state tells more about a collision within 5 actions than under
 * SPEC's, as the full probe of docs/reproduction-notes.md found (0.77 against 0.50 on seeds 1–3).
 */
class StateProbeThesisCodeTest {

    private static double salienceAuc(ExperimentConfig params) {
        StateProbe p = new StateProbe(new Configuration(Experiment.EXP02, StateMode.SALIENCE), params,
                new SceneLoader().loadStandard("static"), StateProbe.Policy.STICKY, 5);
        return p.run(List.of(1L), 30, 15).rows().stream().filter(r -> r.probed().name().equals("salience"))
                .findFirst().orElseThrow().perSeed().get(0).auc();
    }

    @Test
    void theCodesF1AndIorGiveTheSalienceStateCollisionInformation() {
        double spec = salienceAuc(Profile.SPEC.config());
        double code = salienceAuc(Profile.SPEC.config().with(Map.of("directionScore", "CODE_RARITY", "iorTauSMs", 1.0,
                "iorTauMMs", 20.0, "iorSigma", 500.0), "the code's F1 and IOR"));
        assertTrue(code > 0.6 && code > spec + 0.1, "salience AUC: the code's " + code + ", SPEC's " + spec);
    }
}

package io.github.conaim.experiment.thesis;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.results.SyntheticRuns;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.StateMode;
import java.util.List;
import org.junit.jupiter.api.Test;

class ThesisMeasureTest {

    private static ThesisMeasure of(Experiment e, StateMode m) {
        return ThesisMeasure.of(new Configuration(e, m)).orElseThrow();
    }

    @Test
    void attentiveConfigurationsCountTheirRotateAction() {
        ThesisMeasure m = of(Experiment.EXP02, StateMode.SALIENCE);
        assertEquals(List.of(Action.ROTATE_TOWARDS_WINNER), m.actions());
        assertEquals(1692.66, m.thesisValue());
        ThesisMeasure away = of(Experiment.EXP06, StateMode.SALIENCE_SONAR);
        assertEquals(List.of(Action.ROTATE_AWAY_FROM_WINNER), away.actions());
        assertEquals("SALIENCE_SONAR", away.column());
        assertEquals(122.3, away.thesisValue());
    }

    @Test
    void theNonAttentiveColumnCountsBothTurns() {
        ThesisMeasure m = of(Experiment.EXP04, StateMode.SONAR);
        assertEquals("NON_ATTENTIVE", m.column());
        assertEquals("TURN_LEFT+TURN_RIGHT", m.label());
        assertEquals(125.6, m.thesisValue());
        ThesisMeasure e1 = of(Experiment.EXP01, StateMode.SONAR);
        double measured = e1.measured(SyntheticRuns.run(e1.configuration(), 1, 3,
                new int[][] {{9, 2, 3, 1}, {9, 4, 5, 1}}));
        assertEquals((2 + 3 + 4 + 5) / 2.0, measured, 1e-12);
    }

    @Test
    void everyConfigurationHasAThesisValue() {
        for (Configuration c : Configuration.all()) {
            assertTrue(ThesisMeasure.of(c).isPresent(), c.toString());
        }
    }
}

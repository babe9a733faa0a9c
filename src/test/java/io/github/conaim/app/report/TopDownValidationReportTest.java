package io.github.conaim.app.report;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.attention.Winner;
import io.github.conaim.experiment.validation.TopDownValidation;
import io.github.conaim.sensory.pioneer.DirectionScore;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneLoader;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The top-down validation of docs/validation.md, measured: (a) with no salient stimulus the winner
 * follows the goal; (b) with a salient stimulus bottom-up wins unless the top-down weight is
 * raised past the stimulus's margin; and the report shows both, with its figures.
 */
class TopDownValidationReportTest {

    private static final Scene SCENE = new SceneLoader().loadStandard("validation");
    private static TopDownValidation v;

    @BeforeAll
    static void run() {
        v = TopDownValidation.run(SCENE, 10, 0);
    }

    @Test
    void withoutAStimulusTheWinnerFollowsTheGoal() {
        TopDownValidation.GoalRun off = v.goalRuns().get(1);
        assertEquals(false, off.ior());
        int cycles = (int) (TopDownValidation.GOAL_SEQUENCE.size() * TopDownValidation.GOAL_HOLD_MS / 100);
        assertEquals(cycles, off.cycles().size());
        assertEquals(cycles, off.atGoal(), "without IOR the winner is the goal in every cycle");
        assertEquals(0, off.lagCycles());
        // one winner per goal; the goal at direction 0 is bottom-up's own tie-break, so not caused by the goal
        assertEquals(TopDownValidation.GOAL_SEQUENCE.size(), off.recorded());
        assertEquals(TopDownValidation.GOAL_SEQUENCE.size() - 1, off.endogenous());
        TopDownValidation.GoalRun on = v.goalRuns().get(0);
        assertTrue(on.ior());
        assertTrue(on.atGoal() > cycles / 2 && on.atGoal() < cycles,
                "with IOR the goal's winner is inhibited after its course, then wins again: " + on.atGoal());
        assertEquals(0, on.lagCycles(), "each new goal wins the cycle it is written");
    }

    @Test
    void withAStimulusBottomUpWinsUnlessTheWeightPassesTheMargin() {
        for (TopDownValidation.Point p : v.fixedSweep(false)) {
            boolean goalWins = p.weight() > TopDownValidation.MARGIN;
            assertEquals(goalWins ? Winner.Origin.ENDOGENOUS : Winner.Origin.EXOGENOUS, p.first(), "w " + p.weight());
            assertEquals(goalWins ? p.cycles() : 0, p.atGoal(), "w " + p.weight());
            assertEquals(goalWins ? 0 : p.cycles(), p.atStimulus(), "w " + p.weight());
        }
        List<TopDownValidation.Point> on = v.fixedSweep(true);
        assertEquals(0, on.get(0).endogenous(), "w = 0: no winner is the goal's");
        for (int i = 1; i < on.size(); i++) {
            assertTrue(on.get(i).atGoal() >= on.get(i - 1).atGoal() - 30, "the goal's share grows with w: " + i);
        }
        assertTrue(on.get(on.size() - 1).atGoalShare() > 0.9);
        TopDownValidation.Point scene0 = v.sceneSweep().get(0);
        assertEquals(0.0, scene0.weight());
        assertEquals(0, scene0.endogenous(), "the scene without top-down weight: every winner bottom-up");
        TopDownValidation.Point sceneMax = v.sceneSweep().get(v.sceneSweep().size() - 1);
        assertTrue(sceneMax.atGoalShare() > scene0.atGoalShare());
    }

    @Test
    void theValidationReportHasTheTopDownSectionItsTablesAndFigures(@TempDir Path dir) throws IOException {
        ValidationReport r = ValidationReport.run(SCENE, 3, List.of(DirectionScore.AGREEMENT), 0);
        List<Path> pngs = r.write(dir);
        for (String f : List.of("topdown-goal.png", "topdown-weight.png")) {
            assertTrue(pngs.contains(dir.resolve(f)), f + " in " + pngs);
            assertTrue(Files.size(dir.resolve(f)) > 10_000, f);
            assertTrue(Files.isRegularFile(Figures.svgOf(dir.resolve(f))), f);
        }
        String md = r.markdown("validation/", "scripts/conaim validate");
        assertTrue(md.contains("## The top-down map (beyond the thesis)"), md);
        assertTrue(md.contains("| IOR off (control) | 480 | 480 (100.0%) | 0 | 8 | 7 (87.5%) |"), md);
        assertTrue(md.contains("| 1.0 | ENDOGENOUS | 100.0% / 0.0% | ENDOGENOUS |"), md);
        assertTrue(md.contains("| 0.9 | EXOGENOUS | 0.0% / 100.0% | EXOGENOUS |"), md);
        assertTrue(md.contains("(validation/topdown-weight.png)"), md);
        assertTrue(md.indexOf("## The top-down map") < md.indexOf("## Files"));
        assertTrue(r.summaryJson().contains("\"topDown\""));
    }
}

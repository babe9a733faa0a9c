package io.github.conaim.experiment.validation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.validation.ValidationExperiment.Result;
import io.github.conaim.experiment.validation.ValidationExperiment.Settings;
import io.github.conaim.experiment.validation.ValidationSample.MapKind;
import io.github.conaim.piaget.design.CriterionResult;
import io.github.conaim.piaget.design.Evaluation;
import io.github.conaim.piaget.design.ThesisDesigns;
import io.github.conaim.robot.Pose;
import io.github.conaim.sensory.pioneer.DirectionScore;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneLoader;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The §6.6 validation in the validation scene, end to end. */
class ValidationExperimentTest {

    private static final Scene SCENE = new SceneLoader().loadStandard("validation");

    private static Result run(double seconds, DirectionScore score, boolean ior) {
        return new ValidationExperiment(SCENE, Settings.of(seconds, score).withIor(ior)).run();
    }

    @Test
    void sameSettingsGiveTheSameRunBitForBit() {
        Result a = run(20, DirectionScore.RARITY, true);
        Result b = run(20, DirectionScore.RARITY, true);
        assertEquals(a.trace(), b.trace());
        assertEquals(a.recorded(), b.recorded());
        assertEquals(a.metrics().switches(), b.metrics().switches());
        assertEquals(200, a.trace().size()); // 20 s of 100 ms cycles
    }

    @Test
    void thePathwayProducesEveryMapAndWinnersAtSeveralIndices() {
        Result r = run(40, DirectionScore.AGREEMENT, true);
        ValidationMetrics m = r.metrics();
        assertEquals(1.0, m.cyclesWithAllMapsFraction());
        // L(t) = C(t) ⊙ M(t−1) exactly: the salience codelet multiplies the same doubles
        assertEquals(0.0, m.salienceProductErrorMax());
        assertEquals(0.0, m.initialDeviationMax());
        assertTrue(m.recordedWinners() > 1, "winners recorded: " + m.recordedWinners());
        assertTrue(m.distinctIndices() >= 2);
        assertTrue(m.inhibitedCycles() > 0);
        // the first cycle has no t−1: F1 is all zeros there (SPEC §4)
        for (int i = 0; i < 8; i++) {
            assertEquals(0.0, r.trace().get(0).value(MapKind.DIRECTION, i));
        }
        // times are the mind's clock: 0, 100, 200 ...
        for (int k = 0; k < r.trace().size(); k++) {
            assertEquals(100L * k, r.trace().get(k).tMs());
        }
        // a recorded winner is one whose index differs from the previous recorded one
        // (or, the same index again, once the previous one's whole course is over and the list is empty)
        long course = r.settings().attention().ior().courseMs();
        for (int k = 1; k < r.recorded().size(); k++) {
            var prev = r.recorded().get(k - 1);
            var next = r.recorded().get(k);
            assertTrue(next.index() != prev.index() || next.firingTime() - prev.firingTime() > course, next.toString());
        }
        List<Long> flagged = r.trace().stream().filter(ValidationSample::recorded).map(ValidationSample::tMs).toList();
        assertEquals(r.recorded().stream().map(w -> w.firingTime()).toList(), flagged);
        Evaluation e = ThesisDesigns.validation().evaluate(m.designMetrics());
        assertTrue(e.passed(), e.results().toString());
    }

    @Test
    void withoutIorTheWinnerSwitchesLessAndMStaysOne() {
        for (DirectionScore score : DirectionScore.values()) {
            Result on = run(60, score, true);
            Result off = run(60, score, false);
            assertTrue(off.metrics().switches() < on.metrics().switches(),
                    score + ": " + off.metrics().switches() + " switches without IOR, " + on.metrics().switches() + " with");
            for (ValidationSample s : off.trace()) {
                for (int i = 0; i < 8; i++) {
                    assertEquals(1.0, s.value(MapKind.ATTENTIONAL, i));
                    assertEquals(s.value(MapKind.COMBINED, i), s.value(MapKind.SALIENCE, i));
                }
            }
            assertEquals(0, off.metrics().inhibitedCycles());
            // the control fails exactly the IOR criterion of the design and passes the rest
            Evaluation e = ThesisDesigns.validation().evaluate(off.metrics().designMetrics());
            List<String> failed = new ArrayList<>();
            e.results().stream().filter(c -> !c.passed()).forEach(c -> failed.add(c.criterion().name()));
            assertEquals(List.of("inhibition of return"), failed, score.name());
            assertTrue(e.results().stream().anyMatch(c -> c.outcome() == CriterionResult.Outcome.FAIL));
        }
    }

    @Test
    void theAttentiveRobotStandsStillAndTheBraitenbergRobotMoves() {
        Pose start = SCENE.attentive().pose().orElseThrow();
        List<Pose> self = new ArrayList<>();
        Result r = new ValidationExperiment(SCENE, Settings.of(20, DirectionScore.RARITY))
                .run((world, s) -> self.add(world.attentive().pose()));
        for (Pose p : self) {
            assertEquals(start.x(), p.x(), 1e-12);
            assertEquals(start.y(), p.y(), 1e-12);
            assertEquals(start.yaw(), p.yaw(), 1e-12);
        }
        Pose first = r.trace().get(0).robot();
        Pose last = r.trace().get(r.trace().size() - 1).robot();
        assertTrue(Math.hypot(last.x() - first.x(), last.y() - first.y()) > 0.5, "the wanderer moved");
        // at t = 0 the wanderer is at (0, 1.5), dead ahead of the robot facing +y: bearing 0, index 3
        ValidationSample s0 = r.trace().get(0);
        assertEquals(0.0, s0.robotBearing(), 1e-12);
        assertEquals(1.5, s0.robotDistance(), 1e-12);
        assertEquals(3, s0.robotIndex());
    }

    @Test
    void settingsRejectANonPositiveDuration() {
        IllegalArgumentException e = org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class,
                () -> Settings.of(0, DirectionScore.RARITY));
        assertTrue(e.getMessage().contains("seconds"), e.getMessage());
        assertFalse(Settings.of(1, DirectionScore.RARITY).withIor(false).ior());
        assertEquals("rarity-no-ior", Settings.of(1, DirectionScore.RARITY).withIor(false).slug());
    }

    @Test
    void withoutABraitenbergRobotNoWinnerPointsAtOne() {
        io.github.conaim.sim.scene.Scene alone = new SceneLoader().loadStandard("static");
        // the static scene's attentive robot has no pose: a start is drawn with the seed; nothing else moves
        Result r = new ValidationExperiment(alone, Settings.of(5, DirectionScore.AGREEMENT)).run();
        assertEquals(50, r.trace().size());
        assertEquals(0, r.metrics().robotInViewCycles());
        assertEquals(0, r.metrics().winnerAtRobotCycles());
        assertTrue(r.trace().stream().allMatch(x -> x.robot() == null && x.robotIndex() == -1));
        String csv = io.github.conaim.app.report.ValidationReport.csv(r);
        long header = csv.lines().findFirst().orElseThrow().chars().filter(c -> c == ',').count();
        assertTrue(csv.lines().allMatch(l -> l.chars().filter(c -> c == ',').count() == header));
    }
}

package io.github.conaim.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.conaim.robot.Pose;
import java.util.List;
import org.junit.jupiter.api.Test;

class EpisodeTrackerTest {

    @Test
    void aStraightMetreInTenthsCrossesFiveCells() {
        EpisodeTracker t = new EpisodeTracker(true);
        for (int i = 1; i <= 11; i++) {
            t.pose(new Pose(i / 10.0, 0.1, 0)); // x = 0.1 .. 1.1, exact decimals
        }
        assertEquals(1.0, t.distance(), 1e-12);
        // 0.25 m cells along x: 0.1 0.2 -> 0; 0.3 0.4 -> 1; 0.5 0.6 0.7 -> 2; 0.8 0.9 -> 3; 1.0 1.1 -> 4; all in row 0
        assertEquals(5, t.areaCells());
        assertEquals(11, t.trajectory().size());
        assertEquals(new Pose(1.1, 0.1, 0), t.trajectory().get(10));
    }

    @Test
    void aDiagonalStepIsItsHypotenuse() {
        EpisodeTracker t = new EpisodeTracker(false);
        t.pose(new Pose(0.1, 0.1, 0));
        t.pose(new Pose(0.4, 0.5, 1)); // 3-4-5: 0.5 m, from cell (0, 0) to cell (1, 2)
        assertEquals(0.5, t.distance(), 1e-12);
        assertEquals(2, t.areaCells());
        assertEquals(List.of(), t.trajectory());
    }

    @Test
    void goingBackCountsTheDistanceButNotTheCellsTwice() {
        EpisodeTracker t = new EpisodeTracker(false);
        t.pose(new Pose(0.1, 0.1, 0));
        t.pose(new Pose(0.6, 0.1, 0));
        t.pose(new Pose(0.1, 0.1, 0));
        assertEquals(1.0, t.distance(), 1e-12);
        assertEquals(2, t.areaCells()); // cells (0, 0) and (2, 0)
    }

    @Test
    void cellsOnBothSidesOfZeroAreDistinct() {
        EpisodeTracker t = new EpisodeTracker(false);
        // floor(-0.1 / 0.25) = -1: the cells (-1, 0), (0, -1), (-1, -1) and (0, 0) are four cells
        t.pose(new Pose(-0.1, 0.1, 0));
        t.pose(new Pose(0.1, -0.1, 0));
        t.pose(new Pose(-0.1, -0.1, 0));
        t.pose(new Pose(0.1, 0.1, 0));
        assertEquals(4, t.areaCells());
        assertEquals(2 * Math.hypot(0.2, 0.2) + 0.2, t.distance(), 1e-12); // diagonal, left, diagonal
    }

    @Test
    void statesAreCountedOnceAndNegativeOnesIgnored() {
        EpisodeTracker t = new EpisodeTracker(false);
        for (int s : new int[] {3, 3, 7, -1, 0, 7}) {
            t.state(s);
        }
        assertEquals(3, t.visitedStates());
    }
}

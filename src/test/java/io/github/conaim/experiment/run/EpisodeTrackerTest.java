package io.github.conaim.experiment.run;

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

    @Test
    void manyStatesAndCellsAreCountedOnceEach() {
        EpisodeTracker t = new EpisodeTracker(false);
        // 5000 distinct states, each seen three times, in an order that mixes old and new ones
        for (int round = 0; round < 3; round++) {
            for (int s = 0; s < 5000; s++) {
                t.state((s * 7919 + round) % 5000);
            }
        }
        assertEquals(5000, t.visitedStates());
        // a 40 x 40 grid of cell centres, walked twice: 1600 cells, on both sides of zero
        for (int pass = 0; pass < 2; pass++) {
            for (int i = 0; i < 40; i++) {
                for (int j = 0; j < 40; j++) {
                    t.pose(new Pose((i - 20) * 0.25 + 0.125, (j - 20) * 0.25 + 0.125, 0));
                }
            }
        }
        assertEquals(1600, t.areaCells());
    }
}

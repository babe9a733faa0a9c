package io.github.conaim.learning;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

class LinearEpsilonScheduleTest {

    @Test
    void thesisScheduleRunsFrom095AtTheFirstEpisodeToZeroAtTheLast() {
        LinearEpsilonSchedule s = LinearEpsilonSchedule.thesis(1000);
        assertEquals(0.95, s.epsilon(0));
        assertEquals(0.0, s.epsilon(999));
        // episode 333 of 0..999: 0.95 · (1 − 333/999) = 0.95 · 2/3
        assertEquals(0.95 * 2.0 / 3.0, s.epsilon(333), 1e-12);
    }

    @Test
    void midpointIsHalfWay() {
        LinearEpsilonSchedule s = LinearEpsilonSchedule.thesis(11);
        assertEquals(0.475, s.epsilon(5), 1e-15);
        assertEquals(0.95 * 0.9, s.epsilon(1), 1e-15);
        assertEquals(0.095, s.epsilon(9), 1e-15);
    }

    @Test
    void decreasesMonotonically() {
        LinearEpsilonSchedule s = LinearEpsilonSchedule.thesis(1000);
        for (int k = 1; k < 1000; k++) {
            assertEquals(true, s.epsilon(k) < s.epsilon(k - 1), "episode " + k);
        }
    }

    @Test
    void otherEndpointsAndASingleEpisode() {
        assertEquals(0.2, new LinearEpsilonSchedule(0.2, 0.8, 3).epsilon(0));
        assertEquals(0.5, new LinearEpsilonSchedule(0.2, 0.8, 3).epsilon(1), 1e-15);
        assertEquals(0.8, new LinearEpsilonSchedule(0.2, 0.8, 3).epsilon(2));
        assertEquals(0.95, LinearEpsilonSchedule.thesis(1).epsilon(0));
        assertEquals(0.0, EpsilonSchedule.constant(0.0).epsilon(12));
    }

    @Test
    void rejectsEpisodesOutsideTheRunAndBadParameters() {
        LinearEpsilonSchedule s = LinearEpsilonSchedule.thesis(10);
        assertThrows(IllegalArgumentException.class, () -> s.epsilon(10));
        assertThrows(IllegalArgumentException.class, () -> s.epsilon(-1));
        assertThrows(IllegalArgumentException.class, () -> new LinearEpsilonSchedule(1.1, 0, 10));
        assertThrows(IllegalArgumentException.class, () -> new LinearEpsilonSchedule(0.5, -0.1, 10));
        assertThrows(IllegalArgumentException.class, () -> new LinearEpsilonSchedule(0.5, 0, 0));
        assertThrows(IllegalArgumentException.class, () -> EpsilonSchedule.constant(2));
    }
}

package io.github.conaim.behavior;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

/** ω = clamp(8e, ±2), 0 when |e| ≤ 0.0349066; wheels ∓ω·0.1655/0.0975 = ∓ω·1.6974358974358974. */
class HeadingControllerTest {

    private static final double WHEEL_PER_OMEGA = 0.1655 / 0.0975; // track/2 over wheel radius
    private final HeadingController c = new HeadingController();

    @Test
    void wrapIsIntoMinusPiExcludedToPiIncluded() {
        assertEquals(Math.PI, HeadingController.wrap(Math.PI));
        assertEquals(Math.PI, HeadingController.wrap(-Math.PI));
        assertEquals(Math.PI, HeadingController.wrap(3 * Math.PI), 1e-12);
        assertEquals(Math.PI / 2, HeadingController.wrap(-3 * Math.PI / 2), 1e-12);
        assertEquals(0.1, HeadingController.wrap(0.1 + 2 * Math.PI), 1e-12);
        assertEquals(-0.1, HeadingController.wrap(-0.1 - 4 * Math.PI), 1e-12);
        assertEquals(0.0, HeadingController.wrap(0.0));
    }

    @Test
    void saturatesAtTwoRadiansPerSecond() {
        assertEquals(2.0, c.angularSpeed(1.0));       // 8 rad/s asked
        assertEquals(-2.0, c.angularSpeed(-0.3));     // −2.4 asked
        assertEquals(2.0, c.angularSpeed(0.25));      // exactly 2
        WheelCommand w = c.command(Math.PI / 2, 0.0); // e = π/2, saturated, to the left
        assertEquals(-2 * WHEEL_PER_OMEGA, w.left(), 1e-12);
        assertEquals(2 * WHEEL_PER_OMEGA, w.right(), 1e-12);
        assertEquals(3.394871794871795, w.right(), 1e-12);
    }

    @Test
    void proportionalBelowSaturation() {
        assertEquals(0.8, c.angularSpeed(0.1), 1e-15);
        WheelCommand w = c.command(0.0, 0.1); // e = −0.1: turn right at 0.8 rad/s
        assertEquals(0.8 * WHEEL_PER_OMEGA, w.left(), 1e-12);
        assertEquals(-0.8 * WHEEL_PER_OMEGA, w.right(), 1e-12);
        assertEquals(1.357948717948718, w.left(), 1e-12);
    }

    @Test
    void stopsWithinTheTolerance() {
        assertEquals(0.0, c.angularSpeed(0.0349066));
        assertEquals(0.0, c.angularSpeed(-0.0349));
        assertSame(WheelCommand.STOP, c.command(1.0, 1.0 + 0.03));
        assertEquals(0.28, c.angularSpeed(0.035), 1e-15); // just outside: 8 · 0.035
    }

    /** yaw −3.1, target 3.1: the short way is clockwise across ±π, e = 6.2 − 2π ≈ −0.0832. */
    @Test
    void errorWrapsAcrossPlusMinusPi() {
        double e = 6.2 - 2 * Math.PI;
        assertEquals(8 * e, c.angularSpeed(3.1 - (-3.1)), 1e-12);
        WheelCommand w = c.command(3.1, -3.1);
        assertEquals(-8 * e * WHEEL_PER_OMEGA, w.left(), 1e-12);
        assertEquals(true, w.left() > 0 && w.right() < 0, "clockwise: left wheel forward");
        // and the other way: yaw 3.1, target −3.1 → e ≈ +0.0832, counter-clockwise
        assertEquals(-8 * e, c.angularSpeed(-3.1 - 3.1), 1e-12);
    }

    @Test
    void badParameters() {
        assertThrows(IllegalArgumentException.class, () -> new HeadingController(0, 2, 0.03, 0.331, 0.0975));
        assertThrows(IllegalArgumentException.class, () -> new HeadingController(8, 2, -1, 0.331, 0.0975));
        assertThrows(IllegalArgumentException.class, () -> new HeadingController(8, 2, 0.03, 0.331, Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> new WheelCommand(Double.NaN, 0));
    }
}

package io.github.conaim.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.conaim.robot.Pose;
import org.junit.jupiter.api.Test;

/**
 * Differential-drive kinematics in free space: {@code v = r(ωL + ωR)/2}, {@code ω = r(ωR − ωL)/track}
 * with r = 0.0975 m, track = 0.331 m (SPEC §3). The body has no damping and nothing touches it, and
 * dyn4j integrates a velocity set before each step exactly (symplectic Euler), so straight lines
 * and turns in place match the equations to rounding (1e-9). An arc is a polygon of 25 ms chords
 * along the heading at each sub-step's start: it matches that discrete sum to rounding and the
 * continuous arc to first order in the step, v·ω·T·dt/2 ≈ 2e-3 m here (tolerance 5e-3 m).
 */
class KinematicsTest {

    private static final double R = 0.0975;
    private static final double TRACK = 0.331;

    private static PioneerWorld free(Pose start) {
        return TestScenes.world(TestScenes.with("[]", "[]", start));
    }

    private static void run(PioneerWorld w, double left, double right, int cycles) {
        w.attentive().setWheels(left, right);
        for (int i = 0; i < cycles; i++) {
            w.step();
        }
    }

    @Test
    void equalWheelSpeedsDriveStraightAtROmega() {
        PioneerWorld w = free(new Pose(0, 0, 0));
        run(w, 5, 5, 10);
        Pose p = w.attentive().pose();
        assertEquals(R * 5 * 1.0, p.x(), 1e-9); // 0.4875 m in 1 s
        assertEquals(0.0, p.y(), 1e-12);
        assertEquals(0.0, p.yaw(), 1e-12);
        assertEquals(1000, w.timeMs());
    }

    @Test
    void straightLineAlongAnyHeading() {
        double yaw = 2.3;
        PioneerWorld w = free(new Pose(1, -1, yaw));
        run(w, 4, 4, 20);
        Pose p = w.attentive().pose();
        double dist = R * 4 * 2.0;
        assertEquals(1 + dist * Math.cos(yaw), p.x(), 1e-9);
        assertEquals(-1 + dist * Math.sin(yaw), p.y(), 1e-9);
        assertEquals(yaw, p.yaw(), 1e-9);
    }

    @Test
    void oppositeWheelSpeedsRotateInPlaceAtTwoROmegaOverTrack() {
        PioneerWorld w = free(new Pose(0.5, 0.5, 0));
        run(w, -3, 3, 10);
        Pose p = w.attentive().pose();
        double rate = R * (3 - (-3)) / TRACK; // = 2·r·ω/track = 1.767372 rad/s
        assertEquals(1.767372, rate, 1e-6);
        assertEquals(rate * 1.0, p.yaw(), 1e-9);
        assertEquals(0.5, p.x(), 1e-12);
        assertEquals(0.5, p.y(), 1e-12);
        run(w, -3, 3, 20); // 3 s in all: 5.302 rad, reported wrapped into (−π, π]
        assertEquals(rate * 3.0 - 2 * Math.PI, w.attentive().pose().yaw(), 1e-9);
    }

    @Test
    void wheelSpeedsAreClampedToTwelveRadiansPerSecond() {
        PioneerWorld w = free(new Pose(0, 0, 0));
        run(w, 20, 30, 10);
        assertEquals(12.0, w.attentive().leftWheel());
        assertEquals(12.0, w.attentive().rightWheel());
        assertEquals(R * 12 * 1.0, w.attentive().pose().x(), 1e-9); // 1.17 m/s
        run(w, -40, 5, 1);
        assertEquals(-12.0, w.attentive().leftWheel());
        assertEquals(5.0, w.attentive().rightWheel());
    }

    @Test
    void unequalWheelsFollowAnArc() {
        PioneerWorld w = free(new Pose(0, 0, 0));
        double left = 2;
        double right = 4;
        run(w, left, right, 10);
        Pose p = w.attentive().pose();
        double v = R * (left + right) / 2;
        double omega = R * (right - left) / TRACK;
        double dt = 0.025;
        // The integration scheme: 40 chords of v·dt along the heading at each sub-step's start.
        double x = 0;
        double y = 0;
        for (int k = 0; k < 40; k++) {
            x += v * dt * Math.cos(k * omega * dt);
            y += v * dt * Math.sin(k * omega * dt);
        }
        assertEquals(x, p.x(), 1e-9);
        assertEquals(y, p.y(), 1e-9);
        assertEquals(omega * 1.0, p.yaw(), 1e-9);
        // The continuous arc of radius v/ω.
        assertEquals(v / omega * Math.sin(omega), p.x(), 5e-3);
        assertEquals(v / omega * (1 - Math.cos(omega)), p.y(), 5e-3);
    }
}

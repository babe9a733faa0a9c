package io.github.conaim.sim;

import io.github.conaim.robot.Pose;
import io.github.conaim.sim.scene.SoundSource;
import java.util.List;

/**
 * The simulated microphone pair: a left and a right microphone on the robot's sides, at
 * {@code (x, ±y)} in the robot frame (default (0, ±0.20) m: on the axle line, 1 cm outside the
 * 0.381 m wide body). Each hears every sound source that is on at the sensing time with intensity
 *
 * <pre>  I = level · s / max(d, floor)²</pre>
 *
 * where d is the source-to-microphone distance, {@code floor} (default 0.1 m) keeps a source at the
 * microphone finite, and s is the <b>body-shadow rule</b>: s = {@code shadow} (default 0.5) when the
 * straight segment from the source to the microphone passes through the interior of the robot's
 * body rectangle, else 1. Nothing else occludes sound (walls, obstacles and other robots are
 * transparent to it) and there is no delay, reverberation or noise. Intensities of several sources
 * add. A level-1 source 1 m away from an unshadowed microphone gives 1.
 *
 * @param x          microphones' x in the robot frame, m
 * @param y          left microphone's y (the right one is at −y), m, &gt; 0
 * @param floor      distance floor, m, &gt; 0
 * @param shadow     factor for a microphone shadowed by the body, in [0, 1]
 * @param bodyLength body extent along x, m
 * @param bodyWidth  body extent along y, m
 */
public record MicrophonePair(double x, double y, double floor, double shadow, double bodyLength, double bodyWidth) {

    /** The defaults on the SPEC P3-DX body. */
    public static final MicrophonePair P3DX = new MicrophonePair(0.0, 0.20, 0.1, 0.5, PioneerModel.P3DX.bodyLength(),
            PioneerModel.P3DX.bodyWidth());

    /** @throws IllegalArgumentException if a value is out of range */
    public MicrophonePair {
        if (!(y > 0) || !(floor > 0) || !(shadow >= 0 && shadow <= 1) || !(bodyLength > 0) || !(bodyWidth > 0)
                || !Double.isFinite(x) || !Double.isFinite(y) || !Double.isFinite(floor)) {
            throw new IllegalArgumentException("microphone pair needs y > 0, floor > 0, shadow in [0, 1] and a body;"
                    + " got x=" + x + ", y=" + y + ", floor=" + floor + ", shadow=" + shadow);
        }
    }

    /**
     * @param pose    the robot's pose
     * @param sources the scene's sound sources
     * @param timeMs  the sensing time, ms since the reset
     * @return {left, right} intensities
     */
    public double[] hear(Pose pose, List<SoundSource> sources, long timeMs) {
        double[] out = new double[2];
        double c = Math.cos(pose.yaw());
        double s = Math.sin(pose.yaw());
        for (SoundSource src : sources) {
            if (!src.schedule().isOn(timeMs)) {
                continue;
            }
            // the source in the robot frame
            double dx = src.x() - pose.x();
            double dy = src.y() - pose.y();
            double lx = c * dx + s * dy;
            double ly = -s * dx + c * dy;
            out[0] += intensity(src.level(), lx, ly, x, y);
            out[1] += intensity(src.level(), lx, ly, x, -y);
        }
        return out;
    }

    /** Intensity at the microphone (mx, my) of a source at (sx, sy), both in the robot frame. */
    double intensity(double level, double sx, double sy, double mx, double my) {
        double d = Math.max(Math.hypot(sx - mx, sy - my), floor);
        double f = crossesBody(sx, sy, mx, my) ? shadow : 1.0;
        return level * f / (d * d);
    }

    /** Liang–Barsky: does the segment (ax, ay)→(bx, by) pass through the open body rectangle? */
    boolean crossesBody(double ax, double ay, double bx, double by) {
        double hl = bodyLength / 2;
        double hw = bodyWidth / 2;
        double t0 = 0;
        double t1 = 1;
        double dx = bx - ax;
        double dy = by - ay;
        double[] p = {-dx, dx, -dy, dy};
        double[] q = {ax + hl, hl - ax, ay + hw, hw - ay};
        for (int i = 0; i < 4; i++) {
            if (p[i] == 0) {
                if (q[i] <= 0) {
                    return false;
                }
            } else {
                double r = q[i] / p[i];
                if (p[i] < 0) {
                    t0 = Math.max(t0, r);
                } else {
                    t1 = Math.min(t1, r);
                }
            }
        }
        return t1 - t0 > 1e-12;
    }
}

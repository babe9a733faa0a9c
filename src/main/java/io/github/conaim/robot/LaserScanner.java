package io.github.conaim.robot;

/**
 * A body's capability: a planar laser scanner. The Pioneer's is SPEC §3's: 180 rays over the
 * front half-plane, index 0 leftmost, range 10 m.
 */
public interface LaserScanner {

    /** @return the laser readings in metres, index 0 leftmost */
    Sensor<double[]> getLaser();

    /** @return the laser's maximum range in metres (SPEC §3: 10 m) */
    default double getLaserRange() {
        return 10.0;
    }
}

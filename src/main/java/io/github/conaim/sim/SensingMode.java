package io.github.conaim.sim;

/** Which implementation of {@link RangeSensing} a {@link PioneerWorld} uses. */
public enum SensingMode {
    /**
     * The dedicated path ({@link CachedRaycastSensing}): its own culling over a cached copy of the
     * static geometry plus the moving robots, segments and circles in closed form, and dyn4j's own
     * narrow-phase ray cast for polygons (the robots). Readings equal {@link #DYN4J}'s within
     * 1e-9 m (checked by a test over millions of rays). The default.
     */
    CACHED,
    /** The reference: every ray through dyn4j's {@code World.raycastClosest}, one by one. */
    DYN4J
}

package io.github.conaim.sim;

/** Which implementation of {@link RangeSensing} a {@link PioneerWorld} uses. */
public enum SensingMode {
    /**
     * The dedicated path ({@link CachedRaycastSensing}): its own culling over a cached copy of the
     * static geometry plus the moving robots, then dyn4j's narrow-phase ray cast on the few shapes
     * that can be nearest. Readings equal {@link #DYN4J}'s (checked by a test). The default.
     */
    CACHED,
    /** The reference: every ray through dyn4j's {@code World.raycastClosest}, one by one. */
    DYN4J
}

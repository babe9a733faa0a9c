package io.github.conaim.sim;

import org.dyn4j.dynamics.Body;
import org.dyn4j.dynamics.BodyFixture;
import org.dyn4j.geometry.Ray;
import org.dyn4j.geometry.Vector2;
import org.dyn4j.world.DetectFilter;
import org.dyn4j.world.World;
import org.dyn4j.world.result.RaycastResult;

/**
 * The reference sensing path: every ray is one call to dyn4j's {@code World.raycastClosest} with a
 * filter that hides the sensing robot's own body. Slow (a broad-phase query and iterator per ray),
 * but it is dyn4j's own answer; {@link CachedRaycastSensing} is checked against it.
 */
public final class Dyn4jRaycastSensing implements RangeSensing {

    private final World<Body> world;
    private final ExcludeBody filter = new ExcludeBody();

    /** @param world the dyn4j world to query */
    public Dyn4jRaycastSensing(World<Body> world) {
        this.world = world;
    }

    @Override
    public void sense(Pioneer robot, double[] sonarOut, double[] laserOut) {
        robot.placeFans();
        filter.excluded = robot.body;
        if (sonarOut != null) {
            RayFan fan = robot.sonarFan;
            java.util.Arrays.fill(sonarOut, fan.range());
            for (int i = 0; i < fan.size(); i++) {
                int s = fan.sensorOf(i);
                sonarOut[s] = Math.min(sonarOut[s], cast(fan, i));
            }
        }
        if (laserOut != null) {
            RayFan fan = robot.laserFan;
            for (int i = 0; i < fan.size(); i++) {
                laserOut[i] = cast(fan, i);
            }
        }
    }

    /** @return ray {@code i} of {@code fan} as dyn4j's nearest hit distance, or the fan's range */
    double cast(RayFan fan, int i) {
        Ray ray = ray(fan.ox[i], fan.oy[i], fan.dx[i], fan.dy[i]);
        // raycastClosest throws on a null filter; the filter also hides the robot's own body.
        RaycastResult<Body, BodyFixture> hit = world.raycastClosest(ray, fan.range(), filter);
        return hit == null ? fan.range() : Math.min(fan.range(), hit.getRaycast().getDistance());
    }

    /** Builds a dyn4j ray the same way in both sensing paths, so they cast identical rays. */
    static Ray ray(double ox, double oy, double dx, double dy) {
        return new Ray(new Vector2(ox, oy), new Vector2(dx, dy));
    }

    /** Lets every enabled, non-sensor fixture through except those of one body. */
    private static final class ExcludeBody extends DetectFilter<Body, BodyFixture> {
        Body excluded;

        ExcludeBody() {
            super(true, true, null);
        }

        @Override
        public boolean isAllowed(Body body, BodyFixture fixture) {
            return body != excluded && super.isAllowed(body, fixture);
        }
    }
}

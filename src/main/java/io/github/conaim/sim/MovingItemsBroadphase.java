package io.github.conaim.sim;

import java.util.ArrayList;
import java.util.List;
import org.dyn4j.collision.CollisionItem;
import org.dyn4j.collision.broadphase.BroadphaseDetector;
import org.dyn4j.collision.broadphase.BroadphaseDetectorDecoratorAdapter;
import org.dyn4j.dynamics.Body;
import org.dyn4j.dynamics.BodyFixture;

/**
 * dyn4j's broad phase, except that its per-step {@link #update()} refreshes only the fixtures of
 * bodies with finite mass. dyn4j recomputes every fixture's bounding box at every step, static or
 * not; in a scene of ~25 static fixtures and one robot that is about half of a step's cost. Static
 * fixtures never move here (the scenery is built once per reset; a fixed robot moves only through
 * {@link PioneerWorld#place}, which updates it explicitly), so their boxes stay valid.
 */
final class MovingItemsBroadphase extends BroadphaseDetectorDecoratorAdapter<CollisionItem<Body, BodyFixture>> {

    private final List<CollisionItem<Body, BodyFixture>> moving = new ArrayList<>();

    MovingItemsBroadphase(BroadphaseDetector<CollisionItem<Body, BodyFixture>> detector) {
        super(detector);
    }

    @Override
    public void add(CollisionItem<Body, BodyFixture> item) {
        super.add(item);
        // stimulus bodies are kinematic (infinite mass) but move
        if (!item.getBody().getMass().isInfinite() || item.getBody().getUserData() instanceof StimulusField.StimulusBody) {
            moving.add(item);
        }
    }

    @Override
    public boolean remove(CollisionItem<Body, BodyFixture> item) {
        moving.remove(item);
        return super.remove(item);
    }

    @Override
    public void clear() {
        moving.clear();
        super.clear();
    }

    @Override
    public void update() {
        for (int i = 0; i < moving.size(); i++) {
            update(moving.get(i));
        }
    }
}

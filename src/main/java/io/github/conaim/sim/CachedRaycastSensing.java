/*
 * size-limit exemption: one geometry cache whose flat arrays every per-ray test reads directly, in
 * the hot loops of the sonar and laser readings; their results are pinned to dyn4j's bit for bit,
 * and splitting the cache from its tests would pass those arrays through every call.
 */
package io.github.conaim.sim;

import java.util.List;
import org.dyn4j.collision.narrowphase.Raycast;
import org.dyn4j.collision.narrowphase.RaycastDetector;
import org.dyn4j.dynamics.Body;
import org.dyn4j.dynamics.BodyFixture;
import org.dyn4j.geometry.Circle;
import org.dyn4j.geometry.Convex;
import org.dyn4j.geometry.Polygon;
import org.dyn4j.geometry.Ray;
import org.dyn4j.geometry.Segment;
import org.dyn4j.geometry.Transform;
import org.dyn4j.geometry.Vector2;
import org.dyn4j.world.World;

/**
 * The dedicated sensing path. It reads what {@link Dyn4jRaycastSensing} (dyn4j's
 * {@code World.raycastClosest}) reads, within 1e-9 m, several times faster:
 *
 * <ol>
 *   <li><b>A geometry cache.</b> Every fixture of the world is copied into flat arrays in world
 *       coordinates: segments (walls) and circles exactly, polygons as half-planes grown by
 *       {@link #MARGIN}. The static part is built once (and kept when {@link PioneerWorld}
 *       rebuilds its world from the same bodies, see {@link #rebind}); the robots' rectangles are
 *       refreshed from their transforms at every call, so moving robots are seen where they are.</li>
 *   <li><b>Culling.</b> For the laser, each shape's angular extent seen from the laser origin
 *       selects the few rays that can touch it; for the sonars, only shapes within reach of the
 *       robot are kept, and of those, per cone, only the ones within the sonar range (plus the
 *       margin) of the cone's origin are tried.</li>
 *   <li><b>Segments and circles</b> are intersected in closed form, as dyn4j's
 *       {@code SegmentDetector} and {@code CircleDetector} do (same equations, so results agree to
 *       rounding, ~1e-15 m). Near-degenerate cases (a ray nearly parallel to a wall, grazing an end
 *       or a circle's edge, starting on the shape) go to dyn4j's own detector instead. Rays that
 *       share an origin (the laser's, a sonar cone's) work out a segment's origin terms once, and
 *       most misses, and hits beyond the nearest one found, are settled by comparing numerators
 *       without dividing; the readings are the same bits as with the plain equations.</li>
 *   <li><b>Polygons</b> (the robots; {@link PioneerWorld} builds boxes and polygon obstacles from
 *       segments) are ray-cast by dyn4j itself: dyn4j casts polygons with an iterative GJK that
 *       stops within about 1.2e-4 m of the surface ({@code Gjk}'s ray-cast epsilon is
 *       sqrt(machine epsilon) on a squared distance), so no exact intersection can match it to
 *       1e-9 m. Instead, the entry distance into the grown half-planes is a lower bound of anything
 *       GJK can report; per ray, polygons are visited by increasing bound and the world's
 *       {@link RaycastDetector} runs on each until the next bound lies beyond the nearest hit
 *       found. Skipped polygons provably cannot be nearer, so polygon readings are dyn4j's own,
 *       bit for bit.</li>
 * </ol>
 *
 * <p>Not thread-safe; one instance per world.
 */
public final class CachedRaycastSensing implements RangeSensing {

    /** Growth of each polygon outline, m: well above dyn4j's GJK ray-cast tolerance (~1.22e-4 m). */
    static final double MARGIN = 1e-3;
    /** Extra width of every angular interval, rad: far above the polynomial atan2's ~1e-5 rad error. */
    static final double ANGLE_SLACK = 1e-3;
    /** Closed-form results closer than this (relative) to a degenerate case go to dyn4j instead. */
    private static final double DEGENERATE = 1e-9;

    private static final byte POLYGON = 0;
    private static final byte CIRCLE = 1;
    private static final byte SEGMENT = 2;
    private static final double TWO_PI = 2 * Math.PI;
    private static final double MISS = Double.POSITIVE_INFINITY;

    private final RaycastDetector detector;
    private final Raycast hit = new Raycast();

    private final int count;
    private final Body[] body;
    private final Convex[] convex;
    private final Pioneer[] owner;
    /** Shapes of bodies that move (robots, stimulus bodies): refreshed at every call. */
    private final boolean[] moving;
    private final byte[] kind;
    /** A circle around the shape (grown by the margin for polygons); exact for circles. */
    private final double[] cx;
    private final double[] cy;
    private final double[] cr;
    /** Grown half-planes n·p <= off of polygons. */
    private final int[] planeStart;
    private final int[] planeCount;
    private final double[] pnx;
    private final double[] pny;
    private final double[] poff;
    /** Segment ends (world). */
    private final double[] sx1;
    private final double[] sy1;
    private final double[] sx2;
    private final double[] sy2;
    /** Polygon vertices in the body frame, for the per-call refresh of moving robots. */
    private final double[][] localVx;
    private final double[][] localVy;
    private final double[][] worldVx;
    private final double[][] worldVy;

    /** Per ray: nearest closed-form hit so far, and the polygon candidates sorted by lower bound. */
    private final double[] exact;
    private final int[] candCount;
    private final int[] candShape;
    private final double[] candLb;
    private final int[] near;
    private final int[] cone;

    /**
     * Builds the cache from every fixture of {@code world}.
     *
     * @param world  the world; its bodies and their fixtures must not change afterwards (robots move)
     * @param robots the robots whose bodies move; all other bodies are treated as static
     */
    public CachedRaycastSensing(World<Body> world, List<Pioneer> robots) {
        this.detector = world.getRaycastDetector();
        int n = 0;
        int planes = 0;
        for (Body b : world.getBodies()) {
            for (BodyFixture f : b.getFixtures()) {
                if (f.isSensor()) {
                    continue; // dyn4j's raycastClosest skips sensors too
                }
                n++;
                planes += f.getShape() instanceof Polygon poly ? poly.getVertices().length : 0;
            }
        }
        count = n;
        body = new Body[n];
        convex = new Convex[n];
        owner = new Pioneer[n];
        moving = new boolean[n];
        kind = new byte[n];
        cx = new double[n];
        cy = new double[n];
        cr = new double[n];
        planeStart = new int[n];
        planeCount = new int[n];
        pnx = new double[planes];
        pny = new double[planes];
        poff = new double[planes];
        sx1 = new double[n];
        sy1 = new double[n];
        sx2 = new double[n];
        sy2 = new double[n];
        localVx = new double[n][];
        localVy = new double[n][];
        worldVx = new double[n][];
        worldVy = new double[n][];
        int s = 0;
        int p = 0;
        for (Body b : world.getBodies()) {
            Pioneer o = b.getUserData() instanceof Pioneer r ? r : null;
            for (BodyFixture f : b.getFixtures()) {
                if (f.isSensor()) {
                    continue;
                }
                Convex c = f.getShape();
                body[s] = b;
                convex[s] = c;
                owner[s] = o;
                moving[s] = b.getUserData() != null;
                planeStart[s] = p;
                if (c instanceof Circle) {
                    kind[s] = CIRCLE;
                } else if (c instanceof Segment) {
                    kind[s] = SEGMENT;
                } else if (c instanceof Polygon poly) {
                    kind[s] = POLYGON;
                    Vector2[] v = poly.getVertices();
                    planeCount[s] = v.length;
                    p += v.length;
                    localVx[s] = new double[v.length];
                    localVy[s] = new double[v.length];
                    worldVx[s] = new double[v.length];
                    worldVy[s] = new double[v.length];
                    for (int k = 0; k < v.length; k++) {
                        localVx[s][k] = v[k].x;
                        localVy[s][k] = v[k].y;
                    }
                } else {
                    throw new IllegalArgumentException("unsupported shape " + c.getClass().getSimpleName());
                }
                refresh(s);
                s++;
            }
        }
        int rays = 1;
        for (Pioneer r : robots) {
            rays = Math.max(rays, Math.max(r.laserFan.size(), r.sonarFan.size()));
        }
        exact = new double[rays];
        candCount = new int[rays];
        candShape = new int[rays * Math.max(1, n)];
        candLb = new double[rays * Math.max(1, n)];
        near = new int[Math.max(1, n)];
        cone = new int[Math.max(1, n)];
    }

    /**
     * Takes a rebuilt world holding the same bodies with the same fixtures, in the same order, and
     * the same ray-cast detector: the cache is then what {@link #CachedRaycastSensing(World, List)}
     * would build, every shape recomputed from its body's transform.
     *
     * @param world the rebuilt world
     * @return false, and nothing changed, if the world holds other bodies or fixtures (build a new cache)
     */
    public boolean rebind(World<Body> world) {
        if (world.getRaycastDetector() != detector) {
            return false;
        }
        int s = 0;
        for (Body b : world.getBodies()) {
            for (BodyFixture f : b.getFixtures()) {
                if (f.isSensor()) {
                    continue;
                }
                Object data = b.getUserData();
                if (s >= count || body[s] != b || convex[s] != f.getShape() || moving[s] != (data != null)
                        || owner[s] != (data instanceof Pioneer r ? r : null)
                        || kind[s] == POLYGON && ((Polygon) convex[s]).getVertices().length != planeCount[s]) {
                    return false;
                }
                s++;
            }
        }
        if (s != count) {
            return false;
        }
        for (int k = 0; k < count; k++) {
            if (kind[k] == POLYGON) {
                Vector2[] v = ((Polygon) convex[k]).getVertices();
                for (int j = 0; j < v.length; j++) {
                    localVx[k][j] = v[j].x;
                    localVy[k][j] = v[j].y;
                }
            }
            refresh(k);
        }
        return true;
    }

    /** Recomputes shape {@code s} in world coordinates from its body's transform. */
    private void refresh(int s) {
        Transform t = body[s].getTransform();
        double c = t.getCost();
        double sn = t.getSint();
        double tx = t.getTranslationX();
        double ty = t.getTranslationY();
        Convex shape = convex[s];
        if (kind[s] == CIRCLE) {
            Vector2 centre = shape.getCenter();
            cx[s] = tx + c * centre.x - sn * centre.y;
            cy[s] = ty + sn * centre.x + c * centre.y;
            cr[s] = ((Circle) shape).getRadius();
        } else if (kind[s] == SEGMENT) {
            Segment seg = (Segment) shape;
            Vector2 a = seg.getPoint1();
            Vector2 b = seg.getPoint2();
            sx1[s] = tx + c * a.x - sn * a.y;
            sy1[s] = ty + sn * a.x + c * a.y;
            sx2[s] = tx + c * b.x - sn * b.y;
            sy2[s] = ty + sn * b.x + c * b.y;
            cx[s] = (sx1[s] + sx2[s]) / 2;
            cy[s] = (sy1[s] + sy2[s]) / 2;
            double ex = sx2[s] - sx1[s];
            double ey = sy2[s] - sy1[s];
            cr[s] = Math.sqrt(ex * ex + ey * ey) / 2 + MARGIN;
        } else {
            double[] lx = localVx[s];
            double[] ly = localVy[s];
            double[] wx = worldVx[s];
            double[] wy = worldVy[s];
            int m = lx.length;
            int p = planeStart[s];
            double mx = 0;
            double my = 0;
            for (int k = 0; k < m; k++) {
                wx[k] = tx + c * lx[k] - sn * ly[k];
                wy[k] = ty + sn * lx[k] + c * ly[k];
                mx += wx[k];
                my += wy[k];
            }
            mx /= m;
            my /= m;
            for (int k = 0; k < m; k++) {
                int k2 = (k + 1) % m;
                double ex = wx[k2] - wx[k];
                double ey = wy[k2] - wy[k];
                double len = Math.sqrt(ex * ex + ey * ey);
                // dyn4j polygons are counter-clockwise: the outward normal is (ey, -ex).
                double nx = ey / len;
                double ny = -ex / len;
                pnx[p + k] = nx;
                pny[p + k] = ny;
                poff[p + k] = nx * wx[k] + ny * wy[k] + MARGIN;
            }
            // Circle around the grown (mitred) outline: its corners lie where adjacent grown edges meet.
            double r = 0;
            for (int k = 0; k < m; k++) {
                int prev = p + (k + m - 1) % m;
                int cur = p + k;
                double dot = pnx[prev] * pnx[cur] + pny[prev] * pny[cur];
                double scale = MARGIN / (1 + dot);
                double vx = wx[k] + scale * (pnx[prev] + pnx[cur]);
                double vy = wy[k] + scale * (pny[prev] + pny[cur]);
                r = Math.max(r, Math.sqrt((vx - mx) * (vx - mx) + (vy - my) * (vy - my)));
            }
            cx[s] = mx;
            cy[s] = my;
            cr[s] = r * (1 + 1e-12) + 1e-12;
        }
    }

    @Override
    public void sense(Pioneer robot, double[] sonarOut, double[] laserOut) {
        robot.placeFans();
        for (int s = 0; s < count; s++) {
            // a robot never senses itself: its own shapes are refreshed when another robot senses
            if (moving[s] && owner[s] != robot) {
                refresh(s);
            }
        }
        if (sonarOut != null) {
            sonar(robot, sonarOut);
        }
        if (laserOut != null) {
            laser(robot, laserOut);
        }
    }

    private void sonar(Pioneer robot, double[] out) {
        RayFan fan = robot.sonarFan;
        double range = fan.range();
        Transform t = robot.body.getTransform();
        double rx = t.getTranslationX();
        double ry = t.getTranslationY();
        // the fan's origins lie within its largest local radius of the body's origin (rounding aside,
        // which the margin covers)
        double reach = fan.maxOriginRadius() + range + 2 * MARGIN;
        int nn = 0;
        for (int s = 0; s < count; s++) {
            double ex = cx[s] - rx;
            double ey = cy[s] - ry;
            double lim = cr[s] + MARGIN + reach;
            if (owner[s] != robot && ex * ex + ey * ey <= lim * lim) {
                near[nn++] = s;
            }
        }
        java.util.Arrays.fill(out, range);
        // The rays of one cone share their origin: only shapes within reach of it are tried.
        for (int i0 = 0; i0 < fan.size(); ) {
            int i1 = fan.originRunEnd(i0);
            double ox = fan.ox[i0];
            double oy = fan.oy[i0];
            int nc = 0;
            for (int k = 0; k < nn; k++) {
                int s = near[k];
                if (withinReach(s, ox, oy, range)) {
                    cone[nc++] = s;
                }
            }
            for (int i = i0; i < i1; i++) {
                exact[i] = range;
                candCount[i] = 0;
            }
            for (int k = 0; k < nc; k++) {
                int s = cone[k];
                if (kind[s] != POLYGON) {
                    closedForm(fan, s, i0, i1 - 1, range);
                }
            }
            for (int i = i0; i < i1; i++) {
                for (int k = 0; k < nc; k++) {
                    int s = cone[k];
                    if (kind[s] == POLYGON) {
                        polygonCandidate(fan, i, s);
                    }
                }
                int sensor = fan.sensorOf(i);
                out[sensor] = Math.min(out[sensor], resolve(fan, i));
            }
            i0 = i1;
        }
    }

    /**
     * Whether a ray from (ox, oy) of length {@code range} can reach shape s: false only when every
     * point of the shape (grown by the margin) lies more than {@code range} plus twice the margin
     * away, so that neither the closed form nor dyn4j can report a hit within the range.
     */
    private boolean withinReach(int s, double ox, double oy, double range) {
        double lim = range + 2 * MARGIN;
        if (kind[s] == SEGMENT) {
            // the squared distance to the segment, compared without dividing
            double ax = sx1[s];
            double ay = sy1[s];
            double ex = sx2[s] - ax;
            double ey = sy2[s] - ay;
            double px = ox - ax;
            double py = oy - ay;
            double dot = px * ex + py * ey;
            double ee = ex * ex + ey * ey;
            if (dot <= 0) {
                return !(px * px + py * py > lim * lim);
            }
            if (dot >= ee) {
                double qx = ox - sx2[s];
                double qy = oy - sy2[s];
                return !(qx * qx + qy * qy > lim * lim);
            }
            double cross = px * ey - py * ex;
            return !(cross * cross > lim * lim * ee);
        }
        double ex = cx[s] - ox;
        double ey = cy[s] - oy;
        double r = lim + cr[s] + MARGIN;
        return !(ex * ex + ey * ey > r * r);
    }

    private void laser(Pioneer robot, double[] out) {
        RayFan fan = robot.laserFan;
        int n = fan.size();
        double range = fan.range();
        java.util.Arrays.fill(exact, 0, n, range);
        java.util.Arrays.fill(candCount, 0, n, 0);
        double hx = Math.cos(fan.yaw());
        double hy = Math.sin(fan.yaw());
        // Closed-form shapes first, so each polygon is only tried on rays it could still win.
        for (int s = 0; s < count; s++) {
            if (owner[s] != robot && kind[s] != POLYGON) {
                laserShape(fan, s, range, hx, hy);
            }
        }
        for (int s = 0; s < count; s++) {
            if (owner[s] != robot && kind[s] == POLYGON) {
                laserShape(fan, s, range, hx, hy);
            }
        }
        for (int i = 0; i < n; i++) {
            out[i] = resolve(fan, i);
        }
    }

    /** Tries shape s on the laser rays that can touch it, chosen by its angular extent. */
    private void laserShape(RayFan fan, int s, double range, double hx, double hy) {
        int n = fan.size();
        double ox = fan.ox[0];
        double oy = fan.oy[0];
        if (kind[s] == SEGMENT) {
            double d = segmentDistance(s, ox, oy);
            if (d <= 2 * MARGIN) {
                addRange(fan, s, 0, n - 1, range, 0);
                return;
            }
            double a1 = relativeAngle(sx1[s] - ox, sy1[s] - oy, hx, hy);
            double a2 = relativeAngle(sx2[s] - ox, sy2[s] - oy, hx, hy);
            double span = wrap(a2 - a1);
            double m = asinUpperBound(2 * MARGIN / d) + ANGLE_SLACK;
            addIntervals(fan, s, a1 + Math.min(0, span) - m, a1 + Math.max(0, span) + m, range, 0);
        } else {
            double ddx = cx[s] - ox;
            double ddy = cy[s] - oy;
            double d = Math.sqrt(ddx * ddx + ddy * ddy);
            double r = kind[s] == CIRCLE ? cr[s] + MARGIN : cr[s];
            if (d <= r) {
                addRange(fan, s, 0, n - 1, range, 0);
                return;
            }
            // No point of the (grown) shape is nearer than d − r: rays that already hit something
            // nearer need not try it.
            double nearest = d - r;
            double centre = relativeAngle(ddx, ddy, hx, hy);
            double half = asinUpperBound(r / d) + ANGLE_SLACK;
            addIntervals(fan, s, centre - half, centre + half, range, nearest);
        }
    }

    /** Adds the rays in [lo, hi] (radians from the heading), and the parts wrapped past ±π. */
    private void addIntervals(RayFan fan, int s, double lo, double hi, double range, double nearest) {
        addInterval(fan, s, lo, hi, range, nearest);
        if (hi > Math.PI) {
            addInterval(fan, s, lo - TWO_PI, hi - TWO_PI, range, nearest);
        }
        if (lo < -Math.PI) {
            addInterval(fan, s, lo + TWO_PI, hi + TWO_PI, range, nearest);
        }
    }

    /** Ray i points at π/2 − (i + 0.5)·π/n; one extra ray on each side absorbs rounding. */
    private void addInterval(RayFan fan, int s, double lo, double hi, double range, double nearest) {
        int n = fan.size();
        double step = Math.PI / n;
        int first = (int) Math.floor((Math.PI / 2 - hi) / step - 0.5) - 1;
        int last = (int) Math.ceil((Math.PI / 2 - lo) / step - 0.5) + 1;
        addRange(fan, s, Math.max(0, first), Math.min(n - 1, last), range, nearest);
    }

    private void addRange(RayFan fan, int s, int first, int last, double range, double nearest) {
        if (kind[s] == POLYGON) {
            for (int i = first; i <= last; i++) {
                if (exact[i] > nearest) {
                    polygonCandidate(fan, i, s);
                }
            }
        } else {
            closedForm(fan, s, first, last, range);
        }
    }

    /**
     * Rays first..last against a segment or circle in closed form. Rays that share an origin with
     * a segment share the parts of its equations that depend on the origin alone, worked out once.
     */
    private void closedForm(RayFan fan, int s, int first, int last, double range) {
        int i = first;
        while (i <= last) {
            int end = Math.min(last + 1, fan.originRunEnd(i));
            if (kind[s] == SEGMENT && end - i > 1) {
                segmentRays(fan, s, i, end - 1, range);
            } else {
                for (int j = i; j < end; j++) {
                    closedForm(fan, j, s, range);
                }
            }
            i = end;
        }
    }

    /**
     * {@link #closedForm(RayFan, int, int, double)} for rays first..last, which share their origin,
     * on segment s: the same equations term by term, so the same bits, as {@link #segment}.
     */
    private void segmentRays(RayFan fan, int s, int first, int last, double range) {
        double ax = sx1[s];
        double ay = sy1[s];
        double ex = sx2[s] - ax;
        double ey = sy2[s] - ay;
        double len = Math.abs(ex) + Math.abs(ey);
        double degenerate = DEGENERATE * len;
        double wx = ax - fan.ox[first];
        double wy = ay - fan.oy[first];
        double tn = ex * wy - ey * wx;
        double[] rdx = fan.dx;
        double[] rdy = fan.dy;
        double[] best = exact;
        for (int i = first; i <= last; i++) {
            double dx = rdx[i];
            double dy = rdy[i];
            double den = ex * dy - ey * dx;
            double t;
            if (Math.abs(den) <= degenerate) {
                t = dyn4j(fan, i, s, range);
            } else {
                double un = dx * wy - dy * wx;
                double ad = Math.abs(den);
                double tp = den < 0 ? -tn : tn;
                double up = den < 0 ? -un : un;
                double m = 2 * DEGENERATE * ad;
                double limit = best[i];
                if (tp < -m || up < -m || up > ad + m
                        || tp > m && up > m && up < ad - m && tp > limit * (1 + 2 * DEGENERATE) * ad) {
                    continue; // see segment: a miss, or a clear hit beyond the nearest so far
                }
                t = tn / den;
                if (!(tp > m && up > m && up < ad - m)) {
                    // near an end, or starting near the segment: u decides, as in segment (a clear
                    // hit has DEGENERATE < t and DEGENERATE < u < 1 − DEGENERATE, so needs no u)
                    double u = un / den;
                    if (t < -DEGENERATE || u < -DEGENERATE || u > 1 + DEGENERATE) {
                        continue;
                    }
                    if (t <= DEGENERATE || u <= DEGENERATE || u >= 1 - DEGENERATE) {
                        t = dyn4j(fan, i, s, range);
                    }
                }
            }
            if (t <= range && t < best[i]) {
                best[i] = t;
            }
        }
    }

    /** Ray i against a segment or circle, in closed form (dyn4j decides near-degenerate cases). */
    private void closedForm(RayFan fan, int i, int s, double range) {
        double ox = fan.ox[i];
        double oy = fan.oy[i];
        double dx = fan.dx[i];
        double dy = fan.dy[i];
        double t = kind[s] == SEGMENT ? segment(s, ox, oy, dx, dy, exact[i]) : circle(s, ox, oy, dx, dy);
        if (Double.isNaN(t)) {
            t = dyn4j(fan, i, s, range);
        }
        if (t <= range && t < exact[i]) {
            exact[i] = t;
        }
    }

    /** Keeps polygon s as a candidate of ray i if its lower bound beats the nearest closed-form hit. */
    private void polygonCandidate(RayFan fan, int i, int s) {
        double lb = polygonLowerBound(s, fan.ox[i], fan.oy[i], fan.dx[i], fan.dy[i], exact[i]);
        if (lb < exact[i]) {
            insert(i, s, lb);
        }
    }

    /** @return dyn4j's own narrow-phase answer for ray i on shape s, or MISS */
    private double dyn4j(RayFan fan, int i, int s, double maxLength) {
        Ray ray = Dyn4jRaycastSensing.ray(fan.ox[i], fan.oy[i], fan.dx[i], fan.dy[i]);
        return detector.raycast(ray, maxLength, convex[s], body[s].getTransform(), hit) ? hit.getDistance() : MISS;
    }

    /**
     * Ray o + t·d against segment a–b, solved like dyn4j's {@code SegmentDetector}.
     *
     * <p>Most pairs are settled before dividing: t = tn/den and u = un/den, and comparing tn and un
     * with den scaled by twice the degeneracy margin decides the misses, and the hits that cannot
     * beat {@code limit}, exactly as the quotients would (rounding moves a quotient by ~1e-16
     * relative, far less than the margin). Only the remaining pairs divide, as before.
     *
     * @param limit the nearest hit so far: a clear hit beyond it may be reported as MISS
     * @return the hit distance, MISS, or NaN for a near-degenerate case dyn4j must decide
     */
    private double segment(int s, double ox, double oy, double dx, double dy, double limit) {
        double ax = sx1[s];
        double ay = sy1[s];
        double ex = sx2[s] - ax;
        double ey = sy2[s] - ay;
        double den = ex * dy - ey * dx;
        double len = Math.abs(ex) + Math.abs(ey);
        if (Math.abs(den) <= DEGENERATE * len) {
            return Double.NaN;
        }
        double wx = ax - ox;
        double wy = ay - oy;
        double tn = ex * wy - ey * wx;
        double un = dx * wy - dy * wx;
        // the numerators with den's sign taken out: t = tp / ad, u = up / ad
        double ad = Math.abs(den);
        double tp = den < 0 ? -tn : tn;
        double up = den < 0 ? -un : un;
        double m = 2 * DEGENERATE * ad;
        if (tp < -m || up < -m || up > ad + m) {
            return MISS; // t < -DEGENERATE, u < -DEGENERATE or u > 1 + DEGENERATE
        }
        if (tp > m && up > m && up < ad - m && tp > limit * (1 + 2 * DEGENERATE) * ad) {
            return MISS; // a clear hit (not near-degenerate) beyond limit
        }
        double t = tn / den;
        double u = un / den;
        if (t < -DEGENERATE || u < -DEGENERATE || u > 1 + DEGENERATE) {
            return MISS;
        }
        if (t <= DEGENERATE || u <= DEGENERATE || u >= 1 - DEGENERATE) {
            return Double.NaN;
        }
        return t;
    }

    /**
     * Ray o + t·d against a circle, solved like dyn4j's {@code CircleDetector} (no hit from inside).
     *
     * @return the hit distance, MISS, or NaN for a near-degenerate case dyn4j must decide
     */
    private double circle(int s, double ox, double oy, double dx, double dy) {
        double fx = ox - cx[s];
        double fy = oy - cy[s];
        double r = cr[s];
        double c = fx * fx + fy * fy - r * r;
        if (Math.abs(c) <= DEGENERATE * r * r) {
            return Double.NaN;
        }
        if (c < 0) {
            return MISS;
        }
        double a = dx * dx + dy * dy;
        double b = 2 * (dx * fx + dy * fy);
        if (b >= 0) {
            return MISS;
        }
        double disc = b * b - 4 * a * c;
        if (Math.abs(disc) <= DEGENERATE * b * b) {
            return Double.NaN;
        }
        if (disc < 0) {
            return MISS;
        }
        return (-b - Math.sqrt(disc)) / (2 * a);
    }

    /** Inserts a polygon candidate into ray i's list, kept sorted by lower bound (lists are short). */
    private void insert(int i, int s, double lb) {
        int base = i * count;
        int k = candCount[i]++;
        while (k > 0 && candLb[base + k - 1] > lb) {
            candLb[base + k] = candLb[base + k - 1];
            candShape[base + k] = candShape[base + k - 1];
            k--;
        }
        candLb[base + k] = lb;
        candShape[base + k] = s;
    }

    /** Runs dyn4j's narrow phase on ray i's polygons, nearest bound first; returns the reading. */
    private double resolve(RayFan fan, int i) {
        double best = exact[i];
        int n = candCount[i];
        if (n == 0 || candLb[i * count] >= best) {
            return best;
        }
        int base = i * count;
        Ray ray = Dyn4jRaycastSensing.ray(fan.ox[i], fan.oy[i], fan.dx[i], fan.dy[i]);
        for (int k = 0; k < n; k++) {
            if (candLb[base + k] >= best) {
                break;
            }
            int s = candShape[base + k];
            if (detector.raycast(ray, best, convex[s], body[s].getTransform(), hit)) {
                best = Math.min(best, hit.getDistance());
            }
        }
        return best;
    }

    /**
     * @return the distance along the ray at which it enters polygon s's grown half-planes (0 if the
     *         origin is inside), or MISS if it misses them within {@code maxLength}; no hit GJK can
     *         report on the polygon lies nearer
     */
    private double polygonLowerBound(int s, double ox, double oy, double dx, double dy, double maxLength) {
        double tin = 0;
        double tout = maxLength;
        int p0 = planeStart[s];
        int p1 = p0 + planeCount[s];
        for (int p = p0; p < p1; p++) {
            double den = pnx[p] * dx + pny[p] * dy;
            double num = poff[p] - (pnx[p] * ox + pny[p] * oy);
            if (den == 0) {
                if (num < 0) {
                    return MISS;
                }
            } else {
                double t = num / den;
                if (den < 0) {
                    if (t > tin) {
                        tin = t;
                    }
                } else if (t < tout) {
                    tout = t;
                }
                if (tin > tout) {
                    return MISS;
                }
            }
        }
        // Rounding can only move the bound by ~1e-16 m; shave a little to stay conservative.
        return Math.max(0, tin - 1e-9);
    }

    private double segmentDistance(int s, double px, double py) {
        double ax = sx1[s];
        double ay = sy1[s];
        double ex = sx2[s] - ax;
        double ey = sy2[s] - ay;
        double u = ((px - ax) * ex + (py - ay) * ey) / (ex * ex + ey * ey);
        u = Math.max(0, Math.min(1, u));
        double qx = px - (ax + u * ex);
        double qy = py - (ay + u * ey);
        return Math.sqrt(qx * qx + qy * qy);
    }

    /** Wraps an angle in (−3π, 3π) into (−π, π]. */
    private static double wrap(double a) {
        for (int k = 0; k < 2; k++) {
            if (a > Math.PI) {
                a -= TWO_PI;
            } else if (a <= -Math.PI) {
                a += TWO_PI;
            }
        }
        return a;
    }

    /**
     * @return the angle of (x, y) relative to the unit heading (hx, hy), within about 1e-5 rad (a
     *         polynomial atan2; the culling widens every interval by {@link #ANGLE_SLACK}, far more)
     */
    static double relativeAngle(double x, double y, double hx, double hy) {
        return fastAtan2(hx * y - hy * x, hx * x + hy * y);
    }

    /** @return atan2(y, x) within about 1e-5 rad, from a degree-9 minimax polynomial for atan on [0, 1] */
    static double fastAtan2(double y, double x) {
        double ax = Math.abs(x);
        double ay = Math.abs(y);
        double big = Math.max(ax, ay);
        if (big == 0) {
            return 0;
        }
        double a = Math.min(ax, ay) / big;
        double q = a * a;
        double r = a * (0.9998660 + q * (-0.3302995 + q * (0.1801410 + q * (-0.0851330 + q * 0.0208351))));
        if (ay > ax) {
            r = Math.PI / 2 - r;
        }
        if (x < 0) {
            r = Math.PI - r;
        }
        return y < 0 ? -r : r;
    }

    /** @return an upper bound of asin(x) for 0 ≤ x: tan(asin x) = x/√(1 − x²), capped at π/2 */
    private static double asinUpperBound(double x) {
        if (x >= 0.99) {
            return Math.PI / 2;
        }
        return Math.min(Math.PI / 2, x / Math.sqrt(1 - x * x));
    }
}

package io.github.conaim.sim;

/**
 * A fixed set of rays mounted on a robot (the sonar cones or the laser), precomputed in the robot
 * frame and placed in the world frame by {@link #place}. Both sensing paths read the same world
 * rays, so they cast exactly the same origins and directions.
 */
public final class RayFan {

    private final int size;
    private final double range;
    private final int[] sensor;
    private final double[] localX;
    private final double[] localY;
    private final double[] localCos;
    private final double[] localSin;
    private final double[] localAngle;
    /** Per ray: the end (exclusive) of the run of consecutive rays sharing its origin in the robot frame. */
    private final int[] originRunEnd;
    private double maxOriginRadius;

    final double[] ox;
    final double[] oy;
    final double[] dx;
    final double[] dy;
    private double yaw;

    private RayFan(int size, double range) {
        this.size = size;
        this.range = range;
        this.sensor = new int[size];
        this.localX = new double[size];
        this.localY = new double[size];
        this.localCos = new double[size];
        this.localSin = new double[size];
        this.localAngle = new double[size];
        this.originRunEnd = new int[size];
        this.ox = new double[size];
        this.oy = new double[size];
        this.dx = new double[size];
        this.dy = new double[size];
    }

    /** @return the sonar fan of {@code model}: {@code sonarRaysPerCone} rays per sonar, sonar by sonar */
    public static RayFan sonar(PioneerModel model) {
        int per = model.sonarRaysPerCone();
        RayFan fan = new RayFan(model.sonarCount() * per, model.sonarRange());
        double[] sx = model.sonarX();
        double[] sy = model.sonarY();
        for (int s = 0; s < model.sonarCount(); s++) {
            for (int k = 0; k < per; k++) {
                fan.set(s * per + k, s, sx[s], sy[s], model.sonarHeading(s) + model.sonarRayOffset(k));
            }
        }
        fan.findOriginRuns();
        return fan;
    }

    /** @return the laser fan of {@code model}: all rays from the robot origin, index 0 leftmost */
    public static RayFan laser(PioneerModel model) {
        RayFan fan = new RayFan(model.laserRays(), model.laserRange());
        for (int i = 0; i < model.laserRays(); i++) {
            fan.set(i, i, 0.0, 0.0, model.laserHeading(i));
        }
        fan.findOriginRuns();
        return fan;
    }

    private void set(int i, int sensorIndex, double x, double y, double angle) {
        sensor[i] = sensorIndex;
        localX[i] = x;
        localY[i] = y;
        localAngle[i] = angle;
        localCos[i] = Math.cos(angle);
        localSin[i] = Math.sin(angle);
    }

    private void findOriginRuns() {
        for (int i = 0; i < size; i++) {
            maxOriginRadius = Math.max(maxOriginRadius, Math.hypot(localX[i], localY[i]));
        }
        for (int i = size - 1; i >= 0; i--) {
            boolean same = i + 1 < size && Double.doubleToRawLongBits(localX[i + 1]) == Double.doubleToRawLongBits(localX[i])
                    && Double.doubleToRawLongBits(localY[i + 1]) == Double.doubleToRawLongBits(localY[i]);
            originRunEnd[i] = same ? originRunEnd[i + 1] : i + 1;
        }
    }

    /**
     * Rays that share an origin in the robot frame share it, bit for bit, in the world frame:
     * {@link #place} computes each origin from its local one by the same expression.
     *
     * @return the end (exclusive) of the run of consecutive rays, from ray {@code i} on, that have
     *         ray {@code i}'s origin
     */
    int originRunEnd(int i) {
        return originRunEnd[i];
    }

    /** @return the largest distance of a ray's origin from the robot's origin, m */
    double maxOriginRadius() {
        return maxOriginRadius;
    }

    /** Places the fan for a robot at (x, y) with heading {@code yaw} (c = cos yaw, s = sin yaw). */
    void place(double x, double y, double yaw, double c, double s) {
        this.yaw = yaw;
        double[] lx = localX;
        double[] ly = localY;
        double[] lc = localCos;
        double[] ls = localSin;
        double[] wox = ox;
        double[] woy = oy;
        double[] wdx = dx;
        double[] wdy = dy;
        // four plain loops over local arrays, which the JIT can vectorise
        for (int i = 0; i < size; i++) {
            wox[i] = x + c * lx[i] - s * ly[i];
        }
        for (int i = 0; i < size; i++) {
            woy[i] = y + s * lx[i] + c * ly[i];
        }
        for (int i = 0; i < size; i++) {
            wdx[i] = c * lc[i] - s * ls[i];
        }
        for (int i = 0; i < size; i++) {
            wdy[i] = s * lc[i] + c * ls[i];
        }
    }

    /** @return the number of rays */
    public int size() {
        return size;
    }

    /** @return the range of every ray, m */
    public double range() {
        return range;
    }

    /** @return which sensor ray {@code i} belongs to (the sonar index, or the ray index for the laser) */
    public int sensorOf(int i) {
        return sensor[i];
    }

    /** @return ray {@code i}'s heading in the robot frame, radians */
    public double localAngle(int i) {
        return localAngle[i];
    }

    /** @return the heading the fan was last placed with, radians */
    double yaw() {
        return yaw;
    }

    /** @return world x of ray {@code i}'s origin after the last {@link #place} */
    public double originX(int i) {
        return ox[i];
    }

    /** @return world y of ray {@code i}'s origin after the last {@link #place} */
    public double originY(int i) {
        return oy[i];
    }

    /** @return world x of ray {@code i}'s direction after the last {@link #place} */
    public double directionX(int i) {
        return dx[i];
    }

    /** @return world y of ray {@code i}'s direction after the last {@link #place} */
    public double directionY(int i) {
        return dy[i];
    }
}

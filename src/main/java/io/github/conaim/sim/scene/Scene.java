package io.github.conaim.sim.scene;

import java.util.List;

/**
 * A validated scene: walls, obstacles, robots, start regions and world settings. Built by
 * {@link SceneLoader}; see {@code docs/scenes.md} for the file format.
 *
 * @param name         the scene's name
 * @param description  free text
 * @param source       where it was loaded from (file path or {@code classpath:scenes/x.json})
 * @param world        simulation settings
 * @param walls        walls, in file order
 * @param obstacles    obstacles, in file order
 * @param robots       robots, in file order; exactly one is {@link RobotRole#ATTENTIVE}
 * @param startRegions where random start positions are drawn
 * @param stimuli      moving objects, touch and sound sources; {@link Stimuli#NONE} if none
 */
public record Scene(String name, String description, String source, WorldSettings world, List<Wall> walls,
        List<Obstacle> obstacles, List<RobotSpec> robots, List<StartRegion> startRegions, Stimuli stimuli) {

    /** Keeps unmodifiable copies of the lists. */
    public Scene {
        walls = List.copyOf(walls);
        obstacles = List.copyOf(obstacles);
        robots = List.copyOf(robots);
        startRegions = List.copyOf(startRegions);
        stimuli = stimuli == null ? Stimuli.NONE : stimuli;
    }

    /** A scene without stimuli (the thesis scenes). */
    public Scene(String name, String description, String source, WorldSettings world, List<Wall> walls,
            List<Obstacle> obstacles, List<RobotSpec> robots, List<StartRegion> startRegions) {
        this(name, description, source, world, walls, obstacles, robots, startRegions, Stimuli.NONE);
    }

    /** @return the attentive robot */
    public RobotSpec attentive() {
        return robots.stream().filter(r -> r.role() == RobotRole.ATTENTIVE).findFirst()
                .orElseThrow(() -> new IllegalStateException("scene " + name + " has no attentive robot"));
    }

    /** @return a copy of this scene with other world settings */
    public Scene withWorld(WorldSettings settings) {
        return new Scene(name, description, source, settings, walls, obstacles, robots, startRegions, stimuli);
    }

    /**
     * The scene whose world steps {@code ms} per cycle, its sub-step count and noise kept: the
     * world sets the period of the body it simulates ({@code SimulatedBody.cyclePeriodMs()}), and so
     * of the mind built on it.
     *
     * @param ms simulated milliseconds per cycle
     * @return this scene when its world already steps {@code ms}, else a copy that does
     * @throws IllegalArgumentException if {@code ms} is out of {@link WorldSettings}' range, or its
     *         sub-steps would be too long
     */
    public Scene withCyclePeriodMs(int ms) {
        if (world.cyclePeriodMs() == ms) {
            return this;
        }
        return withWorld(new WorldSettings(ms, world.subSteps(), world.sonarNoiseStd(), world.laserNoiseStd()));
    }

    /** @return the axis-aligned bounds of walls, obstacles and start regions: {minX, minY, maxX, maxY} */
    public double[] bounds() {
        double[] b = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY,
            Double.NEGATIVE_INFINITY};
        for (Wall w : walls) {
            grow(b, w.x1(), w.y1(), 0);
            grow(b, w.x2(), w.y2(), 0);
        }
        for (Obstacle o : obstacles) {
            double r = 0;
            if (o instanceof Obstacle.Box bx) {
                r = Math.hypot(bx.width(), bx.height()) / 2;
            } else if (o instanceof Obstacle.Cylinder c) {
                r = c.radius();
            } else if (o instanceof Obstacle.Polygon p) {
                for (double[] v : p.vertices()) {
                    r = Math.max(r, Math.hypot(v[0], v[1]));
                }
            }
            grow(b, o.x(), o.y(), r);
        }
        for (StartRegion s : startRegions) {
            grow(b, s.minX(), s.minY(), 0);
            grow(b, s.maxX(), s.maxY(), 0);
        }
        if (!(b[0] <= b[2])) {
            return new double[] {-1, -1, 1, 1};
        }
        return b;
    }

    private static void grow(double[] b, double x, double y, double r) {
        b[0] = Math.min(b[0], x - r);
        b[1] = Math.min(b[1], y - r);
        b[2] = Math.max(b[2], x + r);
        b[3] = Math.max(b[3], y + r);
    }
}

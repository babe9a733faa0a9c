package io.github.conaim.sim;

import io.github.conaim.sim.scene.Scene;

/**
 * Throughput of one cognitive cycle of the world: 4 physics sub-steps plus the attentive robot's
 * sensing (8 sonar cones × 5 rays and 180 laser rays), with a chosen sensing path. The attentive
 * robot roams under the Braitenberg controller so the rays and contacts vary like in an episode.
 * Used by {@code conaim bench world} and the JMH benchmark; measures wall-clock time, so it is
 * never part of a deterministic run.
 */
public final class WorldBenchmark {

    /**
     * One measurement.
     *
     * @param mode        the sensing path
     * @param cycles      cycles run in the timed part
     * @param wallSeconds elapsed wall-clock seconds
     * @param cpuSeconds  CPU seconds of the measuring thread (less disturbed by other processes on
     *                    a shared machine), or NaN if the JVM cannot measure thread CPU time
     */
    public record Result(SensingMode mode, long cycles, double wallSeconds, double cpuSeconds) {

        /** @return cycles per wall-clock second */
        public double cyclesPerSecond() {
            return cycles / wallSeconds;
        }

        /** @return cycles per CPU second of the measuring thread */
        public double cyclesPerCpuSecond() {
            return cycles / cpuSeconds;
        }

        /** @return mean wall-clock nanoseconds per cycle */
        public double nsPerCycle() {
            return wallSeconds * 1e9 / cycles;
        }

        /** @return the sum of two measurements of the same mode */
        public Result plus(Result o) {
            return new Result(mode, cycles + o.cycles, wallSeconds + o.wallSeconds, cpuSeconds + o.cpuSeconds);
        }
    }

    private final PioneerWorld world;
    private final BraitenbergController driver = BraitenbergController.V_REP;
    private final double[] wheels = new double[2];
    private final long seed;
    private long resets;
    private double checksum;

    /**
     * @param scene the scene (the benchmark uses {@code static})
     * @param mode  the sensing path
     * @param seed  seed of the start pose
     */
    public WorldBenchmark(Scene scene, SensingMode mode, long seed) {
        this.world = new PioneerWorld(scene, PioneerModel.P3DX, mode, seed);
        this.seed = seed;
        world.resetRandom(seed);
    }

    /** @return the world being measured */
    public PioneerWorld world() {
        return world;
    }

    /** Runs one cognitive cycle: choose wheels from the sonars, 4 physics sub-steps, sense. */
    public void cycle() {
        Pioneer a = world.attentive();
        driver.wheels(a.sonar, wheels);
        a.setWheels(wheels[0], wheels[1]);
        world.step();
        checksum += a.sonar[3] + a.laser[90];
        if (world.isCollided()) {
            resets++;
            world.resetRandom(seed + resets);
        }
    }

    /** @return the running checksum of readings */
    public double checksum() {
        return checksum;
    }

    /**
     * Runs cycles for about {@code seconds} of wall-clock time.
     *
     * @param seconds how long to measure
     * @return the measurement
     */
    public Result measure(double seconds) {
        java.lang.management.ThreadMXBean threads = java.lang.management.ManagementFactory.getThreadMXBean();
        boolean cpu = threads.isCurrentThreadCpuTimeSupported();
        long budget = (long) (seconds * 1e9);
        long cpu0 = cpu ? threads.getCurrentThreadCpuTime() : 0;
        long start = System.nanoTime();
        long now = start;
        long cycles = 0;
        while (now - start < budget) {
            for (int i = 0; i < 64; i++) {
                cycle();
            }
            cycles += 64;
            now = System.nanoTime();
        }
        double cpuSeconds = cpu ? (threads.getCurrentThreadCpuTime() - cpu0) / 1e9 : Double.NaN;
        return new Result(world.mode(), cycles, (now - start) / 1e9, cpuSeconds);
    }
}

package io.github.conaim.sim.scene;

import io.github.conaim.core.Mind;
import io.github.conaim.core.io.Range;

/**
 * Simulation settings of a scene (SPEC §1, §3).
 *
 * @param cyclePeriodMs  simulated length of one cognitive cycle, ms (default 100)
 * @param subSteps       physics sub-steps per cycle (default 4, i.e. 25 ms each)
 * @param sonarNoiseStd  standard deviation of the Gaussian noise added to the attentive robot's
 *                       sonar readings, m (default 0: off)
 * @param laserNoiseStd  the same for the laser, m (default 0: off)
 */
public record WorldSettings(int cyclePeriodMs, int subSteps, double sonarNoiseStd, double laserNoiseStd) {

    /** The SPEC defaults: 100 ms cycles of 4 sub-steps, no noise. */
    public static final WorldSettings DEFAULT = new WorldSettings(Mind.DEFAULT_CYCLE_PERIOD_MS, 4, 0.0, 0.0);

    /**
     * @throws IllegalArgumentException if a value is outside its {@link Range}: cycle period
     *         {@link Range#CYCLE_PERIOD_MS}, sub-steps {@link Range#SUB_STEPS}, a sub-step at most
     *         {@link Range#SUB_STEP_MS}, noise {@link Range#NOISE_STD}
     */
    public WorldSettings {
        if (cyclePeriodMs <= 0 || subSteps <= 0) {
            throw new IllegalArgumentException("cyclePeriodMs and subSteps must be positive, got "
                    + cyclePeriodMs + ", " + subSteps);
        }
        if (!(sonarNoiseStd >= 0) || !(laserNoiseStd >= 0) || !Double.isFinite(sonarNoiseStd)
                || !Double.isFinite(laserNoiseStd)) {
            throw new IllegalArgumentException("noise standard deviations must be finite and >= 0");
        }
        Range.CYCLE_PERIOD_MS.require("cyclePeriodMs", cyclePeriodMs);
        Range.SUB_STEPS.require("subSteps", subSteps);
        Range.NOISE_STD.require("sonarNoise", sonarNoiseStd);
        Range.NOISE_STD.require("laserNoise", laserNoiseStd);
        String p = subStepProblem(cyclePeriodMs, subSteps);
        if (p != null) {
            throw new IllegalArgumentException(p);
        }
    }

    /**
     * @return null when cycles of {@code cyclePeriodMs} in {@code subSteps} physics steps make steps
     *         within {@link Range#SUB_STEP_MS}, else what is wrong
     */
    public static String subStepProblem(int cyclePeriodMs, int subSteps) {
        double ms = (double) cyclePeriodMs / subSteps;
        String p = Range.SUB_STEP_MS.problem(ms);
        return p == null ? null : "cyclePeriodMs " + cyclePeriodMs + " in " + subSteps + " sub-steps makes physics"
                + " steps of " + Range.format(ms) + " ms, which " + p.replace(", got " + Range.format(ms), "")
                + " (at the wheels' 12 rad/s the robot would pass through walls): raise world.subSteps";
    }

    /** @return the length of one physics sub-step, s */
    public double subStepSeconds() {
        return cyclePeriodMs / 1000.0 / subSteps;
    }

    /** @return a copy with the given noise levels */
    public WorldSettings withNoise(double sonarStd, double laserStd) {
        return new WorldSettings(cyclePeriodMs, subSteps, sonarStd, laserStd);
    }
}

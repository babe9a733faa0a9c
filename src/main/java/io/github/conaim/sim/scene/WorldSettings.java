package io.github.conaim.sim.scene;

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
    public static final WorldSettings DEFAULT = new WorldSettings(100, 4, 0.0, 0.0);

    /** @throws IllegalArgumentException if a value is out of range */
    public WorldSettings {
        if (cyclePeriodMs <= 0 || subSteps <= 0) {
            throw new IllegalArgumentException("cyclePeriodMs and subSteps must be positive, got "
                    + cyclePeriodMs + ", " + subSteps);
        }
        if (!(sonarNoiseStd >= 0) || !(laserNoiseStd >= 0) || !Double.isFinite(sonarNoiseStd)
                || !Double.isFinite(laserNoiseStd)) {
            throw new IllegalArgumentException("noise standard deviations must be finite and >= 0");
        }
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

package io.github.conaim.experiment;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * One independent run of a sweep: a configuration and a seed. Its results live in
 * {@code <out>/<slug>/seed-<seed>/}, so jobs can run anywhere and be merged later.
 *
 * @param configuration the experiment and mode
 * @param seed          the seed
 */
public record Job(Configuration configuration, long seed) {

    /** @return the folder of this job's results under {@code out} */
    public Path dir(Path out) {
        return out.resolve(configuration.slug()).resolve("seed-" + seed);
    }

    /**
     * Every configuration with seeds {@code firstSeed .. firstSeed + seeds - 1}, seed-major so that
     * the first seed's 14 runs finish first.
     */
    public static List<Job> sweep(List<Configuration> configurations, int seeds, long firstSeed) {
        if (seeds <= 0) {
            throw new IllegalArgumentException("--seeds must be positive, got " + seeds);
        }
        List<Job> jobs = new ArrayList<>();
        for (int s = 0; s < seeds; s++) {
            for (Configuration c : configurations) {
                jobs.add(new Job(c, firstSeed + s));
            }
        }
        return jobs;
    }

    @Override
    public String toString() {
        return configuration.slug() + "/seed-" + seed;
    }
}

package io.github.conaim.experiment.study;

import io.github.conaim.experiment.Configuration;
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

    /** The largest seed: 18 digits, as the result folders {@code seed-<n>} are read back. */
    public static final long MAX_SEED = 999_999_999_999_999_999L;

    /** Bytes a job of a list takes, about: the record and the list's slot. */
    static final long BYTES_PER_JOB = 64;

    /**
     * Checks a seed range before anything runs.
     *
     * @param first the first seed
     * @param count how many consecutive seeds
     * @throws IllegalArgumentException naming {@code --first-seed} / {@code --seeds} and the values
     */
    public static void checkSeeds(long first, long count) {
        if (count <= 0) {
            throw new IllegalArgumentException("--seeds must be positive, got " + count);
        }
        if (first < 0) {
            throw new IllegalArgumentException("--first-seed must not be negative, got " + first);
        }
        if (first > MAX_SEED || count - 1 > MAX_SEED - first) {
            throw new IllegalArgumentException("--first-seed " + first + " --seeds " + count + ": the last seed would be "
                    + (first > MAX_SEED || count - 1 > Long.MAX_VALUE - first ? "beyond " + Long.MAX_VALUE
                    : Long.toString(first + count - 1)) + ", and seeds go up to " + MAX_SEED
                    + " (18 digits, as result folders are named)");
        }
    }

    /** @return the folder of this job's results under {@code out} */
    public Path dir(Path out) {
        return out.resolve(configuration.slug()).resolve("seed-" + seed);
    }

    /**
     * Every configuration with seeds {@code firstSeed .. firstSeed + seeds - 1}, seed-major so that
     * the first seed's 14 runs finish first.
     */
    public static List<Job> sweep(List<Configuration> configurations, int seeds, long firstSeed) {
        checkSeeds(firstSeed, seeds);
        io.github.conaim.core.io.MemoryBudget.require("--seeds " + seeds + ": a list of " + (long) seeds
                * configurations.size() + " jobs", io.github.conaim.core.io.MemoryBudget.times(seeds,
                configurations.size(), BYTES_PER_JOB));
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

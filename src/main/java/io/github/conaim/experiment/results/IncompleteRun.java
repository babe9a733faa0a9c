package io.github.conaim.experiment.results;

import io.github.conaim.experiment.Configuration;
import java.nio.file.Path;
import java.util.Objects;

/**
 * A run folder without {@code summary.json}: the run did not finish (or is still running).
 *
 * @param dir           the folder
 * @param configuration the configuration its path names
 * @param seed          the seed its path names
 * @param reason        what is there and what is missing
 */
public record IncompleteRun(Path dir, Configuration configuration, long seed, String reason) {

    /** @throws NullPointerException if a part is null */
    public IncompleteRun {
        Objects.requireNonNull(dir, "dir");
        Objects.requireNonNull(configuration, "configuration");
        Objects.requireNonNull(reason, "reason");
    }
}

package io.github.conaim.experiment.results;

import java.nio.file.Path;
import java.util.Objects;

/**
 * A complete run read from its folder.
 *
 * @param dir    the run's folder, {@code <out>/<slug>/seed-<n>}
 * @param result what it holds
 */
public record StoredRun(Path dir, RunResult result) {

    /** @throws NullPointerException if a part is null */
    public StoredRun {
        Objects.requireNonNull(dir, "dir");
        Objects.requireNonNull(result, "result");
    }
}

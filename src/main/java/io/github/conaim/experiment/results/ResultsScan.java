package io.github.conaim.experiment.results;

import io.github.conaim.experiment.Configuration;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The runs found under one or more result folders.
 *
 * @param runs       complete runs, in {@link Configuration#order()} then by seed
 * @param incomplete folders of runs that did not finish, in the same order
 */
public record ResultsScan(List<StoredRun> runs, List<IncompleteRun> incomplete) {

    /** Copies the lists. */
    public ResultsScan {
        runs = List.copyOf(runs);
        incomplete = List.copyOf(incomplete);
    }

    /** @return the complete runs grouped by configuration, in {@link Configuration#order()} */
    public Map<Configuration, List<StoredRun>> byConfiguration() {
        Map<Configuration, List<StoredRun>> grouped = new java.util.TreeMap<>(Configuration.order());
        for (StoredRun r : runs) {
            grouped.computeIfAbsent(r.result().configuration(), c -> new ArrayList<>()).add(r);
        }
        Map<Configuration, List<StoredRun>> out = new LinkedHashMap<>();
        grouped.forEach((c, of) -> out.put(c, List.copyOf(of)));
        return out;
    }
}

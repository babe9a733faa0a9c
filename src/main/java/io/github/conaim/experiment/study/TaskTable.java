package io.github.conaim.experiment.study;

import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.results.ResultsScan;
import io.github.conaim.experiment.results.RunResult;
import io.github.conaim.experiment.results.StoredRun;
import io.github.conaim.sim.scene.Scene;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.Callable;
import java.util.concurrent.ConcurrentHashMap;

/**
 * The task scores of a set of stored runs, one row per configuration: each run (one seed) scored
 * by {@link TaskScore} against its untrained twin and the reflex explorer, which are made here
 * from the run's own parameters ({@link TaskReferences}). A configuration's seeds are its runs.
 *
 * @param rows     one per configuration scored, in the scan's order
 * @param unscored the configurations whose references cannot be made here, each with the reason
 *                 (an encoder of one's own that a stored definition only names)
 */
public record TaskTable(List<Row> rows, Map<Configuration, String> unscored) {

    /**
     * One configuration's scores.
     *
     * @param configuration the configuration
     * @param summary       its seeds' task scores
     */
    public record Row(Configuration configuration, TaskScore.Summary summary) {
    }

    /** Copies the rows. */
    public TaskTable {
        rows = List.copyOf(rows);
        unscored = java.util.Collections.unmodifiableMap(new java.util.LinkedHashMap<>(unscored));
    }

    /**
     * Scores every configuration of a scan, making the references on worker threads.
     *
     * @param scan       the stored runs
     * @param references where the twins and reflex runs come from
     * @param threads    worker threads, positive
     * @return the table
     * @throws InterruptedException when interrupted while the references are made
     */
    public static TaskTable of(ResultsScan scan, TaskReferences references, int threads) throws InterruptedException {
        Map<String, Scene> scenes = new ConcurrentHashMap<>();
        List<Row> rows = new ArrayList<>();
        Map<Configuration, String> unscored = new java.util.LinkedHashMap<>();
        for (Map.Entry<Configuration, List<StoredRun>> e : scan.byConfiguration().entrySet()) {
            Configuration c = e.getKey();
            List<StoredRun> runs = new ArrayList<>(e.getValue());
            runs.sort(Comparator.comparingLong(r -> r.result().seed()));
            List<Callable<TaskScore>> tasks = new ArrayList<>();
            for (StoredRun r : runs) {
                RunResult x = r.result();
                tasks.add(() -> references.score(c, x.config(),
                        scenes.computeIfAbsent(c.experiment().scene(), k -> c.experiment().loadScene()), x.seed(),
                        x.test()));
            }
            if (tasks.isEmpty()) {
                continue;
            }
            try {
                rows.add(new Row(c, new TaskScore.Summary(JobPool.runAll(tasks, threads, "conaim-task"))));
            } catch (UnsupportedOperationException unbuildable) {
                unscored.put(c, unbuildable.getMessage()); // the twin's encoder cannot be built from a name
            }
        }
        return new TaskTable(rows, unscored);
    }

    /** @return the row of a configuration */
    public Optional<Row> row(Configuration c) {
        return rows.stream().filter(r -> r.configuration().equals(c)).findFirst();
    }

    /**
     * The order that ranks rows: the higher median task score, then the lower collision rate, then
     * the higher forward share.
     */
    public static final Comparator<Row> RANK = Comparator.comparingDouble((Row r) -> -r.summary().median())
            .thenComparingDouble(r -> r.summary().collisionRate())
            .thenComparingDouble(r -> -r.summary().forwardShare());

    /**
     * @param attentive whether to rank the attentive configurations or the others
     * @return the best row of the kind by {@link #RANK}, among those with a defined median
     */
    public Optional<Row> best(boolean attentive) {
        return rows.stream().filter(r -> r.configuration().experiment().attentive() == attentive)
                .filter(r -> !Double.isNaN(r.summary().median()))
                .min(RANK);
    }
}

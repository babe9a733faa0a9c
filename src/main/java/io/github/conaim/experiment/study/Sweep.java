package io.github.conaim.experiment.study;

import io.github.conaim.core.io.AtomicFiles;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.results.ResultsLock;
import io.github.conaim.experiment.results.ResultsStore;
import io.github.conaim.experiment.results.RunIdentity;
import io.github.conaim.experiment.results.RunResult;
import io.github.conaim.experiment.results.StoredIdentity;
import io.github.conaim.experiment.run.Checkpoint;
import io.github.conaim.experiment.run.ExperimentRun;
import io.github.conaim.sim.scene.Scene;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.HexFormat;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;

/**
 * Runs a {@link SweepDesign}. The unit of work is a {@link TrainingJob}: one configuration, one
 * seed and one set of training parameters, trained once and then tested under every test variant
 * (and with an untrained twin) of every setting that shares them. Parameters are first normalised
 * for the configuration ({@link ExperimentConfig#effectiveFor}), so settings that make the same
 * agent share their runs.
 *
 * <p>Layout under the output folder:
 * <ul>
 *   <li>{@code design.json}: the expanded design (settings, their levels, the jobs);</li>
 *   <li>{@code train/<slug>/seed-<n>/<key>/checkpoint/}: the training checkpoints of a job;</li>
 *   <li>{@code runs/<setting>/<slug>/seed-<n>/}: a complete run of a setting (the format of
 *       docs/results.md, the training metrics included, without checkpoints);</li>
 *   <li>{@code untrained/<setting>/<slug>/seed-<n>/}: its untrained twin.</li>
 * </ul>
 * Every job is deterministic and independent: complete folders are skipped, training resumes from
 * its checkpoint, and jobs may run in any order, in threads or in separate processes. A folder
 * counts as complete only when its run was made with the job's configuration, seed and parameters
 * ({@link StoredIdentity}); one made otherwise is refused, never reused. A job runs holding the
 * {@link ResultsLock} of its training folder, so two processes never run one job at once, and a
 * job listed twice runs once.
 */
public final class Sweep {

    /** The expanded design's file in the output folder. */
    public static final String DESIGN_FILE = "design.json";

    private final SweepDesign design;
    private final Path out;
    private final List<TrainingJob> jobs;
    private final Map<String, Scene> scenes = new HashMap<>();

    /**
     * One training run and what is tested from it.
     *
     * @param index         its number in the sweep, from 0
     * @param configuration the configuration
     * @param seed          the seed
     * @param training      the normalised training parameters (test-phase fields at their defaults)
     * @param key           a digest of {@code training}, naming its folder
     * @param targets       the settings' runs it produces
     */
    public record TrainingJob(int index, Configuration configuration, long seed, ExperimentConfig training, String key,
            List<Target> targets) {

        @Override
        public String toString() {
            return "job " + index + " (" + configuration.slug() + ", seed " + seed + ", " + targets.size() + " runs)";
        }
    }

    /**
     * One setting's run of a configuration and seed.
     *
     * @param setting the setting's id ({@code t07-p2})
     * @param params  its normalised parameters
     */
    public record Target(String setting, ExperimentConfig params) {
    }

    /** Told as jobs finish. */
    public interface Listener {
        /** A job finished; {@code ran} runs were made, the others copied or already complete. */
        void finished(TrainingJob job, int ran, double wallSeconds);
    }

    /**
     * @param design the design
     * @param out    the output folder
     */
    public Sweep(SweepDesign design, Path out) {
        this.design = design;
        this.out = out;
        this.jobs = enumerate(design);
    }

    /** @return every training job, in a fixed order (seed, then setting, then configuration) */
    public List<TrainingJob> jobs() {
        return jobs;
    }

    /** @return the design */
    public SweepDesign design() {
        return design;
    }

    private static List<TrainingJob> enumerate(SweepDesign d) {
        Map<String, TrainingJob> byKey = new LinkedHashMap<>();
        Map<String, List<Target>> targets = new HashMap<>();
        for (long seed : d.seeds()) {
            for (SweepDesign.Setting s : d.settings()) {
                for (SweepDesign.Setting t : d.tests()) {
                    for (Configuration c : d.configurations()) {
                        ExperimentConfig p = d.params(s, t).effectiveFor(c);
                        ExperimentConfig training = trainingPart(p);
                        String json = training.toJson();
                        String k = c.slug() + "/" + seed + "/" + json;
                        byKey.computeIfAbsent(k, x -> new TrainingJob(byKey.size(), c, seed, training, digest(json),
                                List.of()));
                        targets.computeIfAbsent(k, x -> new ArrayList<>()).add(new Target(SweepDesign.id(s, t), p));
                    }
                }
            }
        }
        List<TrainingJob> out = new ArrayList<>();
        for (Map.Entry<String, TrainingJob> e : byKey.entrySet()) {
            TrainingJob j = e.getValue();
            out.add(new TrainingJob(j.index(), j.configuration(), j.seed(), j.training(), j.key(),
                    List.copyOf(targets.get(e.getKey()))));
        }
        return List.copyOf(out);
    }

    private static ExperimentConfig trainingPart(ExperimentConfig p) {
        ExperimentConfig d = ExperimentConfig.defaults();
        return p.toBuilder().testRuns(0).testMaxActions(d.protocol().testMaxActions()).testEpsilon(d.learner().exploration().testEpsilon())
                .testLearning(d.protocol().testLearning()).build();
    }

    private static String digest(String text) {
        try {
            byte[] h = MessageDigest.getInstance("SHA-256").digest(text.getBytes(StandardCharsets.UTF_8));
            return HexFormat.of().formatHex(h, 0, 6);
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException(e);
        }
    }

    /** @return the folder of a setting's run */
    public Path runDir(String setting, Configuration c, long seed) {
        return out.resolve("runs").resolve(setting).resolve(c.slug()).resolve("seed-" + seed);
    }

    /** @return the folder of a setting's untrained twin */
    public Path untrainedDir(String setting, Configuration c, long seed) {
        return out.resolve("untrained").resolve(setting).resolve(c.slug()).resolve("seed-" + seed);
    }

    private Path trainDir(TrainingJob j) {
        return out.resolve("train").resolve(j.configuration().slug()).resolve("seed-" + j.seed()).resolve(j.key());
    }

    /**
     * @return whether every run of the job is complete, with the job's parameters
     * @throws IllegalArgumentException naming the folder and the field, when one of its folders holds
     *                                  a complete run of other parameters, configuration or seed
     */
    public boolean isComplete(TrainingJob j) {
        boolean all = true;
        for (Target t : j.targets()) {
            all &= done(runDir(t.setting(), j.configuration(), j.seed()), j, t.params());
            if (design.untrainedTwins()) {
                all &= done(untrainedDir(t.setting(), j.configuration(), j.seed()), j, untrained(t.params()));
            }
        }
        return all;
    }

    private boolean done(Path dir, TrainingJob j, ExperimentConfig params) {
        return StoredIdentity.isCompleteWith(dir, j.configuration(), j.seed(), params, scene(j.configuration()),
                trainDir(j).resolve(Reproduction.CHECKPOINT_DIR));
    }

    private static ExperimentConfig untrained(ExperimentConfig params) {
        return params.toBuilder().episodes(0).build();
    }

    /**
     * Checks, before anything runs or is written, what {@link #run} would refuse: a folder of the
     * jobs holding a complete run made otherwise.
     *
     * @throws IllegalArgumentException naming the first such folder and the field
     */
    public void checkStored(List<TrainingJob> jobs) {
        for (TrainingJob j : jobs) {
            isComplete(j);
        }
    }

    /** Writes {@value #DESIGN_FILE}, the expanded design, atomically. */
    public void writeDesign() {
        StringBuilder b = new StringBuilder();
        b.append("{\n  \"name\": ").append(quote(design.name())).append(",\n  \"settings\": [\n");
        for (int i = 0; i < design.settings().size(); i++) {
            SweepDesign.Setting s = design.settings().get(i);
            b.append("    {\"id\": ").append(quote(s.id())).append(", \"levels\": ").append(levels(s)).append('}')
                    .append(i + 1 < design.settings().size() ? ",\n" : "\n");
        }
        b.append("  ],\n  \"tests\": [\n");
        for (int i = 0; i < design.tests().size(); i++) {
            SweepDesign.Setting s = design.tests().get(i);
            b.append("    {\"id\": ").append(quote(s.id())).append(", \"levels\": ").append(levels(s)).append('}')
                    .append(i + 1 < design.tests().size() ? ",\n" : "\n");
        }
        b.append("  ],\n  \"configurations\": [");
        for (int i = 0; i < design.configurations().size(); i++) {
            b.append(i > 0 ? ", " : "").append(quote(design.configurations().get(i).slug()));
        }
        b.append("],\n  \"seeds\": ").append(design.seeds()).append(",\n  \"jobs\": ").append(jobs.size())
                .append(",\n  \"untrainedTwins\": ").append(design.untrainedTwins()).append("\n}\n");
        AtomicFiles.writeString(out.resolve(DESIGN_FILE), b.toString());
    }

    private static String levels(SweepDesign.Setting s) {
        StringBuilder b = new StringBuilder("{");
        int i = 0;
        for (Map.Entry<String, String> e : s.levels().entrySet()) {
            b.append(i++ > 0 ? ", " : "").append(quote(e.getKey())).append(": ").append(quote(e.getValue()));
        }
        return b.append('}').toString();
    }

    private static String quote(String s) {
        return "\"" + s.replace("\\", "\\\\").replace("\"", "\\\"") + "\"";
    }

    /**
     * Runs one job in the calling thread: trains (or resumes, or reuses a complete training), then
     * makes every run and twin not yet complete.
     *
     * @return how many runs it made (copies and complete ones not counted)
     */
    public int run(TrainingJob j) {
        if (isComplete(j)) {
            return 0;
        }
        try (ResultsLock lock = ResultsLock.acquire(trainDir(j))) {
            return isComplete(j) ? 0 : runLocked(j);
        }
    }

    private int runLocked(TrainingJob j) {
        Scene scene = scene(j.configuration());
        Path trainCheckpoints = trainDir(j).resolve(Reproduction.CHECKPOINT_DIR);
        io.github.conaim.core.io.AtomicFiles.removeLeftovers(trainCheckpoints);
        io.github.conaim.experiment.results.RunCheck.requireInterrupted(trainDir(j), j.configuration().experiment());
        io.github.conaim.experiment.results.StoredDefinition.writeDefinition(trainDir(j), j.configuration().experiment());
        Checkpoint c = Checkpoint.read(trainCheckpoints, Checkpoint.Identity.of(j.seed(), j.configuration(),
                j.training().protocol().runScene(scene)));
        if (c == null || c.nextEpisode() < j.training().episodes()) {
            new ExperimentRun(j.configuration(), j.training(), scene, j.seed(), trainCheckpoints).run();
        }
        int ran = 0;
        Map<String, Path> made = new HashMap<>();
        Map<String, Path> twins = new HashMap<>();
        for (Target t : j.targets()) {
            Path dir = runDir(t.setting(), j.configuration(), j.seed());
            String k = t.params().toJson();
            if (!done(dir, j, t.params())) {
                Path same = made.get(k);
                if (same != null) {
                    copyRun(same, dir);
                } else {
                    test(j, t.params(), scene, trainCheckpoints, out.resolve("runs").resolve(t.setting()));
                    ran++;
                }
            }
            made.putIfAbsent(k, dir);
            if (design.untrainedTwins()) {
                Path twin = untrainedDir(t.setting(), j.configuration(), j.seed());
                ExperimentConfig u = untrained(t.params());
                String uk = u.toJson();
                if (!done(twin, j, u)) {
                    Path same = twins.get(uk);
                    if (same != null) {
                        copyRun(same, twin);
                    } else {
                        ExperimentRun.Output o = new ExperimentRun(j.configuration(), u, scene, j.seed(), null).run();
                        ResultsStore.write(out.resolve("untrained").resolve(t.setting()), RunResult.of(o, 0.0),
                                RunIdentity.of(j.configuration(), j.seed(), scene));
                        ran++;
                    }
                }
                twins.putIfAbsent(uk, twin);
            }
        }
        return ran;
    }

    private void test(TrainingJob j, ExperimentConfig params, Scene scene, Path trainCheckpoints, Path root) {
        Path dir = root.resolve(j.configuration().slug()).resolve("seed-" + j.seed());
        Path cp = dir.resolve(Reproduction.CHECKPOINT_DIR);
        try {
            deleteTree(cp);
            Files.createDirectories(cp);
            try (Stream<Path> files = Files.list(trainCheckpoints)) {
                for (Path f : (Iterable<Path>) files::iterator) {
                    Files.copy(f, cp.resolve(f.getFileName()), StandardCopyOption.REPLACE_EXISTING);
                }
            }
            long t0 = System.nanoTime();
            ExperimentRun.Output o = new ExperimentRun(j.configuration(), params, scene, j.seed(), cp).run();
            ResultsStore.write(root, RunResult.of(o, (System.nanoTime() - t0) / 1e9),
                    RunIdentity.of(j.configuration(), j.seed(), scene));
            deleteTree(cp);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot test in " + dir + ": " + e.getMessage(), e);
        }
    }

    /** Copies a complete run folder; its summary last, so that the copy is complete only when whole. */
    private static void copyRun(Path from, Path to) {
        try {
            Files.createDirectories(to);
            List<Path> files;
            try (Stream<Path> s = Files.list(from)) {
                files = s.filter(Files::isRegularFile).sorted(Comparator.comparing(
                        p -> p.getFileName().toString().equals(ResultsStore.SUMMARY) ? 1 : 0)).toList();
            }
            for (Path f : files) {
                Path tmp = to.resolve(f.getFileName() + ".tmp");
                Files.copy(f, tmp, StandardCopyOption.REPLACE_EXISTING);
                Files.move(tmp, to.resolve(f.getFileName()), StandardCopyOption.REPLACE_EXISTING,
                        StandardCopyOption.ATOMIC_MOVE);
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot copy " + from + " to " + to + ": " + e.getMessage(), e);
        }
    }

    private static void deleteTree(Path dir) throws IOException {
        if (!Files.exists(dir)) {
            return;
        }
        try (Stream<Path> s = Files.walk(dir)) {
            for (Path p : s.sorted(Comparator.reverseOrder()).toList()) {
                Files.delete(p);
            }
        }
    }

    /**
     * Runs jobs on worker threads; the first failure stops the others.
     *
     * @param jobs     the jobs to run (e.g. {@link #jobs()}, or one of them)
     * @param threads  worker threads, positive
     * @param listener told as each finishes
     */
    public void runAll(List<TrainingJob> jobs, int threads, Listener listener) throws InterruptedException {
        if (threads <= 0) {
            throw new IllegalArgumentException("--jobs must be positive, got " + threads);
        }
        jobs = List.copyOf(new java.util.LinkedHashSet<>(jobs)); // a job listed twice runs once
        checkStored(jobs);
        int parallel = Math.min(threads, Math.max(1, jobs.size()));
        long most = 0;
        for (TrainingJob j : jobs) {
            scene(j.configuration());
            most = Math.max(most, io.github.conaim.experiment.QTableBudget.bytes(j.training(), j.configuration()));
        }
        io.github.conaim.core.io.MemoryBudget.require("the sweep's largest Q table (field 'tau') × " + parallel
                + " jobs in parallel (--jobs)", io.github.conaim.core.io.MemoryBudget.times(most, parallel));
        List<java.util.concurrent.Callable<Object>> tasks = new ArrayList<>();
        for (TrainingJob j : jobs) {
            tasks.add(() -> {
                long t0 = System.nanoTime();
                int ran = run(j);
                listener.finished(j, ran, (System.nanoTime() - t0) / 1e9);
                return null;
            });
        }
        JobPool.runAll(tasks, threads, "conaim-sweep");
    }

    private synchronized Scene scene(Configuration c) {
        return scenes.computeIfAbsent(c.experiment().scene(), name -> c.experiment().loadScene());
    }
}

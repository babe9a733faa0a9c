package io.github.conaim.experiment.study;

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
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Runs the jobs of a sweep, in parallel across worker threads, each job independent and
 * deterministic, and stores each finished run under {@code <out>/<slug>/seed-<n>/}. Runs that
 * are already complete are skipped; interrupted ones resume from their checkpoint when asked to.
 */
public final class Reproduction {

    private static final Logger LOG = LoggerFactory.getLogger(Reproduction.class);
    /** Name of the checkpoint folder inside a run's folder. */
    public static final String CHECKPOINT_DIR = "checkpoint";

    /** Told as jobs advance, from the worker threads. */
    public interface Listener {
        /** A job's episode or test run finished. */
        void progress(Job job, String phase, int done, int total, double recentMeanReward);

        /** A job finished and its results are stored. */
        default void finished(Job job, RunResult result) {
        }

        /** A job was skipped because its results were already complete. */
        default void skipped(Job job) {
        }
    }

    private final ExperimentConfig params;
    private java.util.function.Function<Configuration, ExperimentConfig> perConfiguration;
    private final Path out;
    private final boolean resume;
    private final Map<String, Scene> scenes = new HashMap<>();
    private String body;
    private java.util.function.Function<? super Scene, ? extends io.github.conaim.robot.SimulatedBody> bodies;

    /**
     * @param params the parameters of every job
     * @param out    the results root
     * @param resume whether an interrupted run may continue from its checkpoint
     */
    public Reproduction(ExperimentConfig params, Path out, boolean resume) {
        this.params = Objects.requireNonNull(params, "params");
        this.out = out;
        this.resume = resume;
    }

    /**
     * Runs every job on another body than our own world (e.g. CoppeliaSim). A run records its body:
     * its scene is named {@code <scene>@<body>}, so its identity ({@code identity.json}, the
     * checkpoints' digests) differs from a run of the same job in our world, and neither is taken
     * for the other. Runs in our world are stored as before.
     *
     * @param name    the body's name, e.g. {@code coppelia}: letters, digits and '-'
     * @param factory makes the body of a run from its scene (renamed as above)
     * @return this reproduction
     */
    public Reproduction withBody(String name, java.util.function.Function<? super Scene,
            ? extends io.github.conaim.robot.SimulatedBody> factory) {
        if (name == null || !name.matches("[A-Za-z0-9-]+")) {
            throw new IllegalArgumentException("a body's name is letters, digits and '-', got '" + name + "'");
        }
        this.body = name;
        this.bodies = Objects.requireNonNull(factory, "factory");
        return this;
    }

    /**
     * Gives each configuration parameters of its own (a profile's {@code config(Configuration)}),
     * in place of the one set this reproduction was made with.
     *
     * @param f the parameters of each configuration
     * @return this reproduction
     */
    public Reproduction withParameters(java.util.function.Function<Configuration, ExperimentConfig> f) {
        this.perConfiguration = Objects.requireNonNull(f, "f");
        return this;
    }

    /** @return the parameters a configuration's jobs run with */
    public ExperimentConfig params(Configuration c) {
        return perConfiguration == null ? params : Objects.requireNonNull(perConfiguration.apply(c), "parameters");
    }

    /**
     * Runs one job in the calling thread and stores its results.
     *
     * @return its results, or null when they were already complete
     * @throws IllegalArgumentException if the job has a checkpoint and resuming was not asked for, or
     *                                  its folder holds a complete run made with other parameters
     */
    public RunResult runJob(Job job, Listener listener) {
        Path dir = job.dir(out);
        if (ResultsStore.isComplete(dir)) {
            requireSameParameters(job, dir);
            listener.skipped(job);
            return null;
        }
        Path checkpoints = dir.resolve(CHECKPOINT_DIR);
        RunResult r;
        double wall;
        try (ResultsLock lock = ResultsLock.acquire(dir)) {
            if (ResultsStore.isComplete(dir)) { // another run finished it while this one waited for the lock
                requireSameParameters(job, dir);
                listener.skipped(job);
                return null;
            }
            int left = io.github.conaim.core.io.AtomicFiles.removeLeftovers(dir)
                    + io.github.conaim.core.io.AtomicFiles.removeLeftovers(checkpoints);
            if (left > 0) {
                LOG.info("{}: removed {} temporary files an interrupted run left", dir, left);
            }
            if (!resume && Files.exists(checkpoints.resolve(Checkpoint.MARKER))) {
                throw interrupted(dir, false);
            }
            io.github.conaim.experiment.results.RunCheck.requireInterrupted(dir, job.configuration().experiment());
            io.github.conaim.experiment.results.StoredDefinition.writeDefinition(dir, job.configuration().experiment());
            long t0 = System.nanoTime();
            ExperimentRun run = new ExperimentRun(job.configuration(), params(job.configuration()), scene(job), job.seed(),
                    checkpoints)
                    .withProgress((phase, done, total, mean) -> listener.progress(job, phase, done, total, mean));
            ExperimentRun.Output o = (bodies == null ? run : run.withBody(bodies)).run();
            wall = (System.nanoTime() - t0) / 1e9;
            r = RunResult.of(o, wall);
            ResultsStore.write(out, r, RunIdentity.of(job.configuration(), job.seed(), scene(job)));
        }
        listener.finished(job, r);
        LOG.info("{}: {} cycles in {} s", job, r.totalCycles(), String.format("%.1f", wall));
        return r;
    }

    /**
     * Checks, before anything runs, what {@link #runJob} would refuse: a complete run made with other
     * parameters, or an interrupted run when resuming was not asked for.
     *
     * @throws IllegalArgumentException naming the first such folder
     */
    public void checkStored(List<Job> jobs) {
        for (Job job : jobs) {
            Path dir = job.dir(out);
            if (ResultsStore.isComplete(dir)) {
                requireSameParameters(job, dir);
            } else if (resume) {
                io.github.conaim.experiment.results.RunCheck.requireInterrupted(dir, job.configuration().experiment());
            } else if (Files.exists(dir.resolve(CHECKPOINT_DIR).resolve(Checkpoint.MARKER))) {
                IllegalArgumentException e = interrupted(dir, true);
                if (ResultsStore.isComplete(dir)) {
                    requireSameParameters(job, dir); // a live run finished between the two looks
                } else {
                    throw e;
                }
            }
        }
    }

    /**
     * Runs the jobs on {@code threads} workers; the first failure stops the others.
     *
     * @return the results of the jobs that ran (skipped ones are absent)
     */
    public List<RunResult> runAll(List<Job> jobs, int threads, Listener listener) throws InterruptedException {
        if (threads <= 0) {
            throw new IllegalArgumentException("--jobs must be positive, got " + threads);
        }
        List<Configuration> configurations = new ArrayList<>();
        for (Job j : jobs) {
            scene(j); // load (and validate) every scene before any work starts
            params(j.configuration()).protocol().runScene(scene(j));
            configurations.add(j.configuration());
        }
        for (Configuration c : new java.util.LinkedHashSet<>(configurations)) {
            io.github.conaim.experiment.QTableBudget.require(params(c), List.of(c), Math.min(threads,
                    Math.max(1, jobs.size())));
        }
        List<java.util.concurrent.Callable<RunResult>> tasks = new ArrayList<>();
        for (Job j : jobs) {
            tasks.add(() -> runJob(j, listener));
        }
        List<RunResult> results = new ArrayList<>();
        for (RunResult r : JobPool.runAll(tasks, threads, "conaim-job")) {
            if (r != null) {
                results.add(r);
            }
        }
        return results;
    }

    /** A complete run counts as this job's only if it was made with these parameters. */
    private void requireSameParameters(Job job, Path dir) {
        StoredIdentity.requireSame(dir, job.configuration(), job.seed(), params(job.configuration()), scene(job));
    }

    /**
     * An interrupted run, or a live one: only the first may be resumed or removed.
     *
     * @param checkLive whether another process may hold the folder (false once this one holds its lock)
     */
    private static IllegalArgumentException interrupted(Path dir, boolean checkLive) {
        String live = checkLive ? ResultsLock.liveHolder(dir) : null;
        if (live != null) {
            return new IllegalArgumentException(live);
        }
        return new IllegalArgumentException(dir + ": an interrupted run is there; pass --resume"
                + " to continue it, or remove the folder to start again");
    }

    private synchronized Scene scene(Job job) {
        return scenes.computeIfAbsent(job.configuration().experiment().scene(), name -> {
            Scene s = job.configuration().experiment().loadScene();
            return body == null ? s : new Scene(s.name() + "@" + body, s.description(), s.source(), s.world(), s.walls(),
                    s.obstacles(), s.robots(), s.startRegions(), s.stimuli());
        });
    }
}

package io.github.conaim.experiment.run;

import io.github.conaim.agent.Episode;
import io.github.conaim.agent.EpisodicAgent;
import io.github.conaim.agent.LearningAgent;
import io.github.conaim.core.SimulatedClock;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.Seeds;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.LearnerCodelet;
import io.github.conaim.robot.Pose;
import io.github.conaim.robot.SimulatedBody;
import io.github.conaim.sensory.TimedMap;
import io.github.conaim.sim.PioneerWorld;
import io.github.conaim.sim.SimOutsideCommunication;
import io.github.conaim.sim.scene.Scene;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * A trained agent driving greedily, one cognitive cycle at a time, for a viewer: the test phase of
 * SPEC §6 (ε = 0, Q frozen) on the table of a run's checkpoint, episode after episode. Episode k
 * starts from the pose of the run's test run k, and the learner's generator and clock are those of
 * the checkpoint, so from a run's final checkpoint episode 0 is that run's test run 0, pose for pose.
 * An episode ends at a collision or at {@code testMaxActions} actions; the next {@link #cycle()}
 * begins the next one, so the last pose of an episode can still be drawn.
 *
 * <p>Deterministic: no wall clock. The live viewer decides when to call {@link #cycle()}.
 */
public final class GreedyDrive {

    private final Configuration configuration;
    private final ExperimentConfig params;
    private final long seed;
    private final SimulatedBody body;
    private final LearningAgent agent;
    private final LearnerCodelet learner;
    private final List<Pose> trajectory = new ArrayList<>();
    private final int[] actionCounts;
    private int episode = -1;
    private Episode current;
    private boolean lastCollided;
    private int episodesEnded;
    private int collisions;
    private long cyclesDone;

    private GreedyDrive(Configuration configuration, ExperimentConfig params, Scene scene, long seed,
            java.util.function.Function<? super Scene, ? extends SimulatedBody> bodies) {
        this.configuration = configuration;
        this.params = Objects.requireNonNull(params, "params");
        this.seed = seed;
        this.body = Objects.requireNonNull(bodies.apply(this.params.protocol().runScene(scene)), "body");
        if (!(body instanceof io.github.conaim.robot.PoseSensor)) {
            throw new IllegalArgumentException("the body " + body.getClass().getName() + " has no pose (PoseSensor)");
        }
        this.agent = LearningAgent.build(this.params.agentSpec(configuration), body, Seeds.derive(seed, "learner", 0));
        this.learner = agent.learner();
        this.actionCounts = new int[configuration.experiment().actions().size()];
    }

    /**
     * The agent on the table of the checkpoint in {@code checkpointDir}.
     *
     * @param params the parameters the checkpoint was made with (its {@link Checkpoint#configJson()})
     * @throws IllegalArgumentException when there is no checkpoint, it is another run's, or its table does not fit
     */
    public static GreedyDrive fromCheckpoint(Configuration configuration, ExperimentConfig params, Scene scene,
            long seed, Path checkpointDir) {
        return fromCheckpoint(configuration, params, scene, seed, checkpointDir, SimOutsideCommunication::of);
    }

    /**
     * The agent on the table of the checkpoint in {@code checkpointDir}, driving another body than
     * the dyn4j Pioneer of the scene (e.g. the Pioneer in CoppeliaSim); the checkpoint is still the
     * run's of {@code scene}.
     *
     * @param bodies makes the body from the run's scene
     */
    public static GreedyDrive fromCheckpoint(Configuration configuration, ExperimentConfig params, Scene scene,
            long seed, Path checkpointDir, java.util.function.Function<? super Scene, ? extends SimulatedBody> bodies) {
        Checkpoint c = Checkpoint.read(checkpointDir, Checkpoint.Identity.of(seed, configuration,
                params.protocol().runScene(scene))); // only the run's own table
        if (c == null) {
            throw new IllegalArgumentException(checkpointDir + ": no checkpoint (" + Checkpoint.MARKER + ") there");
        }
        GreedyDrive d = new GreedyDrive(configuration, params, scene, seed, bodies);
        try {
            d.agent.q().recoverQ(checkpointDir.resolve(c.qFile()));
        } catch (IOException e) {
            throw new IllegalArgumentException(checkpointDir.resolve(c.qFile()) + ": " + e.getMessage(), e);
        }
        d.agent.q().setRandomState(c.learnerState());
        ((SimulatedClock) d.agent.mind().getClock()).reset(c.clockMs());
        d.learner.setLearning(d.params.protocol().testLearning());
        d.agent.exploreForTesting(); // the spec's test ε, params.testEpsilon()
        return d;
    }

    /** Runs one cognitive cycle and the world's step after it, beginning an episode first if none is open. */
    public void cycle() {
        if (current == null || current.isOver()) {
            begin();
        }
        current.cycle();
        if (current.isOver()) {
            cyclesDone += current.cycles();
            episodesEnded++;
            lastCollided = current.outcome().collided();
            if (lastCollided) {
                collisions++;
            }
        }
    }

    private void begin() {
        episode++;
        Pose start = body.resetRandom(Seeds.derive(seed, "test", episode));
        trajectory.clear();
        trajectory.add(start);
        lastCollided = false;
        current = Episode.begin(agent, body, episode, params.protocol().testMaxActions(), new Episode.Observer() {
            @Override
            public void afterMind(EpisodicAgent a, int t) {
                actionCounts[configuration.experiment().actions().indexOf(learner.getLastAction())]++;
            }

            @Override
            public void afterBody(SimulatedBody b, int t) {
                trajectory.add(((io.github.conaim.robot.PoseSensor) body).getGroundTruth().getData());
            }
        });
    }

    /** Ends the current episode here: the next cycle starts the next one (a viewer's "reset"). */
    public void skipEpisode() {
        if (current != null && !current.isOver()) {
            current.abort();
            cyclesDone += current.cycles();
        }
    }

    /**
     * @return the world, for drawing
     * @throws IllegalStateException when the body is not the dyn4j world's
     */
    public PioneerWorld world() {
        if (!(body instanceof SimOutsideCommunication s)) {
            throw new IllegalStateException("the body " + body.getClass().getSimpleName() + " has no world to draw");
        }
        return s.world();
    }

    /** @return the configuration */
    public Configuration configuration() {
        return configuration;
    }

    /** @return the current (or last) episode, −1 before the first cycle */
    public int episode() {
        return episode;
    }

    /** @return whether the current episode has ended (the next cycle begins another) */
    public boolean episodeEnded() {
        return current == null || current.isOver();
    }

    /** @return whether the last episode that ended ended in a collision */
    public boolean lastEpisodeCollided() {
        return lastCollided;
    }

    /** @return actions taken in the current episode */
    public int steps() {
        return learner.getEpisodeSteps();
    }

    /** @return reward earned in the current episode */
    public double episodeReward() {
        return learner.getEpisodeReward();
    }

    /** @return the poses of the current episode, from its start */
    public List<Pose> trajectory() {
        return List.copyOf(trajectory);
    }

    /** @return the last action chosen, or null */
    public Action lastAction() {
        return learner.getLastAction();
    }

    /** @return the salience map of the last cycle, or null (non-attentive agent, or no cycle yet) */
    public double[] salience() {
        if (agent.attention() == null) {
            return null;
        }
        TimedMap s = agent.attention().salience();
        return s == null ? null : s.toArray();
    }

    /** @return the attention winner of the last cycle, −1 for none (and for a non-attentive agent) */
    public int winner() {
        return agent.attention() == null ? -1 : agent.attention().winner();
    }

    /** @return how often each action was chosen since the drive began, in action-set order */
    public int[] actionCounts() {
        return actionCounts.clone();
    }

    /** @return episodes that ended (by collision or at the action limit) */
    public int episodesEnded() {
        return episodesEnded;
    }

    /** @return episodes that ended in a collision */
    public int collisions() {
        return collisions;
    }

    /** @return cognitive cycles run */
    public long cycles() {
        return cyclesDone + (current != null && !current.isOver() ? current.cycles() : 0);
    }
}

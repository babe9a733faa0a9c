package example.bumper;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.agent.AgentSpec;
import io.github.conaim.agent.Environment;
import io.github.conaim.agent.LearningAgent;
import io.github.conaim.agent.Sense;
import io.github.conaim.app.cli.ConaimCli;
import io.github.conaim.behavior.BehaviorCodelet;
import io.github.conaim.behavior.WheelCommand;
import io.github.conaim.core.BoundCodelet;
import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.Memory;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.Experiments;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.NamedEncoder;
import io.github.conaim.learning.StateEncoder;
import io.github.conaim.learning.StateMode;
import io.github.conaim.robot.BumperReading;
import io.github.conaim.robot.Bumpers;
import io.github.conaim.robot.Pose;
import io.github.conaim.robot.Sensor;
import io.github.conaim.sim.SimOutsideCommunication;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The contributor's task of {@code docs/architecture.md}, "Walkthrough": a bumper-ring sense and a
 * back-up action of one's own, added to EXP01 and run through {@code conaim run}, using the
 * library's public API only (this test lives outside its packages). The code blocks of the
 * walkthrough are this file's ({@code ArchitectureDocTest} checks that they stay so).
 */
class BumperWalkthroughTest {

    // walkthrough: sense
    /** The bumper ring as a sense: whether any segment touches something, a Boolean in memory BUMPED. */
    record BumperRing() implements Sense {
        static final String BUMPED = "BUMPED";

        public String name() {
            return "bumper-ring";
        }

        public Class<?> capability() {
            return Bumpers.class;
        }

        public Class<?> readingType() {
            return Boolean.class;
        }

        public Installed install(Mind mind, Object body) {
            Sensor<BumperReading> ring = ((Bumpers) body).getBumper();
            MemoryObject bumped = mind.createMemoryObject(BUMPED);
            BoundCodelet read = new BoundCodelet() {
                public void proc() {
                    boolean any = false;
                    for (boolean c : ring.getData().inContact()) {
                        any |= c;
                    }
                    bumped.setI(any);
                }
            };
            read.addOutput(bumped);
            mind.insertCodelet(read, CyclePhase.SENSING);
            return new Installed(this, bumped, null, 0);
        }
    }
    // end

    // walkthrough: action
    /** Backing up, rewarded like a turn by eq. 7.3. */
    enum Manoeuvre implements Action {
        BACK_UP;

        public Motion motion() {
            return Motion.TURN;
        }
    }

    /** Backs up: fast while the ring touches something, slowly otherwise. */
    static final class BackUp extends BehaviorCodelet {
        private final Memory bumped;

        BackUp(Memory bumped) {
            super(Manoeuvre.BACK_UP);
            this.bumped = bumped;
            addInput(bumped);
        }

        protected WheelCommand command(boolean selected) {
            return Boolean.TRUE.equals(bumped.getI()) ? new WheelCommand(-4, -4) : new WheelCommand(-2, -2);
        }
    }
    // end

    // walkthrough: state
    /** The nearest sonar and its clearance (41 states), crossed with whether the ring touches: 82 states. */
    static final NamedEncoder BUMPED_NEAREST = NamedEncoder.of("BUMPED_NEAREST", false, shape -> {
        StateEncoder nearest = StateMode.SONAR_NEAREST.create(shape);
        return new StateEncoder() {
            public Set<Input> inputs() {
                return nearest.inputs();
            }

            public Set<String> senses() {
                return Set.of("bumper-ring");
            }

            public int stateCount() {
                return 2 * nearest.stateCount();
            }

            public int encode(Readings r) {
                boolean bumped = Boolean.TRUE.equals(r.sense("bumper-ring"));
                return nearest.encode(r) + (bumped ? nearest.stateCount() : 0);
            }
        };
    });
    // end

    // walkthrough: experiment
    /** EXP01 with the bumper ring, the back-up action and a state that knows when the ring touches. */
    static final Experiment BUMP01 = Experiment.EXP01.toBuilder("BUMP01")
            .modes(BUMPED_NEAREST)
            .actions(ActionSet.of(Action.MOVE_FORWARD, Action.TURN_LEFT, Action.TURN_RIGHT, Action.DO_NOTHING,
                    Manoeuvre.BACK_UP))
            .senses(new Sense.Sonar(), new BumperRing())
            .behaviour(Manoeuvre.BACK_UP, (spec, senses) -> new BackUp(senses.of("bumper-ring").reading()))
            .baseline(Experiment.EXP01)
            .build();
    // end

    @Test
    void theBumperExperimentRunsThroughConaimRunAndItsResultsReadBack(@TempDir Path dir) throws IOException {
        java.io.PrintStream console = System.out;
        java.io.ByteArrayOutputStream printed = new java.io.ByteArrayOutputStream();
        System.setOut(new java.io.PrintStream(printed, true, java.nio.charset.StandardCharsets.UTF_8));
        try { // the walkthrough's command line prints to System.out, kept here out of the test log
            // walkthrough: run
            int exit = ConaimCli.commandLine(Experiments.thesis().with(BUMP01)).execute("run", "BUMP01",
                    "--episodes", "20", "--test-runs", "1", "--seed", "1", "--out", dir.toString(), "--no-progress");
            // end
            assertEquals(0, exit);
        } finally {
            System.setOut(console);
        }
        assertTrue(printed.toString(java.nio.charset.StandardCharsets.UTF_8).contains("wrote " + dir.resolve("BUMP01-bumped-nearest")),
                printed.toString(java.nio.charset.StandardCharsets.UTF_8));
        Path run = dir.resolve("BUMP01-bumped-nearest/seed-1");
        String summary = Files.readString(run.resolve("summary.json"));
        assertTrue(summary.contains("\"BACK_UP\""), summary);
        assertTrue(Files.readString(run.resolve("experiment.json")).contains("\"bumper-ring\""));
        List<String> train = Files.readAllLines(run.resolve("train.csv"));
        int backUp = List.of(train.get(0).split(",")).indexOf("BACK_UP");
        assertTrue(backUp > 0, train.get(0));
        int chosen = 0;
        for (String line : train.subList(1, train.size())) {
            chosen += Integer.parseInt(line.split(",")[backUp]);
        }
        assertTrue(chosen > 0, "exploring, the learner chose BACK_UP in training");

        Path report = dir.resolve("report.md");
        picocli.CommandLine reportCommand = ConaimCli.commandLine();
        reportCommand.setOut(new java.io.PrintWriter(new java.io.StringWriter()));
        reportCommand.setErr(new java.io.PrintWriter(new java.io.StringWriter()));
        assertEquals(0, reportCommand.execute("report", dir.toString(), "--report", report.toString()),
                "the stored definition lets the plain command line report the run");
        String md = Files.readString(report);
        assertTrue(md.contains("BUMP01-bumped-nearest"), md);
    }

    @Test
    void theBackUpActionDrivesTheRobotBackwardsAndTheRingReachesTheState() {
        AgentSpec spec = ExperimentConfig.defaults().agentSpec(new Configuration(BUMP01, BUMPED_NEAREST));
        SimOutsideCommunication body = SimOutsideCommunication.of(BUMP01.loadScene());
        try (Environment env = LearningAgent.builder(spec, body).seed(1).buildEnvironment(100)) {
            Pose before = env.reset(3L).info().pose();
            Pose after = before;
            for (int k = 0; k < 3; k++) {
                after = env.step(Manoeuvre.BACK_UP).info().pose();
            }
            double ahead = (after.x() - before.x()) * Math.cos(before.yaw())
                    + (after.y() - before.y()) * Math.sin(before.yaw());
            assertTrue(ahead < -0.05, "moved " + ahead + " m along its heading");
            Object bumped = env.mind().getRawMemory().getAllOfType(BumperRing.BUMPED).get(0).getI();
            assertEquals(Boolean.FALSE, bumped, "no segment touches in open space");
            assertEquals(82, env.stateCount());
            Environment.StepResult r = env.step(Action.MOVE_FORWARD);
            while (!r.done()) {
                assertTrue(r.observation().state() < 41, "untouched: the lower half of the states");
                r = env.step(Action.MOVE_FORWARD);
            }
            assertTrue(r.info().collided(), "driving ahead ends at a wall");
            assertTrue(r.observation().state() >= 41, "the ring touches at the collision, and the state knows it");
        }
    }
}

package io.github.conaim.experiment.run;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.robot.Motor;
import io.github.conaim.robot.OutsideCommunication;
import io.github.conaim.robot.Pose;
import io.github.conaim.robot.Sensor;
import io.github.conaim.robot.SimulatedBody;
import io.github.conaim.robot.SonarArray;
import io.github.conaim.sim.SimOutsideCommunication;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;

class ExperimentRunBodyTest {

    /** Another body class in front of the dyn4j Pioneer: every call passes through, and is counted. */
    static final class Delegating implements SimulatedBody, OutsideCommunication {
        private final SimOutsideCommunication inner;
        final AtomicInteger steps = new AtomicInteger();

        Delegating(SimOutsideCommunication inner) {
            this.inner = inner;
        }

        @Override public Sensor<double[]> getSonar() { return inner.getSonar(); }
        @Override public Sensor<double[]> getLaser() { return inner.getLaser(); }
        @Override public Sensor<Pose> getGroundTruth() { return inner.getGroundTruth(); }
        @Override public Motor getLeftWheel() { return inner.getLeftWheel(); }
        @Override public Motor getRightWheel() { return inner.getRightWheel(); }
        @Override public void reset(Pose start, long seed) { inner.reset(start, seed); }
        @Override public Pose resetRandom(long seed) { return inner.resetRandom(seed); }
        @Override public boolean isCollided() { return inner.isCollided(); }
        @Override public long getTimeMs() { return inner.getTimeMs(); }

        @Override
        public boolean step() {
            steps.incrementAndGet();
            return inner.step();
        }
    }

    @Test
    void aRunTakesAnySimulatedBodyAndTheSameWorldBehindItGivesTheSameRun() {
        ExperimentRun.Output plain = new ExperimentRun(ExperimentRunTest.EXP02, ExperimentRunTest.small(),
                ExperimentRunTest.STATIC, 4, null).run();
        Delegating[] made = new Delegating[1];
        ExperimentRun.Output other = new ExperimentRun(ExperimentRunTest.EXP02, ExperimentRunTest.small(),
                ExperimentRunTest.STATIC, 4, null)
                .withBody(scene -> made[0] = new Delegating(SimOutsideCommunication.of(scene))).run();
        ExperimentRunTest.assertSameOutput(plain, other);
        long executed = plain.train().stream().mapToLong(EpisodeMetrics::steps).sum()
                + plain.test().stream().mapToLong(EpisodeMetrics::steps).sum();
        assertEquals(executed, made[0].steps.get(), "the run stepped the body it was given, once per action");
    }

    /** Range sensors and wheels, no pose: a learner could run on it, the run's metrics cannot. */
    static final class Blind implements SimulatedBody, SonarArray {
        private final SimOutsideCommunication inner;

        Blind(SimOutsideCommunication inner) {
            this.inner = inner;
        }

        @Override public Sensor<double[]> getSonar() { return inner.getSonar(); }
        @Override public Motor getLeftWheel() { return inner.getLeftWheel(); }
        @Override public Motor getRightWheel() { return inner.getRightWheel(); }
        @Override public void reset(Pose start, long seed) { inner.reset(start, seed); }
        @Override public Pose resetRandom(long seed) { return inner.resetRandom(seed); }
        @Override public boolean isCollided() { return inner.isCollided(); }
        @Override public boolean step() { return inner.step(); }
        @Override public long getTimeMs() { return inner.getTimeMs(); }
    }

    @Test
    void aBodyWithoutAPoseIsRefusedByName() {
        ExperimentRun run = new ExperimentRun(ExperimentRunTest.EXP01, ExperimentRunTest.small(),
                ExperimentRunTest.STATIC, 1, null).withBody(scene -> new Blind(SimOutsideCommunication.of(scene)));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, run::run);
        assertTrue(e.getMessage().contains("Blind") && e.getMessage().contains("PoseSensor"), e.getMessage());
    }
}

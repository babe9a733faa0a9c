package io.github.conaim.agent;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.attention.InhibitionOfReturn;
import io.github.conaim.attention.Winner;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.StateMode;
import io.github.conaim.robot.Motor;
import io.github.conaim.robot.OutsideCommunication;
import io.github.conaim.robot.Pose;
import io.github.conaim.robot.Sensor;
import io.github.conaim.robot.SimulatedBody;
import io.github.conaim.sim.SimOutsideCommunication;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneLoader;
import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.List;
import java.util.Random;
import java.util.Set;
import java.util.SplittableRandom;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The environment's Gymnasium-style surface: seedless resets, spaces, rendering, closing. */
class EnvironmentApiTest {

    private static final Scene STATIC = new SceneLoader().loadStandard("static");
    private static final AgentSpec EXP02 = AgentSpec.thesis(true, StateMode.SALIENCE, ActionSet.GO_TO_SALIENCE);
    private static final AgentSpec EXP01 = AgentSpec.thesis(false, StateMode.SONAR, ActionSet.NON_ATTENTIVE);

    private static Environment exp02(int maxActions) {
        return LearningAgent.builder(EXP02, SimOutsideCommunication.of(STATIC)).buildEnvironment(maxActions);
    }

    // ---------------------------------------------------------------- seedless reset

    @Test
    void aSeedlessResetDrawsTheNextSeedOfTheLastSeededResetsGenerator() {
        Environment env = exp02(50);
        SplittableRandom r = new SplittableRandom(7);
        long second = r.nextLong();
        long third = r.nextLong();
        Environment.Reset a = env.reset(7);
        Environment.Reset b = env.reset();
        Environment.Reset c = env.reset();
        assertEquals(7, a.info().seed());
        assertEquals(second, b.info().seed());
        assertEquals(third, c.info().seed());
        assertEquals(List.of(0, 1, 2), List.of(a.info().episode(), b.info().episode(), c.info().episode()));
        assertNotEquals(b.info().pose(), c.info().pose(), "each seedless reset starts elsewhere");

        Environment replay = exp02(50);
        Environment.Reset again = replay.reset(third);
        assertEquals(c.observation(), again.observation(), "reset(the drawn seed) replays that episode's start");
        assertEquals(c.info().pose(), again.info().pose());

        Environment.Reset reseeded = env.reset(7);
        assertEquals(a.info().pose(), reseeded.info().pose());
        assertEquals(second, env.reset().info().seed(), "reset(seed) reseeds the generator");
    }

    @Test
    void theSameSequenceOfSeedlessCallsGivesTheSameEpisodes() {
        List<Object> first = seedlessRun();
        List<Object> second = seedlessRun();
        assertEquals(first, second);
        Environment never = exp02(10);
        assertEquals(new SplittableRandom(Environment.DEFAULT_SEED).nextLong(), never.reset().info().seed(),
                "before any seeded reset the generator is seeded with DEFAULT_SEED");
    }

    private static List<Object> seedlessRun() {
        Environment env = exp02(15);
        List<Object> out = new java.util.ArrayList<>();
        Random actions = new Random(3);
        for (int episode = 0; episode < 4; episode++) {
            Environment.Reset r = env.reset();
            out.add(r.observation());
            out.add(r.info());
            Environment.StepResult s;
            do {
                s = env.step(actions.nextInt(env.actionSpace().size()));
                out.add(s.observation());
                out.add(s.reward());
                out.add(s.info());
            } while (!s.done());
        }
        return out;
    }

    // ---------------------------------------------------------------- spaces

    @Test
    void everyObservationOfAnAttentiveAgentLiesInTheDeclaredSpace() {
        Environment env = exp02(120);
        ObservationSpace space = env.observationSpace();
        Space.Box sonar = space.sonar();
        Space.Box laser = assertInstanceOf(Space.Box.class, space.laser());
        Space.Box salience = assertInstanceOf(Space.Box.class, space.salience());
        assertEquals(List.of(8), sonar.shape());
        assertEquals(0.0, sonar.low());
        assertEquals(1.0, sonar.high(), "the Pioneer's sonar range, metres");
        assertEquals(List.of(180), laser.shape());
        assertEquals(10.0, laser.high(), "the laser's range, metres");
        assertEquals(List.of(8), salience.shape());
        assertEquals(-1, space.winner().low());
        assertEquals(7, space.winner().high());
        assertEquals(0, space.state().low());
        assertEquals(env.stateCount() - 1, space.state().high());
        assertEquals(List.of("sonar", "laser", "salience", "winner", "state"),
                space.fields().stream().map(Space::name).toList());

        Random random = new Random(5);
        Set<Integer> winners = new HashSet<>();
        double maxSalience = 0;
        int observations = 0;
        Environment.Observation o = env.reset(1).observation();
        for (int t = 0; t < 400; t++) {
            assertEquals(List.of(), space.violations(o), "observation " + t);
            assertEquals(sonar.size(), o.sonar().length);
            assertEquals(laser.size(), o.laser().length);
            assertEquals(salience.size(), o.salience().length);
            winners.add(o.winner());
            for (double v : o.salience()) {
                maxSalience = Math.max(maxSalience, v);
            }
            observations++;
            Environment.StepResult s = env.step(random.nextInt(env.actionSpace().size()));
            o = s.done() ? env.reset().observation() : s.observation();
        }
        assertEquals(400, observations);
        assertTrue(winners.size() > 2, "the walk sees several winners: " + winners);
        assertTrue(maxSalience > 0 && maxSalience < salience.high(), "salience " + maxSalience);
        Environment.Observation tooFar = new Environment.Observation(new double[] {0, 0, 0, 0, 0, 0, 0, 2.0},
                o.laser(), o.salience(), o.winner(), o.state());
        assertFalse(space.contains(tooFar), "a sonar reading beyond the range is outside the space");
        assertFalse(space.contains(new Environment.Observation(o.sonar(), o.laser(), o.salience(), 8, o.state())));
        assertFalse(space.contains(new Environment.Observation(o.sonar(), null, o.salience(), -1, o.state())));
    }

    /**
     * The thesis pathway's salience bound, computed here from SPEC §5's course: C ∈ [0, 2] (the
     * weights 1 and 1); M ∈ [1 − Σ inhibitions, 1 + Σ excitations] over the cycles of a course.
     */
    @Test
    void theSalienceBoundsAreTheFeatureWeightsTimesTheCoursesExtremes() {
        double excite = 0;
        double inhibit = 0;
        for (int k = 1; k <= 20; k++) { // excitation from 2000 ms to 4000 ms after the firing, 100 ms apart
            excite += Math.exp(-k * 100 / 1000.0) - Math.exp(-k * 100 / 100.0);
        }
        for (int k = 1; k <= 40; k++) { // inhibition from 4000 ms to 8000 ms
            inhibit += Math.exp(-k * 100 / 1000.0) - Math.exp(-k * 100 / 100.0);
        }
        Space.Box salience = (Space.Box) exp02(10).observationSpace().salience();
        assertEquals(2 * (1 - inhibit), salience.low(), 1e-9);
        assertEquals(2 * (1 + excite), salience.high(), 1e-9);

        InhibitionOfReturn own = new InhibitionOfReturn() {
            @Override
            public boolean isOver(Winner winner, long now) {
                return true;
            }

            @Override
            public void contribute(Winner winner, long now, double[] map) {
            }
        };
        Space.Box unbounded = (Space.Box) LearningAgent.builder(EXP02, SimOutsideCommunication.of(STATIC))
                .inhibitionOfReturn(own).buildEnvironment(10).observationSpace().salience();
        assertFalse(unbounded.bounded(), "another inhibition of return has no derived bound: " + unbounded);
    }

    @Test
    void aNonAttentiveAgentsLaserSalienceAndWinnerAreDescribedAsAbsent() {
        Environment env = LearningAgent.builder(EXP01, SimOutsideCommunication.of(STATIC)).buildEnvironment(30);
        ObservationSpace space = env.observationSpace();
        assertInstanceOf(Space.Absent.class, space.laser());
        assertInstanceOf(Space.Absent.class, space.salience());
        assertEquals(new Space.Discrete("winner", -1, 1, space.winner().meaning()), space.winner());
        Environment.Observation o = env.reset(2).observation();
        for (int t = 0; t < 30; t++) {
            assertTrue(space.contains(o), space.violations(o).toString());
            assertNull(o.laser());
            Environment.StepResult s = env.step(t % env.actionSpace().size());
            o = s.observation();
            if (s.done()) {
                break;
            }
        }
        double[] laser = new double[180];
        assertFalse(space.contains(new Environment.Observation(o.sonar(), laser, null, -1, o.state())),
                "a laser where the space has none");
    }

    @Test
    void theActionSpaceIndexesTheSpecsActions() {
        Environment env = exp02(10);
        ActionSpace a = env.actionSpace();
        assertEquals(List.of("MOVE_FORWARD", "ROTATE_TOWARDS_WINNER", "DO_NOTHING"), a.names());
        assertEquals(new Space.Discrete("action", 0, 3, a.index().meaning()), a.index());
        assertTrue(a.index().meaning().contains("1 ROTATE_TOWARDS_WINNER"), a.index().meaning());
        env.reset(1);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> env.step(3));
        assertTrue(e.getMessage().contains("outside 0 … 2"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> env.step(-1));
    }

    // ---------------------------------------------------------------- render

    @Test
    void renderDrawsTheWorldAtTheDeclaredSizeAndWritesAPng(@TempDir Path dir) throws IOException {
        Environment env = exp02(30);
        assertTrue(env.canRender());
        env.reset(4);
        for (int t = 0; t < 25 && !env.step(t % 2).done(); t++) {
            continue;
        }
        BufferedImage frame = env.render();
        assertEquals(env.renderWidth(), frame.getWidth());
        assertEquals(env.renderHeight(), frame.getHeight());
        assertEquals(SimOutsideCommunication.VIEW_WIDTH, frame.getWidth());
        assertEquals(BufferedImage.TYPE_INT_RGB, frame.getType());
        Set<Integer> colours = new HashSet<>();
        for (int y = 0; y < frame.getHeight(); y += 3) {
            for (int x = 0; x < frame.getWidth(); x += 3) {
                colours.add(frame.getRGB(x, y));
            }
        }
        assertTrue(colours.size() > 20, "a drawing, not a blank picture: " + colours.size() + " colours");

        Path png = env.render(dir.resolve("frames").resolve("frame.png"));
        byte[] bytes = Files.readAllBytes(png);
        assertArrayEquals(new byte[] {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'},
                java.util.Arrays.copyOf(bytes, 8), "the PNG signature");
        BufferedImage read = ImageIO.read(new ByteArrayInputStream(bytes));
        assertEquals(frame.getWidth(), read.getWidth());
        assertEquals(frame.getHeight(), read.getHeight());
        for (int y = 0; y < frame.getHeight(); y += 7) {
            for (int x = 0; x < frame.getWidth(); x += 7) {
                assertEquals(frame.getRGB(x, y), read.getRGB(x, y), "pixel " + x + "," + y);
            }
        }
    }

    @Test
    void aBodyWithoutAWorldViewCannotBeRendered() {
        Environment env = LearningAgent.builder(EXP01, new Undrawable(SimOutsideCommunication.of(STATIC)))
                .buildEnvironment(10);
        assertFalse(env.canRender());
        env.reset(1);
        UnsupportedOperationException e = assertThrows(UnsupportedOperationException.class, env::render);
        assertTrue(e.getMessage().contains("WorldView"), e.getMessage());
        assertThrows(UnsupportedOperationException.class, env::renderWidth);
        assertEquals(8, env.step(0).observation().sonar().length, "it steps all the same");
    }

    /** The simulated world without its picture. */
    private record Undrawable(SimOutsideCommunication w) implements OutsideCommunication, SimulatedBody {
        @Override public Sensor<double[]> getSonar() { return w.getSonar(); }
        @Override public Sensor<double[]> getLaser() { return w.getLaser(); }
        @Override public Sensor<Pose> getGroundTruth() { return w.getGroundTruth(); }
        @Override public Motor getLeftWheel() { return w.getLeftWheel(); }
        @Override public Motor getRightWheel() { return w.getRightWheel(); }
        @Override public void reset(Pose start, long seed) { w.reset(start, seed); }
        @Override public Pose resetRandom(long seed) { return w.resetRandom(seed); }
        @Override public boolean isCollided() { return w.isCollided(); }
        @Override public boolean step() { return w.step(); }
        @Override public long getTimeMs() { return w.getTimeMs(); }
    }

    // ---------------------------------------------------------------- close

    @Test
    void aClosedEnvironmentRefusesToResetStepOrRenderAndClosingTwiceIsHarmless() {
        Environment env = exp02(10);
        env.reset(1);
        env.step(0);
        assertFalse(env.isClosed());
        env.close();
        env.close();
        assertTrue(env.isClosed());
        for (org.junit.jupiter.api.function.Executable call : List.<org.junit.jupiter.api.function.Executable>of(
                () -> env.reset(1), env::reset, () -> env.step(0), () -> env.step(EXP02.actions().get(0)),
                env::render)) {
            IllegalStateException e = assertThrows(IllegalStateException.class, call);
            assertTrue(e.getMessage().contains("the environment is closed"), e.getMessage());
        }
        assertEquals(3, env.actionSpace().size(), "its description can still be read");
        assertEquals(8, env.observationSpace().sonar().size());

        Environment.StepResult last;
        try (Environment scoped = exp02(10)) {
            scoped.reset(2);
            last = scoped.step(2);
        }
        assertEquals(1, last.info().actions());
    }
}

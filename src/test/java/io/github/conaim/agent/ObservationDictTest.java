package io.github.conaim.agent;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.StateMode;
import io.github.conaim.robot.SonarArray;
import io.github.conaim.robot.codelets.GetSonarCodelet;
import io.github.conaim.sim.SimOutsideCommunication;
import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneLoader;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

/** The dictionary-style observation: senses of one's own in it, flattening, sampling, the seeded generator. */
class ObservationDictTest {

    private static final Scene STATIC = new SceneLoader().loadStandard("static");
    private static final AgentSpec EXP02 = AgentSpec.thesis(true, StateMode.SALIENCE, ActionSet.GO_TO_SALIENCE);

    /** A sense of one's own: the range readings again, halved, under its own name. */
    record HalfSonar() implements Sense {
        @Override
        public String name() {
            return "half";
        }

        @Override
        public Class<?> capability() {
            return SonarArray.class;
        }

        @Override
        public Class<?> readingType() {
            return double[].class;
        }

        @Override
        public Installed install(Mind mind, Object body) {
            MemoryObject raw = mind.createMemoryObject("HALF_RAW");
            GetSonarCodelet c = new GetSonarCodelet((SonarArray) body, "HALF_RAW");
            c.addOutput(raw);
            mind.insertCodelet(c, CyclePhase.SENSING);
            return new Installed(this, raw, null, 0);
        }

        @Override
        public Space observationSpace(Object body) {
            return new Space.Box(name(), List.of(8), 0.0, 0.5, "half the range readings");
        }

        @Override
        public Object observe(Object reading) {
            return reading == null ? null : Arrays.stream((double[]) reading).map(v -> v / 2).toArray();
        }
    }

    @Test
    void everyDeclaredSenseAppearsUnderItsNameInTheSpecsOrder() {
        AgentSpec spec = EXP02.withSenses(new Sense.Touch(), new HalfSonar());
        Environment env = LearningAgent.builder(spec, SimOutsideCommunication.of(STATIC)).buildEnvironment(50);
        ObservationSpace space = env.observationSpace();
        assertEquals(List.of("sonar", "laser", "touch", "half", "salience", "winner", "state"), space.names());
        Environment.Observation o = env.reset(2L).observation();
        assertEquals(space.names(), o.names());
        assertTrue(space.contains(o), space.violations(o).toString());
        double[] half = o.box("half");
        double[] sonar = o.sonar();
        for (int i = 0; i < 8; i++) {
            assertEquals(sonar[i] / 2, half[i], 0.0);
        }
        double[] touch = o.box("touch");
        assertEquals(((Space.Box) space.field("touch")).size(), touch.length);
        assertTrue(Arrays.stream(touch).allMatch(v -> v == 0.0 || v == 1.0));
    }

    @Test
    void aSenseThatDeclaresNoSpaceIsNotObservedAndTheThesisFieldsKeepTheirOrder() {
        Environment env = LearningAgent.builder(EXP02, SimOutsideCommunication.of(STATIC)).buildEnvironment(50);
        assertEquals(List.of("sonar", "laser", "salience", "winner", "state"), env.observationSpace().names());
        Environment plain = LearningAgent.builder(AgentSpec.thesis(false, StateMode.SONAR, ActionSet.NON_ATTENTIVE),
                SimOutsideCommunication.of(STATIC)).buildEnvironment(50);
        assertEquals(List.of("sonar", "winner", "state"), plain.observationSpace().names(), "absent fields are left out");
        assertEquals(List.of("sonar", "winner", "state"), plain.reset(1L).observation().names());
    }

    @Test
    void flattenIsEveryFieldInOrderInTheFlatBoxsLayout() {
        Environment env = LearningAgent.builder(EXP02.withSenses(new HalfSonar()), SimOutsideCommunication.of(STATIC))
                .buildEnvironment(50);
        Environment.Observation o = env.reset(4L).observation();
        double[] flat = o.flatten();
        Space.FlatBox box = env.observationSpace().flat();
        assertEquals(8 + 180 + 8 + 8 + 1 + 1, box.size());
        assertEquals(box.size(), flat.length);
        assertArrayEquals(flat, env.observationSpace().flatten(o));
        assertTrue(box.contains(flat));
        assertEquals("sonar[0]", box.labels().get(0));
        assertEquals("laser[0]", box.labels().get(8));
        assertEquals("half[7]", box.labels().get(8 + 180 + 7));
        assertEquals("state", box.labels().get(box.size() - 1));
        assertArrayEquals(o.sonar(), Arrays.copyOfRange(flat, 0, 8));
        assertEquals(o.winner(), flat[flat.length - 2], 0.0);
        assertEquals(o.state(), flat[flat.length - 1], 0.0);
        assertTrue(box.whole()[box.size() - 1]);
        assertFalse(box.whole()[0]);
        double[] into = new double[box.size() + 3];
        assertEquals(box.size() + 3, env.observationSpace().flatten(o, into, 3));
        assertArrayEquals(flat, Arrays.copyOfRange(into, 3, into.length));
    }

    @Test
    void sampleLiesInItsSpaceForEveryKindOfSpace() {
        SplittableRandom r = new SplittableRandom(9);
        Space.Box bounded = new Space.Box("b", List.of(50), -2.0, 3.0, "");
        Space.Box below = new Space.Box("l", List.of(50), 1.0, Double.POSITIVE_INFINITY, "");
        Space.Box above = new Space.Box("h", List.of(50), Double.NEGATIVE_INFINITY, -1.0, "");
        Space.Box free = new Space.Box("f", List.of(50), Double.NEGATIVE_INFINITY, Double.POSITIVE_INFINITY, "");
        Space.Box point = new Space.Box("p", List.of(3), 0.5, 0.5, "");
        Space.Discrete d = new Space.Discrete("d", -1, 9, "");
        for (int k = 0; k < 20; k++) {
            for (Space s : List.of(bounded, below, above, free, point, d)) {
                Object v = s.sample(r);
                assertTrue(s.containsValue(v), s + " sampled " + v);
            }
        }
        assertArrayEquals(new double[] {0.5, 0.5, 0.5}, point.sample(r));
        boolean[] seen = new boolean[9];
        for (int k = 0; k < 400; k++) {
            seen[d.sample(r) + 1] = true;
        }
        for (boolean s : seen) {
            assertTrue(s, "every value of the discrete space is drawn");
        }
        assertTrue(new Space.Absent("a", "").containsValue(new Space.Absent("a", "").sample(r)));

        Environment env = LearningAgent.builder(EXP02.withSenses(new Sense.Touch(), new Sense.Hearing()),
                SimOutsideCommunication.of(STATIC)).buildEnvironment(50);
        for (int k = 0; k < 20; k++) {
            Environment.Observation o = env.observationSpace().sample(r);
            assertTrue(env.observationSpace().contains(o), env.observationSpace().violations(o).toString());
            assertTrue(env.observationSpace().flat().contains(env.observationSpace().flat().sample(r)));
            assertTrue(env.actionSpace().contains(env.actionSpace().sample(r)));
        }
        assertFalse(bounded.containsValue(new double[50 - 1]));
        assertFalse(d.containsValue(8));
        assertFalse(env.observationSpace().flat().contains(new double[3]));
    }

    @Test
    void theEnvironmentsGeneratorIsReseededByAResetAndDrawingFromItChangesNoObservation() {
        Environment a = LearningAgent.builder(EXP02, SimOutsideCommunication.of(STATIC)).buildEnvironment(50);
        Environment b = LearningAgent.builder(EXP02, SimOutsideCommunication.of(STATIC)).buildEnvironment(50);
        a.reset(6L);
        long first = a.random().nextLong();
        a.reset(6L);
        assertEquals(first, a.random().nextLong(), "reset(seed) reseeds it");
        assertEquals(new SplittableRandom(6L ^ Environment.RANDOM_SALT).nextLong(), first);
        assertNotEquals(new SplittableRandom(6L).nextLong(), first, "it is not the reset's own seed stream");
        Environment.Observation oa = a.reset(6L).observation();
        b.reset(6L);
        b.reset(6L);
        Environment.Observation ob = b.reset(6L).observation();
        assertEquals(ob, oa);
        for (int t = 0; t < 20; t++) {
            int action = a.actionSpace().sample(a.random());
            a.random().nextDouble(); // extra draws change nothing in the world
            assertEquals(b.step(action), a.step(action));
        }
        assertEquals(b.reset(), a.reset(), "seedless resets do not depend on the generator");
    }

    @Test
    void anObservationOfAMapKeepsTheOrderAndCopies() {
        double[] v = {1, 2};
        Environment.Observation o = Environment.Observation.of(new java.util.LinkedHashMap<>(
                java.util.Map.of("sonar", v)));
        v[0] = 9;
        assertEquals(1.0, o.sonar()[0]);
        assertEquals(-1, o.winner(), "no winner field: none");
        java.util.Map<String, Object> m = new java.util.LinkedHashMap<>();
        m.put("sonar", new double[] {1});
        m.put("winner", 3);
        m.put("state", 4);
        assertEquals(new Environment.Observation(new double[] {1}, null, null, 3, 4), Environment.Observation.of(m));
        m.put("extra", new double[] {5});
        Environment.Observation withExtra = Environment.Observation.of(m);
        assertNotEquals(new Environment.Observation(new double[] {1}, null, null, 3, 4), withExtra);
        assertArrayEquals(new double[] {1, 3, 4, 5}, withExtra.flatten());
        assertEquals(List.of("sonar", "winner", "state", "extra"), withExtra.names());
    }
}

package io.github.conaim.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.function.DoubleSupplier;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/**
 * A small application written the way CST 1.6 applications are (a Mind subclass that wires
 * codelets and memories in its constructor; codelets that find their memories by name in
 * accessMemoryObjects; dynamic subsumption through a MemoryContainer). Apart from the imports,
 * which would be {@code br.unicamp.cst.core.entities.*} and {@code br.unicamp.cst.core.exceptions.*},
 * the nested classes below are CST code: that they compile here is the port check. The tests run
 * the same application threaded, as CST does, and stepped.
 */
class CstPortTest {

    // ================================================================ the "CST" application

    /** The world outside the mind: a distance sensor and a recorder of motor commands. */
    static final class Environment {
        final DoubleSupplier frontDistance;
        final List<String> commands = Collections.synchronizedList(new ArrayList<>());
        volatile CountDownLatch turnSeen = new CountDownLatch(1);

        Environment(DoubleSupplier frontDistance) {
            this.frontDistance = frontDistance;
        }

        void drive(String command) {
            commands.add(command);
            if ("TURN".equals(command)) {
                turnSeen.countDown();
            }
        }
    }

    static final class SonarCodelet extends Codelet {
        private final Environment env;
        private Memory sonarMO;

        SonarCodelet(Environment env) {
            this.env = env;
            setName("SonarCodelet");
        }

        @Override
        public void accessMemoryObjects() {
            sonarMO = this.getOutput("SONAR");
        }

        @Override
        public void calculateActivation() {
            try {
                setActivation(1.0d);
            } catch (CodeletActivationBoundsException e) {
                throw new IllegalStateException(e);
            }
        }

        @Override
        public void proc() {
            sonarMO.setI(env.frontDistance.getAsDouble());
        }
    }

    /** A behaviour: proposes a command to the wheels container with its own evaluation. */
    abstract static class BehaviourCodelet extends Codelet {
        private Memory sonarMO;
        private MemoryContainer wheelsMC;
        private final String command;

        BehaviourCodelet(String name, String command) {
            setName(name);
            this.command = command;
        }

        @Override
        public void accessMemoryObjects() {
            sonarMO = this.getInput("SONAR", 0);
            wheelsMC = (MemoryContainer) this.getOutput("WHEELS");
        }

        @Override
        public void calculateActivation() {
            try {
                setActivation(evaluate((Double) sonarMO.getI()));
            } catch (CodeletActivationBoundsException e) {
                throw new IllegalStateException(e);
            }
        }

        @Override
        public void proc() {
            wheelsMC.setI(command, getActivation(), getName());
        }

        abstract double evaluate(double distance);
    }

    static final class AvoidCodelet extends BehaviourCodelet {
        AvoidCodelet() {
            super("AvoidCodelet", "TURN");
        }

        @Override
        double evaluate(double distance) {
            return 1.0 - distance;
        }
    }

    static final class ForwardCodelet extends BehaviourCodelet {
        ForwardCodelet() {
            super("ForwardCodelet", "FORWARD");
        }

        @Override
        double evaluate(double distance) {
            return distance;
        }
    }

    /** Acts only when very close: its threshold is 0.8. */
    static final class AlarmCodelet extends Codelet {
        private Memory sonarMO;
        private Memory alarmMO;

        AlarmCodelet() {
            setName("AlarmCodelet");
            try {
                setThreshold(0.8d);
            } catch (CodeletThresholdBoundsException e) {
                throw new IllegalStateException(e);
            }
        }

        @Override
        public void accessMemoryObjects() {
            ArrayList<Memory> sonars = getInputsOfType("SONAR");
            sonarMO = sonars.get(0);
            alarmMO = getOutput("ALARM", 0);
        }

        @Override
        public void calculateActivation() {
            try {
                setActivation(1.0 - (Double) sonarMO.getI());
            } catch (CodeletActivationBoundsException e) {
                throw new IllegalStateException(e);
            }
        }

        @Override
        public void proc() {
            MemoryObject alarm = (MemoryObject) alarmMO;
            alarm.updateI((Integer) alarm.getI() + 1);
        }
    }

    static final class MotorCodelet extends Codelet {
        private final Environment env;
        private MemoryContainer wheelsMC;
        private Memory motorMO;

        MotorCodelet(Environment env) {
            this.env = env;
            setName("MotorCodelet");
        }

        @Override
        public void accessMemoryObjects() {
            wheelsMC = (MemoryContainer) getInput("WHEELS");
            motorMO = getOutput("MOTOR");
        }

        @Override
        public void calculateActivation() { }

        @Override
        public void proc() {
            String command = (String) wheelsMC.getI(); // MAX: the most urgent behaviour wins
            if (command != null) {
                motorMO.setI(command);
                env.drive(command);
            }
        }
    }

    /** Publish-subscribe: counts the forward moves, woken by each motor write. */
    static final class OdometerCodelet extends Codelet {
        private Memory motorMO;
        private Memory distanceMO;

        OdometerCodelet() {
            setName("OdometerCodelet");
        }

        @Override
        public void accessMemoryObjects() {
            motorMO = getBroadcast("MOTOR");
            distanceMO = getOutput("ODOMETER");
        }

        @Override
        public void calculateActivation() { }

        @Override
        public void proc() {
            if ("FORWARD".equals(motorMO.getI())) {
                distanceMO.setI((Integer) distanceMO.getI() + 1);
            }
        }
    }

    /** The mind, wired in its constructor as CST applications do. */
    static final class AgentMind extends Mind {
        final Environment env;

        AgentMind(Environment env) {
            super();
            this.env = env;
            wire();
        }

        AgentMind(Environment env, MindClock clock) { // the one non-CST line: a simulated clock
            super(clock, 100);
            this.env = env;
            wire();
        }

        private void wire() {
            createCodeletGroup("Sensory");
            createCodeletGroup("Behavioural");
            createCodeletGroup("Motor");
            createMemoryGroup("Sensory");
            createMemoryGroup("Motor");

            MemoryObject sonarMO = createMemoryObject("SONAR", 1.0d);
            MemoryContainer wheelsMC = createMemoryContainer("WHEELS");
            wheelsMC.setPolicy(MemoryContainer.Policy.MAX);
            MemoryObject motorMO = createMemoryObject("MOTOR", "");
            MemoryObject alarmMO = createMemoryObject("ALARM", 0);
            MemoryObject odometerMO = createMemoryObject("ODOMETER", 0);
            registerMemory(sonarMO, "Sensory");
            registerMemory("MOTOR", "Motor");
            registerMemory(wheelsMC, "Motor");

            Codelet sonar = new SonarCodelet(env);
            sonar.addOutput(sonarMO);
            sonar.setTimeStep(5);
            insertCodelet(sonar, "Sensory");

            for (Codelet behaviour : new Codelet[] {new AvoidCodelet(), new ForwardCodelet()}) {
                behaviour.addInputs(getMemoryGroupList("Sensory"));
                behaviour.addOutput(wheelsMC);
                behaviour.setTimeStep(5);
                insertCodelet(behaviour, "Behavioural");
            }

            Codelet alarm = new AlarmCodelet();
            alarm.addInput(sonarMO);
            alarm.addOutput(alarmMO);
            alarm.setTimeStep(5);
            insertCodelet(alarm, "Behavioural");

            Codelet motor = new MotorCodelet(env);
            motor.addInput(wheelsMC);
            motor.addOutput(motorMO);
            motor.setTimeStep(5);
            insertCodelet(motor, "Motor");

            Codelet odometer = new OdometerCodelet();
            odometer.addBroadcast(motorMO);
            odometer.addOutput(odometerMO);
            odometer.setPublishSubscribe(true);
            insertCodelet(odometer);
        }
    }


    // ================================================================ a second "CST" application

    /**
     * Keeps the last three sonar readings, each as a memory object of the mind, in a
     * {@link MemoryBuffer}: the buffer destroys the oldest reading in the raw memory to make room.
     */
    static final class HistoryCodelet extends Codelet {
        private final MemoryBuffer buffer;
        private final RawMemory raw;
        private Memory sonarMO;

        HistoryCodelet(MemoryBuffer buffer, RawMemory raw) {
            this.buffer = buffer;
            this.raw = raw;
            setName("HistoryCodelet");
        }

        @Override
        public void accessMemoryObjects() {
            sonarMO = getInput("SONAR", 0);
        }

        @Override
        public void calculateActivation() { }

        @Override
        public void proc() {
            buffer.put(raw.createMemoryObject("READING", sonarMO.getI()));
        }
    }

    /** A navigation codelet that sets CST's protected activation field itself. */
    static final class NavigationCodelet extends Codelet {
        private final boolean towardsFar;
        private Memory sonarMO;

        NavigationCodelet(String name, boolean towardsFar) {
            setName(name);
            this.towardsFar = towardsFar;
        }

        @Override
        public void accessMemoryObjects() {
            sonarMO = getInput("SONAR", 0);
        }

        @Override
        public void calculateActivation() {
            double d = (Double) sonarMO.getI();
            activation = towardsFar ? d : 1.0 - d; // CST code writes the field directly
        }

        @Override
        public void proc() {
            Memory heading = getOutput(name + "_HEADING");
            if (heading != null) {
                heading.setI(towardsFar ? "AHEAD" : "BACK");
            }
        }
    }

    /** Reads the navigation group as one memory: its information is the most active codelet. */
    static final class SupervisorCodelet extends Codelet {
        private final List<String> leaders;
        private Memory navigation;
        private Memory leaderMO;
        private Memory coalitionMO;

        SupervisorCodelet(List<String> leaders) {
            this.leaders = leaders;
            setName("SupervisorCodelet");
        }

        @Override
        public void accessMemoryObjects() {
            navigation = getInput("NAVIGATION");
            leaderMO = getOutput("LEADER");
            coalitionMO = getOutput("COALITION");
        }

        @Override
        public void calculateActivation() { }

        @Override
        public void proc() {
            Codelet winner = (Codelet) navigation.getI();
            leaderMO.setI(winner.getName());
            leaders.add(winner.getName());
            Coalition coalition = new Coalition(((CodeletContainer) navigation).getAll());
            coalitionMO.setI(coalition.calculateActivation());
        }
    }

    /** The second mind: CST's protected rawMemory field, a buffer, a codelet container, a coalition. */
    static final class GroupMind extends Mind {
        final List<String> leaders = Collections.synchronizedList(new ArrayList<>());
        final MemoryBuffer history;
        final CodeletContainer navigation;

        GroupMind(DoubleSupplier distance, MindClock clock) {
            super(clock, 100);
            history = new MemoryBuffer(3, rawMemory);
            MemoryObject sonarMO = createMemoryObject("SONAR", 1.0d);
            Codelet sonar = new Codelet() {
                @Override
                public void accessMemoryObjects() { }

                @Override
                public void calculateActivation() { }

                @Override
                public void proc() {
                    sonarMO.setI(distance.getAsDouble());
                }
            };
            sonar.setTimeStep(5);
            insertCodelet(sonar);

            Codelet keeper = new HistoryCodelet(history, rawMemory);
            keeper.addInput(sonarMO);
            keeper.setTimeStep(5);
            insertCodelet(keeper);

            ArrayList<Codelet> group = new ArrayList<>();
            for (boolean far : new boolean[] {false, true}) {
                NavigationCodelet c = new NavigationCodelet(far ? "Far" : "Near", far);
                c.addInput(sonarMO);
                c.addOutput(createMemoryObject(c.getName() + "_HEADING", ""));
                c.setTimeStep(5);
                group.add(c);
            }
            navigation = new CodeletContainer(group, false);
            navigation.setName("NAVIGATION");
            for (Codelet c : group) {
                insertCodelet(c);
            }

            Codelet supervisor = new SupervisorCodelet(leaders);
            supervisor.addInput(navigation);
            supervisor.addOutput(createMemoryObject("LEADER", ""));
            supervisor.addOutput(createMemoryObject("COALITION", 0.0));
            supervisor.setTimeStep(5);
            insertCodelet(supervisor);
        }
    }

    @Test
    void steppedTheGroupApplicationActsAsComputedByHand() {
        double[] distances = {0.9, 0.7, 0.3, 0.1, 0.6};
        int[] cycle = {0};
        GroupMind mind = new GroupMind(() -> distances[cycle[0]], new SimulatedClock());
        for (cycle[0] = 0; cycle[0] < distances.length; cycle[0]++) {
            mind.step();
        }
        // Near's activation is 1 − d, Far's is d: Far leads when d > 0.5
        assertEquals(List.of("Far", "Far", "Near", "Near", "Far"), mind.leaders);
        assertEquals(3, mind.history.size());
        List<Object> kept = new ArrayList<>();
        for (MemoryObject mo : mind.history.getAll()) {
            kept.add(mo.getI());
        }
        assertEquals(List.of(0.3, 0.1, 0.6), kept, "the last three readings, oldest first");
        assertEquals(3, mind.getRawMemory().getAllOfType("READING").size(), "the buffer destroyed the two oldest");
        MemoryObject coalition = (MemoryObject) mind.getRawMemory().getAllOfType("COALITION").get(0);
        assertEquals(0.5, (Double) coalition.getI(), 1e-12, "mean of 1 − d and d");
        assertEquals(0.6, mind.navigation.getActivation(), 1e-12, "the group's activation is its greatest: max(1 - 0.6, 0.6)");
        assertEquals(2, mind.navigation.getOutputs().size(), "the group's outputs are both codelets' headings");
        assertEquals("AHEAD", mind.getRawMemory().getAllOfType("Far_HEADING").get(0).getI());
        assertEquals("BACK", mind.getRawMemory().getAllOfType("Near_HEADING").get(0).getI());
    }

    @Test
    @Timeout(value = 30, unit = TimeUnit.SECONDS)
    void threadedTheGroupApplicationRuns() throws Exception {
        GroupMind mind = new GroupMind(() -> 0.8, SystemClock.INSTANCE);
        mind.start();
        try {
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(10);
            while (mind.leaders.size() < 5 && System.nanoTime() < deadline) {
                Thread.sleep(5);
            }
        } finally {
            assertTrue(mind.shutDown());
        }
        assertTrue(mind.leaders.size() >= 5, "the supervisor ran " + mind.leaders.size() + " times");
        assertTrue(mind.leaders.contains("Far"));
        assertTrue(mind.history.size() <= 3);
        assertEquals(0, mind.getFailureCount());
    }

    // ================================================================ the tests of the first application

    @Test
    @SuppressWarnings("deprecation") // CST's older names are kept on purpose
    void theApplicationIsWiredAsCstWouldWireIt() {
        AgentMind mind = new AgentMind(new Environment(() -> 0.5));
        assertEquals(6, mind.getCodeRack().getAllCodelets().size());
        assertEquals(3, mind.getCodeletGroupsNumber());
        assertEquals(3, mind.getCodeletGroupList("Behavioural").size());
        assertEquals(2, mind.getMemoryGroupList("Motor").size());
        assertEquals(1, mind.getRawMemory().getAllOfType("sonar").size());
        MemoryObject sonar = (MemoryObject) mind.getRawMemory().getAllOfType("SONAR").get(0);
        assertNotNull(sonar.getIdmemoryobject());
    }

    @Test
    void steppedTheApplicationActsAsComputedByHand() {
        // front distance per cycle; MAX picks TURN (eval 1 − d) when d < 0.5, FORWARD (eval d) when d > 0.5
        double[] distances = {0.9, 0.7, 0.3, 0.1, 0.6};
        int[] cycle = {0};
        Environment env = new Environment(() -> distances[cycle[0]]);
        SimulatedClock clock = new SimulatedClock();
        AgentMind mind = new AgentMind(env, clock);
        for (cycle[0] = 0; cycle[0] < distances.length; cycle[0]++) {
            mind.step();
        }
        assertEquals(List.of("FORWARD", "FORWARD", "TURN", "TURN", "FORWARD"), env.commands);
        MemoryObject odometer = (MemoryObject) mind.getRawMemory().getAllOfType("ODOMETER").get(0);
        assertEquals(3, odometer.getI(), "three forward moves");
        assertEquals(400L, odometer.getTimestamp(), "the last forward move was in the fifth cycle, t = 400 ms");
        MemoryObject alarm = (MemoryObject) mind.getRawMemory().getAllOfType("ALARM").get(0);
        assertEquals(1, alarm.getI(), "activation 1 − d ≥ 0.8 only at d = 0.1");
        assertEquals(300L, alarm.getTimestamp());
        MemoryContainer wheels = (MemoryContainer) mind.getRawMemory().getAllOfType("WHEELS").get(0);
        assertEquals(2, wheels.size(), "one slot per behaviour");
        assertEquals(0.4, wheels.getEvaluation(wheels.getAllMemories().indexOf(wheels.getInternalMemory("AvoidCodelet"))),
                1e-12);
    }

    @Test
    @Timeout(value = 30, unit = TimeUnit.SECONDS)
    void threadedTheApplicationTurnsAwayFromANearWall() throws Exception {
        Environment env = new Environment(() -> 0.2);
        AgentMind mind = new AgentMind(env);
        mind.start();
        try {
            assertTrue(env.turnSeen.await(10, TimeUnit.SECONDS), "the robot never turned");
        } finally {
            assertTrue(mind.shutDown());
        }
        assertTrue(env.commands.contains("TURN"));
        assertEquals(0, mind.getFailureCount());
    }
}

package io.github.conaim.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.MemoryContainer.Policy;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

/** The same stepped mind, built and run twice, writes the same memory histories. */
class DeterminismTest {

    private static final int CYCLES = 300;

    /** One memory's state after a cycle. */
    record Entry(String name, String info, Long timestamp, Double evaluation) { }

    private static String show(Object info) {
        return info instanceof double[] ? Arrays.toString((double[]) info) : String.valueOf(info);
    }

    private static Entry entry(Memory m) {
        return new Entry(m.getName(), show(m.getI()), m.getTimestamp(), m.getEvaluation());
    }

    private static Codelet codelet(String name, Runnable proc) {
        Codelet c = new Codelet() {
            @Override public void accessMemoryObjects() { }
            @Override public void calculateActivation() { }
            @Override public void proc() {
                proc.run();
            }
        };
        c.setName(name);
        return c;
    }

    /** A small sense–decide–act mind whose every random choice comes from {@code seed}. */
    private static List<List<Entry>> run(long seed) {
        Mind mind = Mind.stepped(100);
        MemoryObject sonar = mind.createMemoryObject("SONAR", new double[8]);
        MemoryContainer wheels = mind.createMemoryContainer("WHEELS");
        wheels.setPolicy(Policy.RANDOM_PROPORTIONAL);
        wheels.setSeed(seed);
        MemoryObject motor = mind.createMemoryObject("MOTOR", "NONE");
        MemoryObject count = mind.createMemoryObject("COUNT", 0);

        SplittableRandom sensorNoise = new SplittableRandom(seed);
        SplittableRandom wander = new SplittableRandom(seed + 1);
        mind.insertCodelet(codelet("Sonar", () -> {
            double[] r = new double[8];
            for (int i = 0; i < 8; i++) {
                r[i] = sensorNoise.nextDouble();
            }
            sonar.setI(r);
        }), CyclePhase.SENSING);
        mind.insertCodelet(codelet("Forward", () -> {
            double[] r = (double[]) sonar.getI();
            wheels.setI("FORWARD", Math.min(r[3], r[4]), "Forward");
        }), CyclePhase.BEHAVIOR);
        mind.insertCodelet(codelet("Turn", () -> {
            double[] r = (double[]) sonar.getI();
            wheels.setI("TURN", 1 - Math.min(r[3], r[4]), "Turn");
        }), CyclePhase.BEHAVIOR);
        mind.insertCodelet(codelet("Wander", () -> wheels.setI("WANDER", wander.nextDouble(), "Wander")),
                CyclePhase.BEHAVIOR);
        mind.insertCodelet(codelet("Motor", () -> {
            motor.setI(wheels.getI());
            motor.setEvaluation(wheels.getEvaluation());
        }), CyclePhase.MOTOR);
        Codelet counter = codelet("Counter", () -> count.setI((Integer) count.getI() + 1));
        counter.addInput(motor);
        counter.setIsMemoryObserver(true);
        mind.insertCodelet(counter);

        List<List<Entry>> history = new ArrayList<>();
        for (int c = 0; c < CYCLES; c++) {
            mind.step();
            List<Entry> snapshot = new ArrayList<>();
            for (Memory m : mind.getRawMemory().getAllMemoryObjects()) {
                if (m instanceof MemoryContainer) {
                    MemoryContainer mc = (MemoryContainer) m;
                    for (Memory inner : mc.getAllMemories()) {
                        snapshot.add(entry(inner));
                    }
                    snapshot.add(new Entry(mc.getName() + ".last", show(mc.getLastI()), mc.getTimestamp(),
                            mc.getEvaluation()));
                } else {
                    snapshot.add(entry(m));
                }
            }
            history.add(snapshot);
        }
        return history;
    }

    @Test
    void twoRunsWithTheSameSeedHaveIdenticalHistories() {
        List<List<Entry>> first = run(2020);
        List<List<Entry>> second = run(2020);
        assertEquals(CYCLES, first.size());
        for (int c = 0; c < CYCLES; c++) {
            assertEquals(first.get(c), second.get(c), "cycle " + (c + 1));
        }
    }

    @Test
    void theHistoryIsNotTrivialAndDependsOnTheSeed() {
        List<List<Entry>> h = run(2020);
        Set<String> commands = new HashSet<>();
        for (List<Entry> snapshot : h) {
            snapshot.stream().filter(e -> e.name().equals("MOTOR")).forEach(e -> commands.add(e.info()));
        }
        assertEquals(Set.of("FORWARD", "TURN", "WANDER"), commands, "the random policy chose every behaviour");
        Entry lastCount = h.get(CYCLES - 1).stream().filter(e -> e.name().equals("COUNT")).findFirst().orElseThrow();
        assertEquals(String.valueOf(CYCLES), lastCount.info(), "the subscriber ran once per motor write");
        assertEquals(Long.valueOf(100L * (CYCLES - 1)), lastCount.timestamp());
        assertNotEquals(h, run(2021), "another seed, another history");
        assertTrue(h.get(0).size() >= 6);
    }
}

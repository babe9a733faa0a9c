package io.github.conaim.cst.attention;

import static io.github.conaim.cst.attention.CstTesting.floats;
import static io.github.conaim.cst.attention.CstTesting.stepFails;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import io.github.conaim.sensory.TimedMap;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import org.junit.jupiter.api.Test;

/** CST's combined map and winners' types, hand-computed from its source, on a stepped mind. */
class CFMTest {

    private static final class Rig {
        final Mind mind = Mind.stepped(100);
        final List<MemoryObject> maps = new ArrayList<>();
        final MemoryObject weights = mind.createMemoryObject("FM_WEIGHTS");
        final MemoryObject comb = mind.createMemoryObject("COMB_FM", new CopyOnWriteArrayList<>());
        final MemoryObject type = mind.createMemoryObject("TYPE", new CopyOnWriteArrayList<>());
        final CFM cfm;

        Rig(int count, int timeWindow, int dim) {
            CopyOnWriteArrayList<String> names = new CopyOnWriteArrayList<>();
            for (int k = 0; k < count; k++) {
                names.add("F" + k);
                maps.add(mind.createMemoryObject("F" + k));
            }
            cfm = new CFM(names, timeWindow, dim, false, false);
            maps.forEach(cfm::addInput);
            cfm.addInput(weights);
            cfm.addOutput(comb);
            cfm.addOutput(type);
            mind.insertCodelet(cfm);
        }

        /** One row per feature map, given as CST's list of rows. */
        void maps(double[]... rows) {
            for (int k = 0; k < rows.length; k++) {
                CopyOnWriteArrayList<Object> window = new CopyOnWriteArrayList<>();
                window.add(floats(rows[k]));
                maps.get(k).setI(window);
            }
        }
    }

    @Test
    void theCombinedMapIsTheWeightedSumAndMapsFromTheFifthOnAreTopDown() {
        Rig r = new Rig(5, 10, 2);
        r.maps(new double[] {1, 0}, new double[] {0, 0}, new double[] {0, 0}, new double[] {0, 0},
                new double[] {0.5, 2});
        r.weights.setI(floats(1, 1, 1, 1, 1));
        r.mind.step();
        // C = [1 + 0.5, 2]; element 0: top-down 0.5 < bottom-up 1 → 0; element 1: 2 > 0 → 1
        assertEquals(floats(1.5, 2), r.comb.getI());
        assertEquals(List.of(List.of(0, 1)), r.type.getI());
        r.weights.setI(floats(1, 1, 1, 1, 3)); // raising the top-down weight
        r.mind.step();
        assertEquals(floats(2.5, 6), r.comb.getI());
        assertEquals(List.of(1, 1), ((List<?>) r.type.getI()).get(1));
        assertEquals(2, r.cfm.steps);
    }

    @Test
    void withoutWeightsOrWithAnEmptyMapTheCombinedMapIsZero() {
        Rig r = new Rig(2, 10, 2);
        r.maps(new double[] {1, 2}, new double[] {3, 4});
        r.mind.step(); // no weights yet
        assertEquals(floats(0, 0), r.comb.getI());
        r.weights.setI(floats(1, 1));
        r.maps.get(1).setI(new CopyOnWriteArrayList<>()); // an empty window
        r.mind.step();
        assertEquals(floats(0, 0), r.comb.getI());
        assertEquals(2, r.cfm.steps, "counted either way, as CST");
    }

    @Test
    void aMapMayBeOneRowATimedMapOrAnArrayAndTheWeightsADoubleArray() {
        Rig r = new Rig(3, 10, 2);
        r.maps.get(0).setI(floats(1, 2)); // one row, as CST's feature maps publish
        r.maps.get(1).setI(new TimedMap(new double[] {0.5, 0.25}, 0)); // this library's map
        r.maps.get(2).setI(new double[] {10, 20});
        r.weights.setI(new double[] {1, 2, 0.5});
        r.mind.step();
        assertEquals(floats(1 + 1 + 5, 2 + 0.5 + 10), r.comb.getI());
    }

    @Test
    void asCstTypeRowsAreAppendedInPlaceUpToTheTimeWindowAndStrictWritesANewList() {
        Rig r = new Rig(1, 2, 1);
        r.maps(new double[] {1});
        r.weights.setI(floats(1));
        Object window = r.type.getI();
        Long stamp = r.type.getTimestamp();
        for (int i = 0; i < 3; i++) {
            r.mind.step();
        }
        assertSame(window, r.type.getI());
        assertEquals(stamp, r.type.getTimestamp(), "CST does not write TYPE");
        assertEquals(2, ((List<?>) window).size(), "the time window");

        Rig s = new Rig(1, 2, 1);
        s.cfm.setStrict(true);
        s.maps(new double[] {1});
        s.weights.setI(floats(1));
        Object first = s.type.getI();
        for (int i = 0; i < 3; i++) {
            s.mind.step();
        }
        assertTrue(((List<?>) first).isEmpty(), "strict leaves the list it found alone");
        assertEquals(List.of(List.of(0), List.of(0)), s.type.getI());
    }

    @Test
    void theFeatureMapsListIsRefilledNotGrownAtEachAccess() {
        Rig r = new Rig(2, 10, 2);
        for (int i = 0; i < 3; i++) {
            r.cfm.accessMemoryObjects(); // CST's grows by two at each one
        }
        assertEquals(r.maps, r.cfm.feature_maps);
        assertSame(r.weights, r.cfm.weights);
        assertSame(r.comb, r.cfm.comb_feature_mapMO);
        assertSame(r.type, r.cfm.winnersType);
    }

    @Test
    void badInputNamesTheMemoryAndTheSizes() {
        Rig few = new Rig(2, 10, 2);
        few.maps(new double[] {1, 2}, new double[] {3, 4});
        few.weights.setI(floats(1));
        String m = stepFails(few.mind);
        assertTrue(m.contains("weights memory 'FM_WEIGHTS' has 1 weights for 2 feature maps"), m);

        Rig shortRow = new Rig(1, 10, 3);
        shortRow.maps(new double[] {1, 2});
        shortRow.weights.setI(floats(1));
        m = stepFails(shortRow.mind);
        assertTrue(m.contains("feature map memory 'F0' has a row of 2 values, the combined map 3"), m);

        Mind mind = Mind.stepped(100);
        CopyOnWriteArrayList<String> names = new CopyOnWriteArrayList<>(List.of("A", "B"));
        CFM missing = new CFM(names, 10, 2, false, false);
        missing.addInput(mind.createMemoryObject("A"));
        missing.addInput(mind.createMemoryObject("W"));
        mind.insertCodelet(missing);
        m = stepFails(mind);
        assertTrue(m.contains("needs 2 feature map inputs and the weights memory last, 3 inputs; it has 2"), m);

        Mind noType = Mind.stepped(100);
        CFM withoutType = new CFM(new CopyOnWriteArrayList<>(List.of("A")), 10, 2, false, false);
        withoutType.addInput(noType.createMemoryObject("A"));
        withoutType.addInput(noType.createMemoryObject("W"));
        withoutType.addOutput(noType.createMemoryObject("COMB_FM"));
        noType.insertCodelet(withoutType);
        m = stepFails(noType);
        assertTrue(m.contains("needs an output memory named 'TYPE'"), m);
    }
}

package io.github.conaim.cst.attention;

import static io.github.conaim.cst.attention.CstTesting.floats;
import static io.github.conaim.cst.attention.CstTesting.stepFails;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import io.github.conaim.cst.sensory.SensorBufferCodelet;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.function.Executable;

/**
 * Every public constructor and method of the CST-style classes checks its arguments against CST's
 * meaning and names the argument; CST's own hazards (a short image read as zeros, a longer map or
 * extra weights read in part, the goal's live list) stay unless the codelet is strict.
 */
class CstArgumentsTest {

    private static String refused(Executable e) {
        return assertThrows(IllegalArgumentException.class, e).getMessage();
    }

    @Test
    void bottomUpRefusesNamelessWindowlessAndNonsenseSaturations() {
        assertEquals("BottomUpFM: featmapname, the output memory's name, is null",
                refused(() -> new BottomUpFM(0, null, 10, 4, 255, 2, 2, 1, 0, false, false)));
        assertEquals("BottomUpFM 'FM': timeWin, the number of rows the time window holds, must be positive, got 0",
                refused(() -> new BottomUpFM(0, "FM", 0, 4, 255, 2, 2, 1, 0, false, false)));
        for (float s : new float[] {0f, -1f, Float.NaN, Float.POSITIVE_INFINITY}) {
            assertEquals("BottomUpFM 'FM': saturation, the input's greatest value, must be a positive finite number, got "
                    + s, refused(() -> new BottomUpFM(0, "FM", 10, 4, s, 2, 2, 1, 0, false, false)));
        }
        // 46341² × 2 = 2147488281 × 2 overflows an int: refused in long arithmetic
        assertEquals("BottomUpFM 'FM': resolution² × qdn = 4294976562 values, more than an image can hold (2147483639)",
                refused(() -> new BottomUpFM(0, "FM", 10, 4, 255, 46341, 2, 2, 0, false, false)));
        BottomUpFM ok = new BottomUpFM(0, "FM", 10, 4, 255, 2, 2, 1, 0, false, false);
        assertEquals("BottomUpFM[FM]: getFM needs an image (data_Array), got null", refused(() -> ok.getFM(null)));
    }

    @Test
    void aShortImageIsReadAsZerosAsCstUnlessStrict() {
        Mind mind = Mind.stepped(100);
        MemoryObject source = mind.createMemoryObject("SOURCE", floats(4, 0, 0));
        MemoryObject fm = mind.createMemoryObject("FM");
        BottomUpFM c = new BottomUpFM(0, "FM", 10, 4, 4, 2, 2, 1, 0, false, false);
        c.addInput(source);
        c.addOutput(fm);
        mind.insertCodelet(c);
        mind.step();
        // the fourth pixel is 0: the image is 4, 0, 0, 0, mean 1; the first region is (4 − 1) / 4
        assertEquals(List.of(0.75f, 0f, 0f, 0f), fm.getI());
        c.setStrict(true);
        String m = stepFails(mind);
        assertTrue(m.contains("input memory 'SOURCE' holds 3 values, fewer than resolution² × qdn = 4"), m);
    }

    @Test
    void topDownRefusesNaNGoalsAndCopiesItsGoalWhenStrict() {
        CopyOnWriteArrayList<Float> goal = floats(1);
        TopDownFM t = new TopDownFM(0, "TD", 10, 4, goal, 255, 2, 2, 1, false);
        assertEquals("TopDownFM[TD]: goal value 0 must be a finite pixel value, got NaN",
                refused(() -> t.setGoal(floats(Double.NaN))));
        assertEquals("TopDownFM[TD]: the goal is null; give one value per channel (qdn = 1)",
                refused(() -> t.setGoal(null)));
        assertSame(goal, t.getGoal(), "CST's live list by default");
        t.setStrict(true);
        assertNotSame(goal, t.getGoal());
        assertEquals(goal, t.getGoal());
        assertEquals("TopDownFM 'TD': saturation, the input's greatest value, must be a positive finite number, got 0.0",
                refused(() -> new TopDownFM(0, "TD", 10, 4, goal, 0, 2, 2, 1, false)));
    }

    @Test
    void cfmRefusesNullNamesAndAnEmptyWindowAndStrictlyLongerMapsAndExtraWeights() {
        assertEquals("CFM: featmapsnames holds null at index 1; each is a feature map memory's name",
                refused(() -> new CFM(new CopyOnWriteArrayList<>(Arrays.asList("A", null)), 10, 2, false, false)));
        assertEquals("CFM: timeWin, the number of rows the time window holds, must be positive, got 0",
                refused(() -> new CFM(new CopyOnWriteArrayList<>(List.of("A")), 0, 2, false, false)));
        Mind mind = Mind.stepped(100);
        CFM cfm = new CFM(new CopyOnWriteArrayList<>(List.of("A")), 10, 2, false, false);
        cfm.addInput(mind.createMemoryObject("A", floats(0.5, 0.25, 1)));
        cfm.addInput(mind.createMemoryObject("FM_WEIGHTS", floats(1, 3)));
        MemoryObject c = mind.createMemoryObject(CFM.COMB_FM);
        cfm.addOutput(c);
        cfm.addOutput(mind.createMemoryObject(CFM.TYPE));
        mind.insertCodelet(cfm);
        mind.step();
        // CST reads the first CFMdim values and the first weight: 1 × 0.5, 1 × 0.25
        assertEquals(List.of(0.5f, 0.25f), c.getI());
        cfm.setStrict(true);
        String m = stepFails(mind);
        assertTrue(m.contains("has a row of 3 values, longer than the combined map's 2"), m);
    }

    @Test
    void sensorBuffersAndMapConversionsNameTheirNullArguments() {
        assertEquals("SensorBufferCodelet: sensorName, the sensor memory's name, is null",
                refused(() -> new SensorBufferCodelet(null, "B", 3)));
        assertEquals("SensorBufferCodelet: bufferName, the buffer memory's name, is null",
                refused(() -> new SensorBufferCodelet("S", null, 3)));
        assertEquals("CstMaps.toRow: the map is null", refused(() -> CstMaps.toRow(null)));
        assertEquals("CstMaps.toTimedMap: the memory it was read from is null",
                refused(() -> CstMaps.toTimedMap(floats(1), null, 0)));
    }
}

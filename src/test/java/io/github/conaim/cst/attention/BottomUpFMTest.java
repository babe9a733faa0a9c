package io.github.conaim.cst.attention;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static io.github.conaim.cst.attention.CstTesting.floats;
import static io.github.conaim.cst.attention.CstTesting.stepFails;

import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import org.junit.jupiter.api.Test;

/** CST's bottom-up rule, hand-computed from its source, on a stepped mind. */
class BottomUpFMTest {

    /** A stepped mind with a SOURCE memory feeding a BottomUpFM that writes FM. */
    private static final class Rig {
        final Mind mind = Mind.stepped(100);
        final MemoryObject source = mind.createMemoryObject("SOURCE");
        final MemoryObject fm = mind.createMemoryObject("FM");
        final BottomUpFM codelet;

        Rig(int mapDim, float saturation, int resolution, int ratio, int qdn, int qd) {
            codelet = new BottomUpFM(0, "FM", 10, mapDim, saturation, resolution, ratio, qdn, qd, false, false);
            codelet.addInput(source);
            codelet.addOutput(fm);
            mind.insertCodelet(codelet);
        }

        Object run(Object image) {
            source.setI(image);
            mind.step();
            return fm.getI();
        }
    }

    @Test
    void aUniformImageHasNoSalience() {
        Rig r = new Rig(4, 255, 2, 2, 1, 0);
        assertEquals(floats(0, 0, 0, 0), r.run(floats(100, 100, 100, 100)));
        assertEquals(1, r.codelet.steps);
    }

    @Test
    void eachRegionIsItsMeanMinusTheImageMeanOverTheSaturation() {
        // 4x4 image, 2x2 regions of 4 pixels; only the bottom-right region is bright:
        // image mean 4·255/16 = 63.75; that region (255 − 63.75)/255 = 0.75, the others negative → 0
        Rig r = new Rig(4, 255, 4, 2, 1, 0);
        CopyOnWriteArrayList<Float> image = floats(
                0, 0, 0, 0,
                0, 0, 0, 0,
                0, 0, 255, 255,
                0, 0, 255, 255);
        assertEquals(floats(0, 0, 0, 0.75), r.run(image));
    }

    @Test
    void channelQdOfEachPixelIsRead() {
        // two values per pixel, channel 1 read: the image is 0 0 | 200 0 → mean 50, (200 − 50)/255
        Rig r = new Rig(4, 255, 2, 2, 2, 1);
        Object row = r.run(floats(9, 0, 9, 0, 9, 200, 9, 0));
        assertEquals(floats(0, 0, 150f / 255f, 0), row);
    }

    @Test
    void valuesAboveOneAreOneAndBelowAThousandthAreZero() {
        // saturation 10: (200 − 50)/10 = 15 → 1
        Rig clipped = new Rig(4, 10, 2, 2, 1, 0);
        assertEquals(floats(0, 0, 1, 0), clipped.run(floats(0, 0, 200, 0)));
        // (0.1 − 0.025)/255 ≈ 0.00029 → 0
        Rig small = new Rig(4, 255, 2, 2, 1, 0);
        assertEquals(floats(0, 0, 0, 0), small.run(floats(0.1, 0, 0, 0)));
    }

    @Test
    void theRowIsMapDimLongWithZerosAfterTheRegions() {
        Rig r = new Rig(6, 255, 2, 2, 1, 0);
        assertEquals(floats(0, 0, 0.75, 0, 0, 0), r.run(floats(0, 0, 255, 0)));
    }

    @Test
    void aSensorBufferIsReadThroughItsNewestReading() {
        Rig r = new Rig(4, 255, 2, 2, 1, 0);
        MemoryObject older = new MemoryObject();
        older.setI(floats(255, 0, 0, 0));
        MemoryObject newest = new MemoryObject();
        newest.setI(floats(0, 255, 0, 0));
        assertEquals(floats(0, 0.75, 0, 0), r.run(new ArrayList<>(List.of(older, newest))));
    }

    @Test
    void anEmptyInputPublishesNothingAndIsNotCounted() {
        Rig r = new Rig(4, 255, 2, 2, 1, 0);
        r.mind.step();
        assertEquals(null, r.fm.getI());
        r.run(new CopyOnWriteArrayList<Float>());
        assertEquals(null, r.fm.getI());
        assertEquals(0, r.codelet.steps);
    }

    @Test
    void asCstTheNewRowIsAppendedToTheListTheMemoryHeldUnlessStrict() {
        Rig cst = new Rig(4, 255, 2, 2, 1, 0);
        List<Object> window = new CopyOnWriteArrayList<>();
        cst.fm.setI(window);
        Object row = cst.run(floats(0, 0, 255, 0));
        assertEquals(List.of(row), window);
        assertEquals(floats(0, 0.75, 0, 0), cst.run(floats(0, 255, 0, 0)));
        // the memory held the first row, not the window: as CST, the window gets no second row;
        // unlike CST, the published row is not given the second one either
        assertEquals(List.of(row), window);
        assertEquals(floats(0, 0, 0.75, 0), row);

        Rig strict = new Rig(4, 255, 2, 2, 1, 0);
        strict.codelet.setStrict(true);
        List<Object> untouched = new CopyOnWriteArrayList<>();
        strict.fm.setI(untouched);
        assertEquals(floats(0, 0, 0.75, 0), strict.run(floats(0, 0, 255, 0)));
        assertTrue(untouched.isEmpty());
    }

    @Test
    void anInputLongerThanTheImageNamesTheMemoryAndTheSizes() {
        Rig r = new Rig(4, 255, 2, 2, 1, 0);
        r.source.setI(floats(1, 2, 3, 4, 5));
        String m = stepFails(r.mind);
        assertTrue(m.contains("'SOURCE' holds 5 values, more than resolution² × qdn = 4"), m);
    }

    @Test
    void aMissingOutputOrInputNamesIt() {
        Mind mind = Mind.stepped(100);
        BottomUpFM noOutput = new BottomUpFM(0, "FM", 10, 4, 255, 2, 2, 1, 0, false, false);
        noOutput.addInput(mind.createMemoryObject("SOURCE", floats(0, 0, 0, 0)));
        mind.insertCodelet(noOutput);
        String m = stepFails(mind);
        assertTrue(m.contains("needs an output memory named 'FM'"), m);

        Mind other = Mind.stepped(100);
        BottomUpFM noInput = new BottomUpFM(1, "FM", 10, 4, 255, 2, 2, 1, 0, false, false);
        noInput.addInput(other.createMemoryObject("SOURCE", floats(0, 0, 0, 0)));
        noInput.addOutput(other.createMemoryObject("FM"));
        other.insertCodelet(noInput);
        m = stepFails(other);
        assertTrue(m.contains("reads input #1 (get_sens) but has 1 input memory"), m);
    }

    @Test
    void impossibleSizesAreRejectedAtConstruction() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> new BottomUpFM(0, "FM", 10, 4, 255, 2, 2, 3, 3, false, false));
        assertTrue(e.getMessage().contains("qd = 3 outside [0, qdn = 3)"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class,
                () -> new BottomUpFM(0, "FM", 10, 3, 255, 2, 2, 1, 0, false, false));
        assertTrue(e.getMessage().contains("mapDim 3 cannot hold convolution_ratio² = 4 regions"), e.getMessage());
    }

    @Test
    void getFmComputesTheRegionsOfOneChannel() {
        BottomUpFM fm = new BottomUpFM(0, "FM", 10, 4, 255, 2, 2, 1, 0, false, false);
        assertEquals(floats(0.75, 0, 0, 0), fm.getFM(floats(255, 0, 0, 0)));
    }
}

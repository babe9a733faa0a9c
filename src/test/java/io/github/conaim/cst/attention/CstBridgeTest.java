package io.github.conaim.cst.attention;

import static io.github.conaim.cst.attention.CstTesting.floats;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.attention.DecisionMakingCodelet;
import io.github.conaim.attention.ExponentialInhibitionOfReturn;
import io.github.conaim.attention.IorParameters;
import io.github.conaim.attention.SalienceMapCodelet;
import io.github.conaim.attention.Winner;
import io.github.conaim.attention.pioneer.AttentionParameters;
import io.github.conaim.attention.pioneer.AttentionPathway;
import io.github.conaim.core.Codelet;
import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import io.github.conaim.cst.sensory.SensorBufferCodelet;
import io.github.conaim.sensory.TimedMap;
import io.github.conaim.sim.SimOutsideCommunication;
import io.github.conaim.sim.scene.SceneLoader;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/**
 * CST's attention API and this library's, both ways: a CST pipeline (sensor buffer → BottomUpFM
 * → CFM) into this library's salience map, winner-takes-all and inhibition of return, stepped
 * and threaded; and the Pioneer pathway's feature maps read by CST's CFM.
 */
@Timeout(value = 30, unit = TimeUnit.SECONDS)
class CstBridgeTest {

    /** Inhibition from the firing on (no pre, no excitation), long enough to outlast a test. */
    private static final IorParameters INHIBIT_AT_ONCE = new IorParameters(0, 0, 60_000, 100, 1000, 0.5);

    // a 2x2 image, one pixel per region: pixels 160 and 200 on a mean of 90 → (70/255, 110/255)
    private static final CopyOnWriteArrayList<Float> TWO_STIMULI = floats(0, 160, 200, 0);
    // pixel 0 alone: mean 50 → 150/255
    private static final CopyOnWriteArrayList<Float> LEFT_STIMULUS = floats(200, 0, 0, 0);

    /** The pipeline's codelets and memories. */
    private static final class Pipeline {
        final MemoryObject camera;
        final MemoryObject combFm;
        final MemoryObject type;
        final MemoryObject attentional;
        final MemoryObject winners;
        final MemoryObject winner;
        final List<Codelet> codelets = new ArrayList<>();
        final SalienceMapCodelet salience;

        Pipeline(Mind mind, boolean threaded) {
            camera = mind.createMemoryObject("CAMERA");
            MemoryObject buffer = mind.createMemoryObject("CAMERA_BUFFER", new CopyOnWriteArrayList<>());
            MemoryObject bottomUp = mind.createMemoryObject("BU_FM");
            MemoryObject weights = mind.createMemoryObject("FM_WEIGHTS", floats(1));
            combFm = mind.createMemoryObject(CombFeatMapCodelet.COMB_FM, new CopyOnWriteArrayList<>());
            type = mind.createMemoryObject(CombFeatMapCodelet.TYPE, new CopyOnWriteArrayList<>());
            MemoryObject combined = mind.createMemoryObject("COMBINED");
            attentional = mind.createMemoryObject("ATTENTIONAL");
            MemoryObject salienceMap = mind.createMemoryObject("SALIENCE");
            winners = mind.createMemoryObject("WINNERS", List.of());
            winner = mind.createMemoryObject("WINNER", -1);

            SensorBufferCodelet sensorBuffer = new SensorBufferCodelet("CAMERA", "CAMERA_BUFFER", 5);
            sensorBuffer.addInput(camera);
            sensorBuffer.addOutput(buffer);
            BottomUpFM bottomUpFm = new BottomUpFM(0, "BU_FM", 5, 4, 255, 2, 2, 1, 0, false, false);
            bottomUpFm.addInput(buffer);
            bottomUpFm.addOutput(bottomUp);
            CFM cfm = new CFM(new CopyOnWriteArrayList<>(List.of("BU_FM")), 5, 4, false, false);
            cfm.addInput(bottomUp);
            cfm.addInput(weights);
            cfm.addOutput(combFm);
            cfm.addOutput(type);
            RowToTimedMapCodelet toTimedMap = new RowToTimedMapCodelet(combFm, combined, 4);
            salience = new SalienceMapCodelet(combined, attentional, salienceMap, 4);
            DecisionMakingCodelet decision = new DecisionMakingCodelet(salienceMap, attentional, winners, winner,
                    new ExponentialInhibitionOfReturn(INHIBIT_AT_ONCE), 4);
            codelets.addAll(List.of(sensorBuffer, bottomUpFm, cfm, toTimedMap, salience, decision));
            if (threaded) {
                for (Codelet c : codelets) {
                    c.setStrict(true); // no CST pauses, no lists changed in place
                    c.setIsMemoryObserver(true);
                }
                attentional.removeMemoryObserver(salience); // M(t) is read, not a trigger: no loop
            }
            mind.insertCodelet(sensorBuffer, CyclePhase.PERCEPTION);
            mind.insertCodelet(bottomUpFm, CyclePhase.PERCEPTION);
            mind.insertCodelet(cfm, CyclePhase.ATTENTION);
            mind.insertCodelet(toTimedMap, CyclePhase.ATTENTION);
            mind.insertCodelet(salience, CyclePhase.ATTENTION);
            mind.insertCodelet(decision, CyclePhase.ATTENTION);
        }

        @SuppressWarnings("unchecked")
        List<Winner> winners() {
            return (List<Winner>) winners.getI();
        }
    }

    @Test
    void aSteppedCstPipelineFeedsWinnerTakesAllAndInhibitionOfReturn() {
        Mind mind = Mind.stepped(100);
        Pipeline p = new Pipeline(mind, false);
        p.camera.setI(TWO_STIMULI);
        List<Integer> focus = new ArrayList<>();
        for (int cycle = 0; cycle < 3; cycle++) {
            mind.step();
            focus.add((Integer) p.winner.getI());
        }
        float left = 70f / 255f;
        float right = 110f / 255f;
        assertEquals(floats(0, left, right, 0), p.combFm.getI(), "CFM: the bottom-up map, weight 1");
        assertEquals(List.of(0, 0, 0, 0), ((List<?>) p.type.getI()).get(2), "one map, bottom-up");
        // t = 0: L = C, ξ = 2, M(0) = 1 (no course yet). t = 100: L = C · M(0) = C, ξ = 2 again;
        // M(100)[i] = 1 − k(100) · exp(−(i − 2)²/0.5), k(100) = e^−0.1 − e^−1.
        // t = 200: L[1] = (70/255)(1 − k(100) e^−2) ≈ 0.2546 > L[2] = (110/255)(1 − k(100)) ≈ 0.1997
        assertEquals(List.of(2, 2, 1), focus);
        assertEquals(List.of(new Winner(2, 0, Winner.Origin.EXOGENOUS), new Winner(1, 200, Winner.Origin.EXOGENOUS)),
                p.winners());
        double k200 = Math.exp(-0.2) - Math.exp(-2);
        TimedMap m = (TimedMap) p.attentional.getI();
        // M(200): the winner at 2 fired 200 ms ago, the one at 1 now (no contribution yet)
        assertEquals(1 - k200 * Math.exp(-8), m.get(0), 1e-12);
        assertEquals(1 - k200 * Math.exp(-2), m.get(1), 1e-12);
        assertEquals(1 - k200, m.get(2), 1e-12);
        assertEquals(1 - k200 * Math.exp(-2), m.get(3), 1e-12);
    }

    @Test
    void steppedAndThreadedPipelinesChooseTheSameWinners() throws Exception {
        Mind stepped = Mind.stepped(100);
        Pipeline s = new Pipeline(stepped, false);
        List<Integer> steppedFocus = new ArrayList<>();
        for (CopyOnWriteArrayList<Float> image : List.of(TWO_STIMULI, LEFT_STIMULUS)) {
            s.camera.setI(image);
            stepped.step();
            steppedFocus.add((Integer) s.winner.getI());
        }
        assertEquals(List.of(2, 0), steppedFocus);

        Mind threaded = new Mind();
        Pipeline t = new Pipeline(threaded, true);
        AtomicReference<CountDownLatch> decided = new AtomicReference<>(new CountDownLatch(1));
        t.winners.addMemoryObserver(() -> decided.get().countDown()); // the decision maker's last write
        threaded.start();
        try {
            List<Integer> threadedFocus = new ArrayList<>();
            for (CopyOnWriteArrayList<Float> image : List.of(TWO_STIMULI, LEFT_STIMULUS)) {
                decided.set(new CountDownLatch(1));
                t.camera.setI(image); // one write: one run of each codelet down the pipeline
                assertTrue(decided.get().await(10, TimeUnit.SECONDS), "the pipeline did not decide");
                threadedFocus.add((Integer) t.winner.getI());
            }
            assertEquals(steppedFocus, threadedFocus);
            List<Winner> w = t.winners();
            assertEquals(2, w.size());
            assertEquals(List.of(2, 0), List.of(w.get(0).index(), w.get(1).index()));
            assertEquals(Winner.Origin.EXOGENOUS, w.get(1).origin());
            assertEquals(floats(150f / 255f, 0, 0, 0), t.combFm.getI());
        } finally {
            assertTrue(threaded.shutDown());
        }
    }

    @Test
    void thePioneerPathwaysFeatureMapsAreReadByCstsCfm() {
        SimOutsideCommunication body = SimOutsideCommunication.of(new SceneLoader().loadStandard("validation"));
        Mind mind = Mind.stepped(100);
        AttentionPathway pathway = AttentionPathway.install(mind, body, AttentionParameters.DEFAULTS);
        MemoryObject comb = mind.createMemoryObject(CombFeatMapCodelet.COMB_FM, new CopyOnWriteArrayList<>());
        MemoryObject type = mind.createMemoryObject(CombFeatMapCodelet.TYPE, new CopyOnWriteArrayList<>());
        CFM cfm = new CFM(new CopyOnWriteArrayList<>(List.of(AttentionPathway.DIRECTION_FEATURE_MAP,
                AttentionPathway.DISTANCE_FEATURE_MAP)), 10, 8, false, false);
        cfm.addInput(pathway.getDirectionMemory()); // TimedMaps
        cfm.addInput(pathway.getDistanceMemory());
        cfm.addInput(pathway.getWeightsMemory()); // double[] {1, 1}
        cfm.addOutput(comb);
        cfm.addOutput(type);
        mind.insertCodelet(cfm, CyclePhase.ATTENTION);
        int compared = 0;
        for (int cycle = 0; cycle < 30; cycle++) {
            mind.step();
            body.step();
            TimedMap ours = pathway.combined();
            if (ours == null) {
                continue;
            }
            List<?> row = (List<?>) comb.getI();
            for (int i = 0; i < 8; i++) {
                // C = 1·F1 + 1·F2, in float (CST) and in double (this library)
                float expected = (float) pathway.direction().get(i) + (float) pathway.distance().get(i);
                assertEquals(expected, (Float) row.get(i), "cycle " + cycle + ", element " + i);
                assertEquals(ours.get(i), (Float) row.get(i), 1e-6);
            }
            compared++;
        }
        assertTrue(compared >= 29, "compared " + compared + " cycles");
    }
}

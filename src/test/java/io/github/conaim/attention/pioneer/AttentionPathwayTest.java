package io.github.conaim.attention.pioneer;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.github.conaim.attention.Winner;
import io.github.conaim.core.Codelet;
import io.github.conaim.core.Mind;
import io.github.conaim.robot.Motor;
import io.github.conaim.robot.OutsideCommunication;
import io.github.conaim.robot.Pose;
import io.github.conaim.robot.Sensor;
import io.github.conaim.sensory.TimedMap;
import io.github.conaim.sensory.pioneer.DirectionScore;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;

class AttentionPathwayTest {

    /** A body whose readings the test sets. */
    static final class FixedBody implements OutsideCommunication {
        double[] sonar = new double[8];
        double[] laser = new double[180];

        @Override
        public Sensor<double[]> getSonar() {
            return sensor("sonar", () -> sonar.clone());
        }

        @Override
        public Sensor<double[]> getLaser() {
            return sensor("laser", () -> laser.clone());
        }

        @Override
        public Sensor<Pose> getGroundTruth() {
            return sensor("pose", () -> new Pose(0, 0, 0));
        }

        @Override
        public Motor getLeftWheel() {
            throw new UnsupportedOperationException();
        }

        @Override
        public Motor getRightWheel() {
            throw new UnsupportedOperationException();
        }

        private static <T> Sensor<T> sensor(String name, java.util.function.Supplier<T> s) {
            return new Sensor<>() {
                @Override
                public T getData() {
                    return s.get();
                }

                @Override
                public String getName() {
                    return name;
                }
            };
        }
    }

    private static FixedBody sliceFiveAtTwoMetres() {
        FixedBody b = new FixedBody();
        Arrays.fill(b.sonar, 1.0);
        Arrays.fill(b.laser, 10.0);
        Arrays.fill(b.laser, 110, 132, 2.0); // slice 5
        return b;
    }

    @Test
    void installsEveryCodeletInTheDeclaredOrder() {
        Mind mind = Mind.stepped(100);
        AttentionPathway.install(mind, sliceFiveAtTwoMetres(), AttentionParameters.DEFAULTS);
        List<String> names = mind.getSteppedOrder().stream().map(Codelet::getName).toList();
        assertEquals(List.of("GetSonarCodelet", "GetLaserCodelet", "SensorBuffer[SONAR]", "SensorBuffer[LASER]",
                "DirectionFeatureMap", "DistanceFeatureMap", "CombinedFeatureMap", "SalienceMap", "DecisionMaking"), names);
    }

    @Test
    void firstCyclesWorkedByHand() {
        Mind mind = Mind.stepped(100);
        AttentionPathway p = AttentionPathway.install(mind, sliceFiveAtTwoMetres(), AttentionParameters.DEFAULTS);
        assertArrayEquals(new double[] {1, 1, 1, 1, 1, 1, 1, 1}, p.attentional().toArray(), 0.0);
        assertEquals(-1, p.winner());
        mind.step(); // t = 0
        // normalised laser: 158 ones and 22 × 0.2, mean = 162.4 / 180
        double far = 17.6 / 180;
        double near = 126.4 / 180;
        double[] f2 = {far, far, far, far, far, near, far, far};
        assertArrayEquals(new double[8], p.direction().toArray(), 0.0);
        assertArrayEquals(f2, p.distance().toArray(), 1e-12);
        assertArrayEquals(f2, p.combined().toArray(), 1e-12);
        assertArrayEquals(f2, p.salience().toArray(), 1e-12);
        assertEquals(5, p.winner());
        assertEquals(List.of(new Winner(5, 0, Winner.Origin.EXOGENOUS)), p.winners());
        assertEquals(1, p.recordedWinners());

        mind.step(); // t = 100: nothing moved, every sign 0, F1 = 1 everywhere
        assertArrayEquals(new double[] {1, 1, 1, 1, 1, 1, 1, 1}, p.direction().toArray(), 1e-12);
        double[] c = f2.clone();
        for (int i = 0; i < 8; i++) {
            c[i] += 1.0;
        }
        assertArrayEquals(c, p.combined().toArray(), 1e-12);
        assertEquals(100L, p.salience().getTimestamp());
        assertEquals(1, p.recordedWinners()); // still 5

        p.getWeightsMemory().setI(new double[] {0.0, 2.0});
        mind.step();
        for (int i = 0; i < 8; i++) {
            assertEquals(2 * f2[i], p.combined().get(i), 1e-12);
        }
    }

    @Test
    void resetForgetsBuffersAndWinners() {
        Mind mind = Mind.stepped(100);
        AttentionPathway p = AttentionPathway.install(mind, sliceFiveAtTwoMetres(), AttentionParameters.DEFAULTS);
        for (int i = 0; i < 25; i++) {
            mind.step();
        }
        assertEquals(25, p.getLaserBuffer().getBuffer().size());
        p.reset();
        assertEquals(0, p.getSonarBuffer().getBuffer().size());
        assertEquals(List.of(), p.winners());
        mind.step(); // t = 2500: like a first cycle
        assertArrayEquals(new double[8], p.direction().toArray(), 0.0);
        assertEquals(List.of(new Winner(5, 2500, Winner.Origin.EXOGENOUS)), p.winners());
    }

    @Test
    void twoRunsOfTheSameInputsAreBitIdentical() {
        TimedMap[] a = run();
        TimedMap[] b = run();
        assertArrayEquals(a, b);
    }

    private static TimedMap[] run() {
        Mind mind = Mind.stepped(100);
        FixedBody body = sliceFiveAtTwoMetres();
        AttentionPathway p = AttentionPathway.install(mind, body, AttentionParameters.DEFAULTS
                .withDirectionScore(DirectionScore.RARITY));
        TimedMap[] out = new TimedMap[120];
        for (int i = 0; i < 120; i++) {
            body.sonar[i % 8] = 0.3 + 0.005 * i;     // something moves around the robot
            body.laser[(7 * i) % 180] = 1.0 + 0.05 * i;
            mind.step();
            out[i] = p.attentional();
        }
        return out;
    }

    @Test
    void parametersAreValidatedAndDefaultToTheSpec() {
        AttentionParameters d = AttentionParameters.DEFAULTS;
        assertEquals(50, d.bufferSize());
        assertArrayEquals(new double[] {1.0, 1.0}, d.featureWeights());
        assertEquals(DirectionScore.AGREEMENT, d.features().directionScore());
        assertEquals(DirectionScore.RARITY, d.withDirectionScore(DirectionScore.RARITY).features().directionScore());
        assertThrows(IllegalArgumentException.class, () -> d.withBufferSize(1));
        assertThrows(IllegalArgumentException.class, () -> d.withFeatureWeights(Double.NaN, 1));
        Mind mind = Mind.stepped(100);
        AttentionPathway p = AttentionPathway.install(mind, sliceFiveAtTwoMetres(), d.withBufferSize(7));
        assertEquals(7, p.getSonarBuffer().getBuffer().capacity());
        assertSame(p.getSalienceMemory(), mind.getRawMemory().getAllOfType(AttentionPathway.SALIENCE_MAP).get(0));
    }
}

package io.github.conaim.agent;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.attention.NoInhibitionOfReturn;
import io.github.conaim.attention.pioneer.TouchHearingAttention;
import io.github.conaim.behavior.FixedWheelsBehaviorCodelet;
import io.github.conaim.behavior.WheelCommand;
import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.core.Mind;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.StateMode;
import io.github.conaim.robot.BumperReading;
import io.github.conaim.robot.Bumpers;
import io.github.conaim.robot.Sensor;
import io.github.conaim.robot.Sensors;
import io.github.conaim.robot.codelets.GetSensorCodelet;
import io.github.conaim.sensory.pioneer.TouchHearingFeatureParameters;
import io.github.conaim.sim.SimOutsideCommunication;
import io.github.conaim.sim.scene.SceneLoader;
import java.util.List;
import org.junit.jupiter.api.Test;

class SenseTest {

    private static final AgentSpec SONAR_AGENT = AgentSpec.thesis(false, StateMode.SONAR, ActionSet.NON_ATTENTIVE);
    private static final AgentSpec SALIENCE_AGENT = AgentSpec.thesis(true, StateMode.SALIENCE,
            ActionSet.GO_TO_SALIENCE);

    /** The five-range body of the builder test, with a two-segment bumper ring touched on segment 1. */
    static final class BumpedBody extends LearningAgentBuilderTest.FiveRangeBody implements Bumpers {
        final BumperReading reading = new BumperReading(0, new boolean[] {false, true}, new long[] {-1, 0});

        @Override
        public Sensor<BumperReading> getBumper() {
            return Sensors.of("bumper", () -> reading);
        }

        @Override
        public double getBumperSegmentBearing(int k) {
            return k == 0 ? 0 : Math.PI;
        }
    }

    /** A capability of one's own: a thermometer. */
    interface Thermometer {
        double celsius();
    }

    static final class WarmBody extends LearningAgentBuilderTest.FiveRangeBody implements Thermometer {
        @Override
        public double celsius() {
            return 21.5;
        }
    }

    /** A sense of one's own, for a capability the library does not know. */
    record Warmth() implements Sense {
        @Override
        public String name() {
            return "warmth";
        }

        @Override
        public Class<?> capability() {
            return Thermometer.class;
        }

        @Override
        public Class<?> readingType() {
            return Double.class;
        }

        @Override
        public Installed install(Mind mind, Object body) {
            MemoryObject m = mind.createMemoryObject("WARMTH");
            Thermometer t = (Thermometer) body;
            mind.insertCodelet(new GetSensorCodelet<>(Sensors.of("thermometer", t::celsius), m), CyclePhase.SENSING);
            return new Installed(this, m, null, 0);
        }
    }

    @Test
    void theDefaultsAreTheThesisSenses() {
        assertEquals(List.of(new Sense.Sonar()), SONAR_AGENT.senses());
        assertEquals(List.of(new Sense.Sonar(), new Sense.Laser()), SALIENCE_AGENT.senses());
        assertEquals(List.of("sonar", "laser", "touch", "hearing"), SALIENCE_AGENT
                .withSenses(new Sense.Touch(), new Sense.Hearing()).senses().stream().map(Sense::name).toList());
    }

    @Test
    void aSpecRefusesRepeatedOrMissingSenses() {
        IllegalArgumentException twice = assertThrows(IllegalArgumentException.class,
                () -> SONAR_AGENT.withSenses(new Sense.Touch(), new Sense.Touch(2.0,
                        TouchHearingFeatureParameters.DEFAULTS)));
        assertTrue(twice.getMessage().contains("touch is listed twice"), twice.getMessage());
        IllegalArgumentException noSonar = assertThrows(IllegalArgumentException.class,
                () -> SONAR_AGENT.withSenses(List.of(new Sense.Touch())));
        assertTrue(noSonar.getMessage().contains("lack sonar"), noSonar.getMessage());
        IllegalArgumentException noLaser = assertThrows(IllegalArgumentException.class,
                () -> SALIENCE_AGENT.withSenses(List.of(new Sense.Sonar())));
        assertTrue(noLaser.getMessage().contains("lack laser"), noLaser.getMessage());
    }

    @Test
    void theBuilderRefusesBySenseNameWhatTheBodyLacks() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> LearningAgent.build(SONAR_AGENT.withSenses(new Sense.Hearing()),
                        new LearningAgentBuilderTest.FiveRangeBody(), 1L));
        assertTrue(e.getMessage().contains("has no hearing (Microphones), which the sense hearing"), e.getMessage());
    }

    @Test
    void touchWorksForANonAttentiveAgent() {
        BumpedBody body = new BumpedBody();
        LearningAgent agent = LearningAgent.build(SONAR_AGENT.withSenses(new Sense.Touch()), body, 1L);
        assertNull(agent.attention());
        assertNull(agent.touchAndHearing());
        agent.mind().step();
        Sense.Installed touch = agent.senses().of("touch");
        assertSame(body.reading, touch.reading().getI(), "the bumper's reading, copied by the SENSING codelet");
        assertNotNull(touch.featureMap().getI(), "the touch map ran in PERCEPTION");
        assertEquals(List.of("sonar", "touch"), List.copyOf(agent.senses().installed().keySet()));
        IllegalArgumentException none = assertThrows(IllegalArgumentException.class,
                () -> agent.senses().of("hearing"));
        assertTrue(none.getMessage().contains("[sonar, touch]"), none.getMessage());
    }

    @Test
    void featureMapsJoinTheCombinedMapInTheListedOrder() {
        SimOutsideCommunication body = SimOutsideCommunication.of(new SceneLoader().loadStandard("static"));
        LearningAgent agent = LearningAgent.build(SALIENCE_AGENT.withSenses(
                new Sense.Hearing(3.0, TouchHearingFeatureParameters.DEFAULTS),
                new Sense.Touch(2.0, TouchHearingFeatureParameters.DEFAULTS)), body, 1L);
        // F1 and F2 weigh 1 (SPEC §4), then hearing 3 and touch 2, as listed
        assertArrayEquals(new double[] {1, 1, 3, 2},
                (double[]) agent.attention().getWeightsMemory().getI(), 0.0);
        TouchHearingAttention th = agent.touchAndHearing();
        assertSame(agent.senses().of("touch").featureMap(), th.getTouchMemory());
        assertSame(agent.senses().of("hearing").featureMap(), th.getHearingMemory());

        // the builder's touch-and-hearing options are the same senses, after sonar and laser
        LearningAgent.Builder b = LearningAgent.builder(SALIENCE_AGENT, body)
                .touchAndHearing(TouchHearingAttention.Options.BOTH.withWeights(2.0, 3.0));
        LearningAgent viaOptions = b.build();
        assertEquals(List.of(new Sense.Sonar(), new Sense.Laser(), new Sense.Touch(2.0,
                TouchHearingFeatureParameters.DEFAULTS), new Sense.Hearing(3.0, TouchHearingFeatureParameters.DEFAULTS)),
                viaOptions.spec().senses());
        assertArrayEquals(new double[] {1, 1, 2, 3},
                (double[]) viaOptions.attention().getWeightsMemory().getI(), 0.0);
    }

    @Test
    void touchNowGoesWithAnotherInhibitionOfReturn() {
        SimOutsideCommunication body = SimOutsideCommunication.of(new SceneLoader().loadStandard("static"));
        LearningAgent agent = LearningAgent.builder(SALIENCE_AGENT.withSenses(new Sense.Touch()), body)
                .inhibitionOfReturn(new NoInhibitionOfReturn(1000)).build();
        assertArrayEquals(new double[] {1, 1, 1}, (double[]) agent.attention().getWeightsMemory().getI(), 0.0);
    }

    @Test
    void aSenseOfOnesOwnFeedsABehaviour() {
        double[] heard = new double[1];
        AgentSpec spec = SONAR_AGENT.withSenses(new Warmth());
        LearningAgent agent = LearningAgent.builder(spec, new WarmBody())
                .behaviour(Action.DO_NOTHING, (s, senses) -> {
                    MemoryObject warmth = senses.of("warmth").reading();
                    return new FixedWheelsBehaviorCodelet(Action.DO_NOTHING, new WheelCommand(0, 0)) {
                        @Override
                        public void proc() {
                            heard[0] = (Double) warmth.getI();
                            super.proc();
                        }
                    };
                }).build();
        agent.mind().step();
        assertEquals(21.5, heard[0], 0.0);
        IllegalArgumentException cold = assertThrows(IllegalArgumentException.class,
                () -> LearningAgent.build(spec, new LearningAgentBuilderTest.FiveRangeBody(), 1L));
        assertTrue(cold.getMessage().contains("warmth (Thermometer)"), cold.getMessage());
    }

    /** The simulated world reports its step, and the mind built on it steps the same period. */
    @Test
    void theMindStepsTheBodysCyclePeriod() {
        io.github.conaim.sim.scene.Scene scene = new SceneLoader().loadStandard("static");
        io.github.conaim.sim.scene.WorldSettings w = scene.world();
        SimOutsideCommunication fifty = SimOutsideCommunication.of(scene.withWorld(
                new io.github.conaim.sim.scene.WorldSettings(50, w.subSteps(), w.sonarNoiseStd(), w.laserNoiseStd())));
        assertEquals(java.util.OptionalInt.of(50), fifty.cyclePeriodMs());
        LearningAgent agent = LearningAgent.build(SALIENCE_AGENT, fifty, 1L);
        long before = agent.mind().getClock().millis();
        agent.mind().step();
        assertEquals(50, agent.mind().getClock().millis() - before, "one cycle is the body's 50 ms");
        LookingAgent looking = LearningAgent.builder(SALIENCE_AGENT, fifty).buildLooking(new WheelCommand(0, 0));
        before = looking.mind().getClock().millis();
        looking.mind().step();
        assertEquals(50, looking.mind().getClock().millis() - before, "the looking agent's too");
        assertEquals(java.util.OptionalInt.empty(), new LearningAgentBuilderTest.FiveRangeBody().cyclePeriodMs(),
                "a body of one's own need not fix it");
        LearningAgent own = LearningAgent.build(AgentSpec.thesis(false, StateMode.SONAR, ActionSet.of(
                Action.DO_NOTHING)), new LearningAgentBuilderTest.FiveRangeBody(), 1L);
        before = own.mind().getClock().millis();
        own.mind().step();
        assertEquals(AgentSpec.DEFAULT_CYCLE_PERIOD_MS, own.mind().getClock().millis() - before,
                "then the mind steps SPEC §1's 100 ms");
    }
}

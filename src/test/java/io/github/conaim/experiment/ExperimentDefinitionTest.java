package io.github.conaim.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.agent.Sense;
import io.github.conaim.behavior.FixedWheelsBehaviorCodelet;
import io.github.conaim.behavior.WheelCommand;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.StateMode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;

/** Experiments as values: the thesis's six, one's own, their catalogue and their JSON. */
class ExperimentDefinitionTest {

    enum Hop implements Action {
        HOP;

        @Override
        public Motion motion() {
            return Motion.FORWARD;
        }
    }

    @Test
    void theThesisSixAreSPEC7() {
        assertEquals(List.of("EXP01", "EXP02", "EXP03", "EXP04", "EXP05", "EXP06"),
                Experiment.thesis().stream().map(Experiment::name).toList());
        for (Experiment e : Experiment.thesis()) {
            int n = Integer.parseInt(e.name().substring(3));
            assertEquals(n <= 3 ? "static" : "dynamic", e.scene(), e.name());
            assertEquals(n != 1 && n != 4, e.attentive(), e.name());
            assertEquals(e.attentive() ? List.of(StateMode.SALIENCE, StateMode.SONAR, StateMode.SALIENCE_SONAR)
                    : List.of(StateMode.SONAR), e.modes(), e.name());
            assertEquals(Sense.defaults(e.attentive()), e.senses(), e.name());
            assertTrue(e.behaviours().isEmpty() && e.isThesis(), e.name());
            assertSame(n <= 3 ? Experiment.EXP01 : Experiment.EXP04, e.baseline(), e.name());
        }
        assertEquals(ActionSet.GO_TO_SALIENCE, Experiment.EXP05.actions());
        assertEquals(ActionSet.KEEP_AWAY, Experiment.EXP03.actions());
        assertEquals(Experiment.Agent.KEEP_AWAY, Experiment.EXP06.agent());
        assertEquals(Experiment.Agent.NON_ATTENTIVE, Experiment.EXP04.agent());
        assertSame(Experiment.EXP02, Experiment.parse("exp2"));
        assertSame(Experiment.EXP06, Experiment.parse(" 6 "));
    }

    @Test
    void oneOfOnesOwnIsCheckedWhenBuilt() {
        Experiment hop = Experiment.EXP02.toBuilder("HOP02")
                .actions(ActionSet.of(Action.MOVE_FORWARD, Action.ROTATE_TOWARDS_WINNER, Hop.HOP))
                .behaviour(Hop.HOP, (spec, senses) -> new FixedWheelsBehaviorCodelet(Hop.HOP, new WheelCommand(6, 6)))
                .build();
        assertFalse(hop.isThesis());
        assertTrue(hop.attentive());
        assertSame(Experiment.EXP01, hop.baseline(), "derived from EXP02, its baseline is EXP02's");
        assertEquals(List.of("HOP"), List.copyOf(hop.behaviours().keySet()));
        assertEquals(Experiment.Agent.GO_TO_SALIENCE, hop.agent());
        assertFalse(new Configuration(hop, StateMode.SALIENCE).thesis(), "a configuration of one's own is not the thesis's");

        assertThrows(IllegalArgumentException.class, () -> Experiment.builder("EXP-1"));
        assertThrows(IllegalArgumentException.class, () -> Experiment.builder("1EXP"));
        String[] messages = {
            message(() -> Experiment.builder("A").modes(StateMode.SALIENCE).build()),
            message(() -> Experiment.builder("A").actions(ActionSet.GO_TO_SALIENCE).build()),
            message(() -> Experiment.builder("A").behaviour(Hop.HOP, (s, x) -> null).build()),
            message(() -> Experiment.builder("A").baseline(Experiment.EXP02).build()),
            message(() -> Experiment.builder("A").modes(StateMode.SONAR, StateMode.SONAR).build()),
            message(() -> Experiment.builder("A").modes().build()),
            message(() -> Experiment.builder("A").attentive(true).senses(new Sense.Sonar()).build()),
            message(() -> Experiment.builder("A").senses(new Sense.Touch()).build()),
        };
        assertTrue(messages[0].contains("mode SALIENCE needs the attention pathway"), messages[0]);
        assertTrue(messages[1].contains("action ROTATE_TOWARDS_WINNER needs the attentional winner"), messages[1]);
        assertTrue(messages[2].contains("a behaviour is given for HOP"), messages[2]);
        assertTrue(messages[3].contains("the baseline EXP02 is attentive"), messages[3]);
        assertTrue(messages[4].contains("listed twice"), messages[4]);
        assertTrue(messages[5].contains("no state mode"), messages[5]);
        assertTrue(messages[6].contains("lack laser, which the attention pathway reads"), messages[6]);
        assertTrue(messages[7].contains("lack sonar, which the learner's state reads"), messages[7]);
        Experiment attending = Experiment.EXP01.toBuilder("ATT01").attentive(true).modes(StateMode.SALIENCE)
                .actions(ActionSet.GO_TO_SALIENCE).baseline(Experiment.EXP01).build();
        assertEquals(Sense.defaults(true), attending.senses(), "a copy's default senses follow attentive");
        for (String m : messages) {
            assertTrue(m.startsWith("experiment A: "), m);
        }
    }

    private static String message(Runnable r) {
        return assertThrows(IllegalArgumentException.class, r::run).getMessage();
    }

    @Test
    void aCatalogueFindsByNameAndRefusesATakenOne() {
        Experiment mine = Experiment.builder("Mine").build();
        Experiments c = Experiments.thesis().with(mine);
        assertSame(mine, c.parse("MINE"));
        assertSame(Experiment.EXP03, c.parse("3"));
        assertEquals(7, c.all().size());
        assertEquals(6, Experiments.thesis().all().size(), "with returns a new catalogue");
        String unknown = message(() -> c.parse("EXP9"));
        assertTrue(unknown.endsWith("known: EXP01, EXP02, EXP03, EXP04, EXP05, EXP06, Mine"), unknown);
        assertTrue(message(() -> c.with(Experiment.builder("exp01").build())).contains("two experiments are named exp01"));
        assertTrue(message(() -> c.with(Experiment.builder("mine").build())).contains("two experiments are named mine"));
    }

    @Test
    void aRunsStoredDefinitionReadsBackWithItsOwnActionsNamed() {
        Experiment hop = Experiment.EXP01.toBuilder("HOP01")
                .actions(ActionSet.of(Action.MOVE_FORWARD, Hop.HOP))
                .senses(new Sense.Sonar(), new Sense.Touch())
                .modes(StateMode.SONAR_NEAREST, StateMode.SONAR)
                .behaviour(Hop.HOP, (spec, senses) -> new FixedWheelsBehaviorCodelet(Hop.HOP, new WheelCommand(6, 6)))
                .baseline(Experiment.EXP01)
                .build();
        String json = ExperimentJson.toJson(hop);
        Experiment back = ExperimentJson.parseStored(json, "experiment.json");
        assertEquals("HOP01", back.name());
        assertEquals(List.of(StateMode.SONAR_NEAREST, StateMode.SONAR), back.modes());
        assertEquals(List.of("MOVE_FORWARD", "HOP"), back.actions().asList().stream().map(Action::name).toList());
        assertEquals(Action.Motion.FORWARD, back.actions().get(1).motion());
        assertEquals(List.of("sonar", "touch"), back.senses().stream().map(Sense::name).toList());
        assertSame(Experiment.EXP01, back.baseline());
        assertEquals(json, ExperimentJson.toJson(back), "stored twice, the same text");
        String strict = message(() -> ExperimentJson.parse(json, "def.json"));
        assertTrue(strict.startsWith("def.json: field 'actions': expected an action's name"), strict);
    }

    @Test
    void theHowtosDefinitionParses() throws IOException {
        String doc = Files.readString(Path.of("docs", "reproduction-howto.md"));
        Matcher m = Pattern.compile("## An experiment of one's own\\n.*?```json\\n(.*?)```", Pattern.DOTALL)
                .matcher(doc);
        assertTrue(m.find(), "the how-to has a JSON definition");
        Experiment e = ExperimentJson.parse(m.group(1), "reproduction-howto.md");
        assertEquals("TOUCH01", e.name());
        assertEquals(List.of("sonar", "touch"), e.senses().stream().map(Sense::name).toList());
        assertEquals(ActionSet.NON_ATTENTIVE, e.actions());
        assertSame(Experiment.EXP01, e.baseline());
        assertEquals(StateMode.SONAR_NEAREST, new Configuration(e, e.modes().get(0)).mode());
    }

    /** The index of the nearest sonar: 8 states. */
    private static final io.github.conaim.learning.NamedEncoder NEAREST_INDEX = io.github.conaim.learning.NamedEncoder.of(
            "NEAREST_INDEX", false, shape -> new io.github.conaim.learning.StateEncoder() {
                @Override
                public java.util.Set<Input> inputs() {
                    return java.util.Set.of(Input.SONAR);
                }

                @Override
                public int stateCount() {
                    return shape.sonarCount();
                }

                @Override
                public int encode(Readings r) {
                    int best = 0;
                    for (int k = 1; k < r.sonar().length; k++) {
                        best = r.sonar()[k] < r.sonar()[best] ? k : best;
                    }
                    return best;
                }
            });

    @Test
    void anEncoderOfOnesOwnIsAModeOfAnExperimentOfOnesOwn() {
        Experiment e = Experiment.builder("NEAR01").modes(NEAREST_INDEX, StateMode.SONAR).build();
        Configuration c = new Configuration(e, e.modes().get(0));
        assertEquals("NEAR01-nearest-index", c.slug());
        assertFalse(c.thesis());
        assertSame(NEAREST_INDEX, Configuration.parseMode(e, "nearest-index"));
        assertSame(StateMode.SONAR_NEAREST, Configuration.parseMode(e, "sonar-nearest"));
        assertTrue(message(() -> Configuration.parseMode(e, "farthest")).endsWith("NEAR01's own: nearest-index"));
        assertEquals(8L * 4 * Double.BYTES, QTableBudget.bytes(ExperimentConfig.defaults(), c), "8 states × 4 actions");
        assertThrows(IllegalArgumentException.class, () -> new Configuration(Experiment.EXP01, NEAREST_INDEX),
                "EXP01 does not list it");

        Experiment stored = ExperimentJson.parseStored(ExperimentJson.toJson(e), "experiment.json");
        assertEquals(List.of("NEAREST_INDEX", "SONAR"), stored.modes().stream().map(m -> m.name()).toList());
        assertEquals(c, new Configuration(stored, stored.modes().get(0)), "the same configuration read back");
        assertTrue(message(() -> ExperimentJson.parse(ExperimentJson.toJson(e), "def.json"))
                .contains("an encoder of one's own needs Java"));

        assertTrue(message(() -> io.github.conaim.learning.NamedEncoder.of("SONAR", false, StateMode.SONAR))
                .contains("a built-in mode's"));
        assertThrows(IllegalArgumentException.class,
                () -> io.github.conaim.learning.NamedEncoder.of("nearest", false, StateMode.SONAR));
        assertTrue(message(() -> Experiment.builder("TWICE").modes(NEAREST_INDEX,
                io.github.conaim.learning.NamedEncoder.of("NEAREST_INDEX", false, StateMode.SONAR)).build())
                .contains("listed twice"));
    }
}

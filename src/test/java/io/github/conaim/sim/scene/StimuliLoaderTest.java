package io.github.conaim.sim.scene;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.api.Test;

/** The scene format's stimulus fields: parsed values and one clear error per mistake. */
class StimuliLoaderTest {

    private static final String HEAD = "{\"name\": \"s\", \"walls\": [], "
            + "\"robots\": [{\"name\": \"a\", \"controller\": \"attentive\", \"pose\": [0, 0, 0]}]";

    private static Scene parse(String extra) {
        return new SceneLoader().parse(HEAD + ", " + extra + "}", "s.json");
    }

    @Test
    void theThesisScenesHaveNoStimuli() {
        assertSame(Stimuli.NONE, new SceneLoader().loadStandard("static").stimuli());
    }

    @Test
    void stimuliAreReadWithTheirDefaults() {
        Scene s = parse("""
                "movers": [{"name": "ball", "radius": 0.05,
                            "path": {"type": "orbit", "centre": [1, 2], "radius": 0.5, "angularSpeed": -0.3}},
                           {"radius": 0.1, "path": {"type": "line", "from": [0, 1], "to": [2, 1], "speed": 0.4}}],
                "touches": [{"bearingsDeg": [22.5, -22.5], "schedule": {"startMs": 100, "durationMs": 500, "periodMs": 2000}}],
                "sounds": [{"name": "b", "position": [1, -1], "level": 2,
                            "schedule": {"startMs": 0, "durationMs": 300, "periodMs": 1000, "count": 3}}]
                """);
        Stimuli st = s.stimuli();
        assertEquals(new MovingObject.Orbit(1, 2, 0.5, 0.0, -0.3), st.movers().get(0).path());
        assertEquals(new MovingObject.Line(0, 1, 2, 1, 0.4), st.movers().get(1).path());
        TouchSource t = st.touches().get(0);
        assertEquals(0.02, t.radius());
        assertEquals(0.25, t.speed());
        assertEquals(0.05, t.startGap());
        assertTrue(t.random());
        assertEquals(List.of(22.5, -22.5), t.bearingsDeg());
        assertEquals(new Schedule(100, 500, 2000, 0), t.schedule());
        assertEquals(new SoundSource("b", 1, -1, 2, new Schedule(0, 300, 1000, 3)), st.sounds().get(0));
    }

    @Test
    void schedulesSayWhenTheyAreOn() {
        Schedule s = new Schedule(100, 300, 1000, 2);
        assertEquals(-1, s.occurrenceAt(99));
        assertEquals(0, s.occurrenceAt(100));
        assertEquals(0, s.occurrenceAt(399));
        assertEquals(-1, s.occurrenceAt(400));
        assertEquals(1, s.occurrenceAt(1100));
        assertEquals(-1, s.occurrenceAt(2100), "only 2 onsets");
        Schedule once = new Schedule(0, 50, 0, 0);
        assertTrue(once.isOn(49));
        assertEquals(-1, once.occurrenceAt(1000));
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', value = {
        "\"movers\": [{\"radius\": 0, \"path\": {\"type\": \"orbit\", \"centre\": [0, 0], \"radius\": 1, \"angularSpeed\": 1}}]"
                + "|s.json: $.movers[0].radius: non-positive size: must be > 0, got 0.0",
        "\"movers\": [{\"radius\": 0.1, \"path\": {\"type\": \"spiral\"}}]"
                + "|s.json: $.movers[0].path.type: unknown path type \"spiral\" (orbit or line)",
        "\"movers\": [{\"radius\": 0.1, \"path\": {\"type\": \"line\", \"from\": [1, 1], \"to\": [1, 1], \"speed\": 1}}]"
                + "|s.json: $.movers[0].path.to: a line path needs distinct ends, both are (1.0, 1.0)",
        "\"touches\": [{\"bearingsDeg\": [], \"schedule\": {\"startMs\": 0, \"durationMs\": 10}}]"
                + "|s.json: $.touches[0].bearingsDeg: needs at least one bearing",
        "\"touches\": [{\"bearingsDeg\": [0], \"order\": \"shuffle\", \"schedule\": {\"startMs\": 0, \"durationMs\": 10}}]"
                + "|s.json: $.touches[0].order: expected \"random\" or \"cycle\", got \"shuffle\"",
        "\"sounds\": [{\"position\": [0, 1], \"level\": -1, \"schedule\": {\"startMs\": 0, \"durationMs\": 10}}]"
                + "|s.json: $.sounds[0].level: must be > 0, got -1.0",
        "\"sounds\": [{\"position\": [0, 1], \"schedule\": {\"startMs\": 0, \"durationMs\": 500, \"periodMs\": 100}}]"
                + "|s.json: $.sounds[0].schedule.periodMs: must be 0 (once) or at least durationMs 500, got 100",
        "\"sounds\": [{\"position\": [0, 1], \"schedule\": {\"startMs\": 1.5, \"durationMs\": 500}}]"
                + "|s.json: $.sounds[0].schedule.startMs: expected an integer, got 1.5",
        "\"sounds\": [{\"position\": [0, 1], \"volume\": 1, \"schedule\": {\"startMs\": 0, \"durationMs\": 5}}]"
                + "|s.json: $.sounds[0].volume: unknown field \"volume\" (allowed: position, schedule, name, level)",
    })
    void mistakesNameTheFieldAndTheValue(String extra, String message) {
        SceneException e = assertThrows(SceneException.class, () -> parse(extra));
        assertEquals(message, e.getMessage());
    }
}

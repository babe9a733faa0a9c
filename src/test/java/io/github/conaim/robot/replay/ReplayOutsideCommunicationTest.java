package io.github.conaim.robot.replay;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.robot.Pose;
import java.io.BufferedReader;
import java.io.StringReader;
import java.util.Arrays;
import java.util.stream.Collectors;
import java.util.stream.DoubleStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class ReplayOutsideCommunicationTest {

    private static String array(int n, double v) {
        return DoubleStream.generate(() -> v).limit(n).mapToObj(Double::toString)
                .collect(Collectors.joining(",", "[", "]"));
    }

    static String line(long t, double sonar, double laser) {
        return "{\"t\":" + t + ",\"sonar\":" + array(8, sonar) + ",\"laser\":" + array(180, laser) + "}";
    }

    private static ReplayOutsideCommunication replay(String... lines) {
        return new ReplayOutsideCommunication(new BufferedReader(new StringReader(String.join("\n", lines))), "log.jsonl");
    }

    @Test
    void stepsThroughTheLinesAndServesCopiesOfTheReadings() {
        ReplayOutsideCommunication r = replay(line(0, 0.5, 4.0), line(100, 0.25, 8.0), line(100, 0.75, 2.0));
        assertNull(r.getSonar().getData());
        assertEquals(0, r.getTimeMs());
        assertTrue(r.step());
        assertEquals(0, r.getTimeMs());
        double[] s = r.getSonar().getData();
        assertEquals(8, s.length);
        assertEquals(0.5, s[7]);
        s[7] = 99; // the caller may keep and change what it got
        assertEquals(0.5, r.getSonar().getData()[7]);
        assertEquals(180, r.getLaser().getData().length);
        assertTrue(r.step());
        assertEquals(100, r.getTimeMs());
        assertEquals(8.0, r.getLaser().getData()[179]);
        assertTrue(r.step()); // equal times are allowed
        assertEquals(2, r.getLaser().getData()[0]);
        assertFalse(r.step());
        assertFalse(r.step());
        assertEquals(3, r.getLineNumber());
        assertNull(r.getGroundTruth().getData());
    }

    @Test
    void readsAnOptionalPoseAndIgnoresOtherFields() {
        String l = line(5, 1, 10).replace("}", ",\"pose\":[1.5,-2,0.25],\"note\":\"x\"}");
        ReplayOutsideCommunication r = replay(l);
        assertTrue(r.step());
        assertEquals(new Pose(1.5, -2, 0.25), r.getGroundTruth().getData());
    }

    @Test
    void wheelsRememberTheirSpeedAndDoNothingElse() {
        ReplayOutsideCommunication r = replay(line(0, 1, 10));
        r.getLeftWheel().setSpeed(2.5);
        r.getRightWheel().setSpeed(-1);
        assertEquals(2.5, r.getLeftWheel().getSpeed());
        assertEquals(-1, r.getRightWheel().getSpeed());
        assertEquals("leftWheel", r.getLeftWheel().getName());
        assertEquals(1.0, r.getSonarRange());
        assertEquals(10.0, r.getLaserRange());
    }

    private static String sonarWith(String value) {
        String[] v = new String[8];
        Arrays.fill(v, "1.0");
        v[3] = value;
        return "[" + String.join(",", v) + "]";
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', value = {
        "bad JSON         | {\"t\":200,                                     | not valid JSON",
        "not an object    | [1,2,3]                                         | expected a JSON object",
        "empty line       | ''                                              | empty line",
        "trailing tokens  | {\"t\":200} {\"t\":300}                         | not valid JSON",
        "missing t        | {\"sonar\":[],\"laser\":[]}                     | missing field \"t\"",
        "fractional t     | T:200.5                                         | field \"t\" must be an integer number of milliseconds, got 200.5",
        "t as string      | T:\"200\"                                       | field \"t\" must be an integer number of milliseconds, got \"200\"",
        "t backwards      | T:99                                            | field \"t\" is 99, going backwards from the previous line's 100",
        "missing sonar    | {\"t\":200,\"laser\":[]}                        | missing field \"sonar\"",
        "sonar not array  | S:3                                             | field \"sonar\" must be an array of 8 numbers, got 3",
        "NaN reading      | S4:NaN                                          | sonar[3] is NaN, expected a finite number",
        "Infinity         | S4:Infinity                                     | sonar[3] is Infinity, expected a finite number",
        "negative reading | S4:-0.25                                        | sonar[3] is -0.25, a range reading cannot be negative",
        "string reading   | S4:\"far\"                                      | sonar[3] is \"far\", not a number",
        "null reading     | S4:null                                         | sonar[3] is null, not a number",
        "short laser      | L:179                                           | field \"laser\" has 179 values, expected 180",
    })
    void aMalformedLineIsReportedWithItsNumberAndWhatIsWrong(String name, String spec, String expected) {
        String bad;
        if (spec.startsWith("T:")) {
            bad = line(0, 1, 10).replace("\"t\":0", "\"t\":" + spec.substring(2));
        } else if (spec.startsWith("S4:")) {
            bad = line(200, 1, 10).replace("\"sonar\":" + array(8, 1.0), "\"sonar\":" + sonarWith(spec.substring(3)));
        } else if (spec.startsWith("S:")) {
            bad = line(200, 1, 10).replace("\"sonar\":" + array(8, 1.0), "\"sonar\":" + spec.substring(2));
        } else if (spec.startsWith("L:")) {
            bad = line(200, 1, 10).replace(array(180, 10.0), array(Integer.parseInt(spec.substring(2)), 10.0));
        } else {
            bad = spec;
        }
        ReplayOutsideCommunication r = replay(line(0, 1, 10), line(100, 1, 10), bad, line(300, 1, 10));
        assertTrue(r.step());
        assertTrue(r.step());
        ReplayFormatException e = assertThrows(ReplayFormatException.class, r::step);
        assertEquals(3, e.getLineNumber());
        assertTrue(e.getMessage().startsWith("log.jsonl line 3: "), e.getMessage());
        assertTrue(e.getProblem().contains(expected), name + ": " + e.getProblem());
        // the previous line's readings stay in place
        assertEquals(100, r.getTimeMs());
        assertArrayEquals(new double[] {1, 1, 1, 1, 1, 1, 1, 1}, r.getSonar().getData());
    }

    @Test
    void negativeTimeIsRejected() {
        ReplayFormatException e = assertThrows(ReplayFormatException.class,
                () -> replay(line(0, 1, 10).replace("\"t\":0", "\"t\":-5")).step());
        assertEquals(1, e.getLineNumber());
        assertTrue(e.getProblem().contains("\"t\" is -5, must be ≥ 0"), e.getProblem());
    }

    @Test
    void blankLinesMayEndALogButNotSplitIt() {
        ReplayOutsideCommunication r = replay(line(0, 1, 10), line(100, 1, 10), "", "  ", "");
        assertTrue(r.step());
        assertTrue(r.step());
        assertFalse(r.step());
        ReplayFormatException e = assertThrows(ReplayFormatException.class, () -> {
            ReplayOutsideCommunication m = replay(line(0, 1, 10), "", line(100, 1, 10));
            m.step();
            m.step();
        });
        assertEquals(2, e.getLineNumber());
    }

    @Test
    void aLineLongerThanTheLimitIsRefusedWithoutReadingItWhole() {
        String huge = "a".repeat(ReplayOutsideCommunication.MAX_LINE_CHARS + 10);
        ReplayFormatException e = assertThrows(ReplayFormatException.class,
                () -> {
                    ReplayOutsideCommunication r = replay(line(0, 1, 10), huge);
                    r.step();
                    r.step();
                });
        assertEquals(2, e.getLineNumber());
        assertTrue(e.getProblem().startsWith("longer than " + ReplayOutsideCommunication.MAX_LINE_CHARS
                + " characters"), e.getProblem());
    }

    @Test
    void aDuplicateKeyAndDeepNestingAreMalformedLines() {
        ReplayFormatException e = assertThrows(ReplayFormatException.class,
                () -> replay(line(0, 1, 10).replace("{\"t\":0,", "{\"t\":0,\"t\":5,")).step());
        assertTrue(e.getProblem().contains("Duplicate field 't'"), e.getProblem());
        e = assertThrows(ReplayFormatException.class, () -> replay("[".repeat(5000) + "]".repeat(5000)).step());
        assertTrue(e.getProblem().startsWith("not valid JSON: nesting depth over"), e.getProblem());
    }
}

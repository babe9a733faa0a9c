package io.github.conaim.experiment.run;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class MetricsCsvTest {

    @TempDir
    Path dir;

    private static final List<String> NAMES = List.of("MOVE_FORWARD", "ROTATE_TOWARDS_WINNER", "DO_NOTHING");

    @Test
    void rowsSurviveBitForBit() {
        // values with no short decimal form: a resumed run is compared with a straight one bit for bit
        List<EpisodeMetrics> rows = List.of(
                new EpisodeMetrics("train", 0, 0.1 + 0.2, 3, true, 1.0 / 3, 2, 5, new int[] {1, 1, 1}),
                new EpisodeMetrics("train", 1, Math.PI * 1e7, 700, false, Math.nextUp(2.0), 40, 60, new int[] {600, 50, 50}));
        Path f = dir.resolve("train.csv");
        MetricsCsv.write(f, NAMES, rows);
        MetricsCsv.Table t = MetricsCsv.read(f);
        assertEquals(NAMES, t.actionNames());
        assertEquals(rows, t.rows());
    }

    @Test
    void theHeaderNamesEveryColumn() {
        assertEquals("phase,episode,reward,steps,collided,distance,areaCells,visitedStates,MOVE_FORWARD,"
                + "ROTATE_TOWARDS_WINNER,DO_NOTHING\n", MetricsCsv.format(NAMES, List.of()));
    }

    @Test
    void aBadCellIsNamedByFileLineAndColumn() throws IOException {
        Path f = dir.resolve("m.csv");
        Files.writeString(f, MetricsCsv.format(NAMES, List.of()) + "train,0,1.0,3,maybe,0.5,1,1,1,1,1\n");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> MetricsCsv.read(f));
        assertEquals(f + ": line 2, column 'collided': not true or false: maybe", e.getMessage());
        Files.writeString(f, MetricsCsv.format(NAMES, List.of()) + "train,0,1.0,3\n");
        e = assertThrows(IllegalArgumentException.class, () -> MetricsCsv.read(f));
        assertEquals(f + ": line 2: 4 columns, the header has 11", e.getMessage());
    }

    @Test
    void aNanRewardAndMisnumberedEpisodesAreNamedByLine() throws IOException {
        Path f = dir.resolve("m.csv");
        String head = MetricsCsv.format(NAMES, List.of());
        Files.writeString(f, head + "train,0,NaN,3,false,0.5,1,1,1,1,1\n");
        assertEquals(f + ": line 2, column 'reward': not a finite number: NaN", error(f));
        Files.writeString(f, head + "train,0,1.0,3,false,0.5,1,1,1,1,1\ntrain,0,1.0,3,false,0.5,1,1,1,1,1\n");
        assertEquals(f + ": line 3, column 'episode': episode 0 where 1 was expected (episodes are numbered 0, 1, ..."
                + " in order: a duplicate or out of order)", error(f));
        Files.writeString(f, head + "train,0,1.0,3,false,0.5,1,1,1,1,1\ntrain,2,1.0,3,false,0.5,1,1,1,1,1\n");
        assertEquals(f + ": line 3, column 'episode': episode 2 where 1 was expected (episodes are numbered 0, 1, ..."
                + " in order: one is missing)", error(f));
        Files.write(f, new byte[] {'p', 'h', (byte) 0xc3});
        assertEquals(f + ": not UTF-8 text at byte 2", error(f));
    }

    private static String error(Path f) {
        return assertThrows(IllegalArgumentException.class, () -> MetricsCsv.read(f)).getMessage();
    }
}

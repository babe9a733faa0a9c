package io.github.conaim.experiment;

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
}

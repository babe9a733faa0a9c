package io.github.conaim.experiment.run;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.github.conaim.experiment.ConfigField;
import io.github.conaim.experiment.ExperimentConfig;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The learner's factors beyond the thesis in a whole run: they change it, and a resumed run still ends exactly. */
class LearnerFactorsRunTest {

    @TempDir
    Path dir;

    private static ExperimentConfig all() {
        return ExperimentRunTest.small().toBuilder().set(ConfigField.REWARD_PROGRESS, 5.0).set(ConfigField.Q_INIT, 1.0)
                .set(ConfigField.EXPLORATION_BONUS, 0.5).set(ConfigField.DOUBLE_Q, true).build();
    }

    @Test
    void aResumedRunWithEveryFactorEndsExactlyAsAStraightOne() throws IOException {
        ExperimentConfig p = all();
        Path straight = dir.resolve("straight");
        Path resumed = dir.resolve("resumed");
        ExperimentRun.Output s = new ExperimentRun(ExperimentRunTest.EXP01, p, ExperimentRunTest.STATIC, 3, straight)
                .run();
        assertThrows(ExperimentRunTest.Interrupted.class, () -> new ExperimentRun(ExperimentRunTest.EXP01, p,
                ExperimentRunTest.STATIC, 3, resumed).withProgress(ExperimentRunTest.stopAt("train", 5)).run());
        ExperimentRun.Output r = new ExperimentRun(ExperimentRunTest.EXP01, p, ExperimentRunTest.STATIC, 3, resumed)
                .run();
        assertEquals(4, r.resumedFromEpisode());
        ExperimentRunTest.assertSameOutput(s, r);
        for (String f : List.of("qtable-000006.bin", "train-000006.csv", Checkpoint.MARKER)) {
            assertEquals(-1L, Files.mismatch(straight.resolve(f), resumed.resolve(f)), f);
        }
        ExperimentRun.Output plain = new ExperimentRun(ExperimentRunTest.EXP01, ExperimentRunTest.small(),
                ExperimentRunTest.STATIC, 3, null).run();
        assertNotEquals(plain.train(), s.train(), "the factors change the run");
    }
}

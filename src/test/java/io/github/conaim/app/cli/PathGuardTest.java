package io.github.conaim.app.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The input/output guard: each refusal, and what passes. */
class PathGuardTest {

    @TempDir
    Path dir;

    private String refused(Runnable r) {
        return assertThrows(InputException.class, r::run).getMessage();
    }

    @Test
    void anOutputOrItsTemporaryFileIsNeverAnInput() throws Exception {
        Path in = Files.writeString(dir.resolve("X.jsonl.partial"), "x");
        Path link = dir.resolve("link.jsonl");
        Files.createSymbolicLink(link, in);
        assertEquals("--output " + dir.resolve("X.jsonl") + ": its temporary file " + dir.resolve("X.jsonl.partial")
                + " is the FILE " + in + "; writing it would destroy the input; choose another output",
                refused(() -> new PathGuard().inputFile("FILE", in).outputFile("--output", dir.resolve("X.jsonl"))));
        // through a link, the real path
        refused(() -> new PathGuard().inputFile("FILE", link).outputFile("--output", in));
        refused(() -> new PathGuard().inputFile("FILE", in).outputFile("--output", link));
        new PathGuard().inputFile("FILE", in).outputFile("--output", dir.resolve("Y.jsonl"));
    }

    @Test
    void fileAndFolderKindsAndFilesOnTheWayAreChecked() throws Exception {
        Path file = Files.writeString(dir.resolve("afile"), "x");
        Path folder = Files.createDirectories(dir.resolve("afolder"));
        assertEquals("--report " + folder + ": is a folder, expected a file",
                refused(() -> new PathGuard().outputFile("--report", folder)));
        assertEquals("--out " + file + ": is a file, expected a folder",
                refused(() -> new PathGuard().outputFolder("--out", file)));
        assertEquals("--out " + file.resolve("sub/x") + ": " + file + " is a file, not a folder, so nothing can be"
                + " created under it", refused(() -> new PathGuard().outputFolder("--out", file.resolve("sub/x"))));
        new PathGuard().outputFolder("--out", folder.resolve("new/deeper"));
        new PathGuard().outputFile("--png", folder.resolve("new/x.png"));
    }

    @Test
    void anOutputInsideAFolderTheCommandReadsIsRefused() throws Exception {
        Path results = Files.createDirectories(dir.resolve("r/EXP02-salience/seed-1"));
        PathGuard g = new PathGuard().inputFolder("RESULTS_DIR", dir.resolve("r"),
                rel -> ReportCommand.insideRunFolder(PathGuard.real(dir.resolve("r")).resolve(rel)));
        refused(() -> g.outputFile("--report", results.resolve("summary.json")));
        g.outputFile("--report", dir.resolve("r/reproduction.md"));
    }
}

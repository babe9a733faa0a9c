package io.github.conaim.app.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.coppelia.FakeCoppeliaSim;
import io.github.conaim.experiment.results.RunIdentity;
import java.io.IOException;
import java.net.ServerSocket;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The command line drives the Pioneer in CoppeliaSim ({@code --body coppelia}) through the fake
 * CoppeliaSim: EXP01 end to end, a run interrupted by a lost connection and resumed, and the
 * failures, each in one line.
 */
class CoppeliaCliTest {

    @TempDir
    Path dir;

    private Path config() throws IOException {
        Path f = dir.resolve("tiny.json");
        Files.writeString(f, "{\"maxActions\": 20, \"testMaxActions\": 10, \"checkpointEvery\": 1}");
        return f;
    }

    private String[] run(FakeCoppeliaSim fake, Path out, String... more) throws IOException {
        String[] base = {"run", "EXP01", "--episodes", "2", "--test-runs", "1", "--out", out.toString(), "--no-progress",
            "--config", config().toString(), "--body", "coppelia", "--coppelia", fake.endpoint(), "--coppelia-timeout", "1"};
        String[] all = new String[base.length + more.length];
        System.arraycopy(base, 0, all, 0, base.length);
        System.arraycopy(more, 0, all, base.length, more.length);
        return all;
    }

    @Test
    void exp01RunsInCoppeliaSimAndResumesAfterALostConnectionWithTheSameResults() throws IOException {
        Path straight = dir.resolve("straight");
        Path resumed = dir.resolve("resumed");
        try (FakeCoppeliaSim fake = new FakeCoppeliaSim()) {
            CliRun r = CliRun.of(run(fake, straight));
            assertEquals(0, r.exit(), r.err());
            assertTrue(r.out().startsWith("EXP01-sonar-nearest seed 1: "), r.out());
            assertTrue(fake.steps() > 10, "the mind drove the robot: " + fake.steps() + " steps");
        }
        Path run = straight.resolve("EXP01-sonar-nearest").resolve("seed-1");
        RunIdentity id = RunIdentity.read(run).orElseThrow();
        assertEquals("static@coppelia", id.scene(), "the run records its body");

        // the same job in our own world is not taken for it
        CliRun world = CliRun.of("run", "EXP01", "--episodes", "2", "--test-runs", "1", "--out", straight.toString(),
                "--no-progress", "--config", config().toString());
        assertEquals(2, world.exit(), world.err());
        assertTrue(world.err().contains("made on another scene"), world.err());

        try (FakeCoppeliaSim fake = new FakeCoppeliaSim()) {
            fake.dieAtStep = 25; // in the second episode: the first takes at most 21 steps
            CliRun r = CliRun.of(run(fake, resumed));
            assertEquals(1, r.exit(), r.err());
            assertEquals("conaim: error: CoppeliaSim at " + fake.endpoint() + " did not answer sim.step within 1 s; the"
                    + " connection is lost (is CoppeliaSim still running?); the run's last checkpoint is kept: run the"
                    + " same command with --resume to continue from it", r.err().strip());
        }
        Path halfway = resumed.resolve("EXP01-sonar-nearest").resolve("seed-1");
        assertFalse(Files.exists(halfway.resolve("summary.json")));
        String checkpoint = Files.readString(halfway.resolve("checkpoint").resolve("checkpoint.json"));
        assertTrue(checkpoint.contains("\"nextEpisode\" : 1,"), "it failed in the second episode: " + checkpoint);
        try (FakeCoppeliaSim fake = new FakeCoppeliaSim()) {
            CliRun r = CliRun.of(run(fake, resumed, "--resume"));
            assertEquals(0, r.exit(), r.err());
        }
        for (String f : new String[] {"train.csv", "test.csv", "test-trajectory-0.csv"}) {
            assertEquals(Files.readString(run.resolve(f)), Files.readString(halfway.resolve(f)), f);
        }
    }

    @Test
    void withNothingListeningTheRunFailsInOneLine() throws IOException {
        int port;
        try (ServerSocket s = new ServerSocket(0)) {
            port = s.getLocalPort();
        }
        String endpoint = "tcp://127.0.0.1:" + port;
        CliRun r = CliRun.of("run", "EXP01", "--episodes", "1", "--out", dir.resolve("out").toString(), "--no-progress",
                "--body", "coppelia", "--coppelia", endpoint, "--coppelia-timeout", "0.3");
        assertEquals(1, r.exit(), r.err());
        assertEquals("conaim: error: no CoppeliaSim at " + endpoint + " (start CoppeliaSim 4.6+ with its ZMQ remote API"
                + " listening there; its default is tcp://localhost:23000)", r.err().strip());
    }

    @Test
    void aUserSceneWithoutTheRobotSaysSo() throws IOException {
        try (FakeCoppeliaSim fake = new FakeCoppeliaSim()) {
            CliRun r = CliRun.of("coppelia", "check", "--coppelia", fake.endpoint(), "--coppelia-scene", "/me/thesis.ttt",
                    "--coppelia-robot", "/Nope", "--coppelia-timeout", "1");
            assertEquals(1, r.exit(), r.err());
            assertEquals("conaim: error: the CoppeliaSim scene has no robot /Nope (sim.getObject: object does not exist"
                    + " (in function 'sim.getObject')); name the Pioneer model's path with --coppelia-robot",
                    r.err().strip());
        }
    }

    @Test
    void checkPrintsTheVersionAndOneReadingOfEverySense() {
        try (FakeCoppeliaSim fake = new FakeCoppeliaSim()) {
            CliRun r = CliRun.of("coppelia", "check", "--coppelia", fake.endpoint(), "--pose", "0,0,0");
            assertEquals(0, r.exit(), r.err());
            String[] lines = r.out().split("\n");
            assertEquals("CoppeliaSim 4.6.0 at " + fake.endpoint() + " (ZMQ remote API, protocol 2)", lines[0]);
            assertEquals("scene: static built from remote calls; robot /PioneerP3DX", lines[1]);
            assertEquals("ultrasonic sensors found: 16 (the 8 front ones are read)", lines[2]);
            assertEquals("sonar (8, m): 1.000 1.000 1.000 1.000 1.000 1.000 1.000 1.000", lines[4]);
            assertTrue(lines[5].startsWith("laser (180 rays, m): nearest "), lines[5]);
            assertEquals("collision: false", lines[7]);
            assertEquals("one cycle: 2 remote round trips", lines[8], "the wheels were already still: a step and a reading");
        }
    }

    @Test
    void senseReadsThePoseInCoppeliaSimAsInOurWorld() {
        try (FakeCoppeliaSim fake = new FakeCoppeliaSim()) {
            CliRun there = CliRun.of("sense", "static", "--pose", "0,0,0", "--body", "coppelia", "--coppelia", fake.endpoint());
            assertEquals(0, there.exit(), there.err());
            assertTrue(there.out().startsWith("{\"sonar\":[1.0,1.0,1.0,1.0,1.0,1.0,1.0,1.0],\"laser\":["), there.out());
            assertTrue(there.out().strip().endsWith("\"pose\":[0.0,0.0,0.0],\"collision\":false}"), there.out());
        }
        CliRun bad = CliRun.of("sense", "static", "--pose", "0,0,0", "--coppelia", "tcp://localhost:23000");
        assertEquals(2, bad.exit());
        assertEquals("conaim: --coppelia: only with --body coppelia", bad.err().strip());
    }

    @Test
    void demoTrainsInOurWorldAndDrivesInCoppeliaSim() {
        try (FakeCoppeliaSim fake = new FakeCoppeliaSim()) {
            CliRun r = CliRun.of("demo", "EXP01", "--episodes", "2", "--frames", "30", "--speed", "1000", "--no-progress",
                    "--body", "coppelia", "--coppelia", fake.endpoint());
            assertEquals(0, r.exit(), r.err());
            assertTrue(r.out().strip().endsWith("(in CoppeliaSim)"), r.out());
            assertTrue(r.out().contains("demo: trained EXP01-sonar-nearest seed 1 for 2 episodes"), r.out());
            assertTrue(fake.steps() > 0 && fake.steps() <= 30, fake.steps() + " steps for 30 cycles");
        }
        CliRun png = CliRun.of("demo", "EXP01", "--frames", "3", "--png", dir.resolve("x.png").toString(), "--body",
                "coppelia");
        assertEquals(2, png.exit());
        assertEquals("conaim: --png: not with --body coppelia (CoppeliaSim's own window shows the robot)",
                png.err().strip());
    }
}

package io.github.conaim.experiment.results;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ResultsLockTest {

    @TempDir
    Path dir;

    @Test
    void aSecondRunIntoALiveRunsFolderIsRefused() throws Exception {
        Path lock = dir.resolve(ResultsLock.NAME);
        try (ResultsLock held = ResultsLock.acquire(dir)) {
            String text = Files.readString(lock);
            assertTrue(text.startsWith(ProcessHandle.current().pid() + " " + ResultsLock.host() + " "), text);
            String m = assertThrows(IllegalArgumentException.class, () -> ResultsLock.acquire(dir)).getMessage();
            assertTrue(m.startsWith(dir + ": another run (pid " + ProcessHandle.current().pid() + " on "), m);
        }
        assertFalse(Files.exists(lock), "released");
        ResultsLock.acquire(dir).close();
    }

    @Test
    void aStaleLockIsTakenOverAndAnotherHostsIsNot() throws Exception {
        Path lock = dir.resolve(ResultsLock.NAME);
        long dead = ProcessHandle.current().pid() + 1_000_000; // above any pid of this machine's range
        while (ProcessHandle.of(dead).isPresent()) {
            dead++;
        }
        Files.writeString(lock, dead + " " + ResultsLock.host() + " 2020-01-01T00:00:00Z\n");
        try (ResultsLock l = ResultsLock.acquire(dir)) {
            assertTrue(Files.readString(lock).startsWith(ProcessHandle.current().pid() + " "));
        }
        Files.writeString(lock, "1 elsewhere.example 2020-01-01T00:00:00Z\n");
        assertEquals(dir + ": locked by a run on host elsewhere.example (pid 1 since 2020-01-01T00:00:00Z); wait for it"
                + " to finish or use another --out; if that run is dead, remove " + lock,
                assertThrows(IllegalArgumentException.class, () -> ResultsLock.acquire(dir)).getMessage());
    }

    @Test
    void aLivePidThatStartedAtAnotherTimeIsAReusedPidAndItsLockStale() throws Exception {
        Path lock = dir.resolve(ResultsLock.NAME);
        long me = ProcessHandle.current().pid();
        // this process's pid, but a process start time that is not this process's
        Files.writeString(lock, me + " " + ResultsLock.host() + " 2020-01-01T00:00:00Z 2020-01-01T00:00:00Z\n");
        try (ResultsLock l = ResultsLock.acquire(dir)) {
            assertTrue(Files.readString(lock).startsWith(me + " "));
        }
        // a lock of an older build, without the start time, taken before this process started
        Files.writeString(lock, me + " " + ResultsLock.host() + " 2020-01-01T00:00:00Z\n");
        assertEquals(null, ResultsLock.liveHolder(dir));
        try (ResultsLock l = ResultsLock.acquire(dir)) {
            String text = Files.readString(lock).strip();
            assertEquals(4, text.split(" ").length, "the holder's start time is recorded: " + text);
            assertEquals(ProcessHandle.current().info().startInstant().orElseThrow().toString(), text.split(" ")[3]);
            String m = ResultsLock.liveHolder(dir);
            assertTrue(m.startsWith(dir + ": another run (pid " + me + " on " + ResultsLock.host()), m);
            assertTrue(m.endsWith("is writing into this folder; wait for it to finish (or stop it: kill " + me
                    + "), or use another --out"), m);
        }
    }
}

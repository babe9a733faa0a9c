package io.github.conaim.experiment.results;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.InetAddress;
import java.nio.charset.StandardCharsets;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.time.Instant;
import java.util.Optional;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * A lock on one result folder, so that two runs never write into it at once: the file
 * {@value #NAME} holds {@code pid host lock-time process-start-time}, created atomically
 * (create-new). A second run into a folder whose lock is held by a live process is refused, with
 * the holder and what to do; a lock left by a process that is no longer alive on this host (a
 * killed run) is taken over, and a log line says so. A process id is reused once its process is
 * gone, so a live process counts as the holder only when it started when the lock says (or, for a
 * lock without that field, before the lock was taken). A lock of another host cannot be checked
 * and is refused, with how to remove it.
 */
public final class ResultsLock implements AutoCloseable {

    /** The lock file's name inside the locked folder. */
    public static final String NAME = "run.lock";

    private static final Logger LOG = LoggerFactory.getLogger(ResultsLock.class);
    private static final int ATTEMPTS = 5;
    /** How far two readings of one process's start time may differ (clock ticks, rounding). */
    private static final long START_SLACK_MS = 2000;
    private static volatile String host;

    private final Path file;
    private final String content;

    private ResultsLock(Path file, String content) {
        this.file = file;
        this.content = content;
    }

    /** @return this machine's name, as locks record it */
    static String host() {
        String h = host;
        if (h == null) {
            try {
                h = InetAddress.getLocalHost().getHostName();
            } catch (IOException e) {
                h = Optional.ofNullable(System.getenv("HOSTNAME")).orElse("localhost");
            }
            host = h;
        }
        return h;
    }

    /**
     * Locks {@code dir}, creating it.
     *
     * @throws IllegalArgumentException when a live run (or one on another host) holds it
     * @throws UncheckedIOException     when the lock file cannot be written
     */
    public static ResultsLock acquire(Path dir) {
        Path file = dir.resolve(NAME);
        String mine = ProcessHandle.current().pid() + " " + host() + " " + Instant.now()
                + ProcessHandle.current().info().startInstant().map(s -> " " + s).orElse("") + "\n";
        try {
            Files.createDirectories(dir);
            for (int attempt = 0; attempt < ATTEMPTS; attempt++) {
                try {
                    create(file, mine);
                    return new ResultsLock(file, mine);
                } catch (FileAlreadyExistsException e) {
                    String held;
                    try {
                        held = Files.readString(file, StandardCharsets.UTF_8);
                    } catch (NoSuchFileException gone) {
                        continue; // released meanwhile
                    }
                    String live = holder(file, held);
                    if (live != null) {
                        throw new IllegalArgumentException(live);
                    }
                    LOG.warn("{}: taking over the lock of a run that is no longer alive ({})", file, held.strip());
                    // only the lock read as stale is removed: a lock renewed meanwhile stays
                    if (held.equals(readOrNull(file))) {
                        Files.deleteIfExists(file);
                    }
                }
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot lock " + dir + ": " + e.getMessage(), e);
        }
        throw new IllegalArgumentException(file + ": cannot take the lock (it keeps changing: other runs are starting"
                + " into this folder); wait for them, or use another --out");
    }

    /**
     * Creates the lock file with its whole content at once: written to a temporary file, then
     * hard-linked to the lock's name, which fails when the name exists (create-new where links
     * are not supported), so a reader never sees an empty lock.
     */
    private static void create(Path file, String content) throws IOException {
        Path tmp = Files.createTempFile(file.getParent(), "." + NAME, ".tmp");
        try {
            Files.writeString(tmp, content, StandardCharsets.UTF_8);
            try {
                Files.createLink(file, tmp);
            } catch (UnsupportedOperationException e) {
                Files.writeString(file, content, StandardCharsets.UTF_8, StandardOpenOption.CREATE_NEW,
                        StandardOpenOption.WRITE);
            }
        } finally {
            Files.deleteIfExists(tmp);
        }
    }

    private static String readOrNull(Path file) throws IOException {
        try {
            return Files.readString(file, StandardCharsets.UTF_8);
        } catch (NoSuchFileException e) {
            return null;
        }
    }

    /**
     * Tells whether a live run holds {@code dir}, without taking its lock.
     *
     * @return the one-line description of the holder and what to do (as a refusal says it), or
     *         null when the folder is not locked, or locked by a run that is gone
     */
    public static String liveHolder(Path dir) {
        Path file = dir.resolve(NAME);
        String held;
        try {
            held = readOrNull(file);
        } catch (IOException e) {
            return null;
        }
        if (held == null) {
            return null;
        }
        try {
            return holder(file, held);
        } catch (IllegalArgumentException e) {
            return e.getMessage();
        }
    }

    /**
     * @return null when the lock's process is gone (on this host); otherwise the refusal naming the live holder
     * @throws IllegalArgumentException when the lock is another host's
     */
    private static String holder(Path file, String held) {
        String[] f = held.strip().split("\\s+");
        long pid;
        try {
            pid = Long.parseLong(f[0]);
        } catch (NumberFormatException | ArrayIndexOutOfBoundsException e) {
            return null; // not a lock this program wrote (empty or truncated): nobody holds it
        }
        String theirHost = f.length > 1 ? f[1] : "";
        String since = f.length > 2 ? " since " + f[2] : "";
        if (!theirHost.equals(host())) {
            throw new IllegalArgumentException(file.getParent() + ": locked by a run on host " + theirHost + " (pid " + pid
                    + since + "); wait for it to finish or use another --out; if that run is dead, remove " + file);
        }
        Optional<ProcessHandle> process = ProcessHandle.of(pid).filter(ProcessHandle::isAlive);
        if (process.isEmpty()) {
            return null;
        }
        Optional<Instant> started = process.get().info().startInstant();
        Instant locked = f.length > 2 ? instant(f[2]) : null;
        Instant recorded = f.length > 3 ? instant(f[3]) : null;
        if (started.isPresent() && recorded != null
                && Math.abs(started.get().toEpochMilli() - recorded.toEpochMilli()) > START_SLACK_MS) {
            return null; // the pid is another process's now
        }
        if (started.isPresent() && recorded == null && locked != null
                && started.get().toEpochMilli() > locked.toEpochMilli() + START_SLACK_MS) {
            return null; // that process started after the lock was taken: not its lock
        }
        String command = process.get().info().command().map(c -> ", " + Path.of(c).getFileName()).orElse("");
        return file.getParent() + ": another run (pid " + pid + " on " + theirHost + command
                + started.map(s -> ", started " + s).orElse("") + ", holding the lock" + since
                + ") is writing into this folder; wait for it to finish (or stop it: kill " + pid
                + "), or use another --out";
    }

    private static Instant instant(String text) {
        try {
            return Instant.parse(text);
        } catch (java.time.format.DateTimeParseException e) {
            return null;
        }
    }

    /** Releases the lock (when it is still this one's). */
    @Override
    public void close() {
        try {
            if (content.equals(readOrNull(file))) {
                Files.deleteIfExists(file);
            }
        } catch (IOException e) {
            LOG.warn("{}: cannot remove the lock: {}", file, e.getMessage());
        }
    }
}

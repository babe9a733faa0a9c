package io.github.conaim.experiment;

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
 * {@value #NAME} holds {@code pid host start-time}, created atomically (create-new). A second run
 * into a folder whose lock is held by a live process is refused; a lock left by a process that is
 * no longer alive on this host (a killed run) is taken over, and a log line says so. A lock of
 * another host cannot be checked and is refused, with how to remove it.
 */
public final class ResultsLock implements AutoCloseable {

    /** The lock file's name inside the locked folder. */
    public static final String NAME = "run.lock";

    private static final Logger LOG = LoggerFactory.getLogger(ResultsLock.class);
    private static final int ATTEMPTS = 5;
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
        String mine = ProcessHandle.current().pid() + " " + host() + " " + Instant.now() + "\n";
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
                    if (!stale(file, held)) {
                        continue;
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
        throw new IllegalArgumentException(file + ": cannot take the lock (it keeps changing); is another run starting?");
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
     * @return true when the lock's process is gone (on this host)
     * @throws IllegalArgumentException when it is alive, or on another host
     */
    private static boolean stale(Path file, String held) {
        String[] f = held.strip().split("\\s+");
        long pid;
        try {
            pid = Long.parseLong(f[0]);
        } catch (NumberFormatException | ArrayIndexOutOfBoundsException e) {
            return true; // not a lock this program wrote (empty or truncated): nobody holds it
        }
        String theirHost = f.length > 1 ? f[1] : "";
        String since = f.length > 2 ? " since " + f[2] : "";
        if (!theirHost.equals(host())) {
            throw new IllegalArgumentException(file.getParent() + ": locked by a run on host " + theirHost + " (pid " + pid
                    + since + "); if that run is dead, remove " + file);
        }
        boolean alive = ProcessHandle.of(pid).map(ProcessHandle::isAlive).orElse(false);
        if (alive) {
            throw new IllegalArgumentException(file.getParent() + ": another run (pid " + pid + " on " + theirHost + since
                    + ") is writing into this folder; wait for it to finish, or use another --out");
        }
        return true;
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

package io.github.conaim.experiment.run;

import io.github.conaim.core.io.AtomicFiles;
import java.io.IOException;
import io.github.conaim.core.io.TextFiles;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * Per-episode metrics as CSV: one header line, one line per episode. Doubles are written with
 * {@link Double#toString(double)}, which reads back bit for bit, so a resumed run can be compared
 * with a straight one byte for byte.
 */
public final class MetricsCsv {

    private static final String[] FIXED = {"phase", "episode", "reward", "steps", "collided", "distance",
        "areaCells", "visitedStates"};

    private MetricsCsv() {
    }

    /** @return the CSV text of {@code rows}, with one count column per action name */
    public static String format(List<String> actionNames, List<EpisodeMetrics> rows) {
        StringBuilder sb = new StringBuilder();
        sb.append(String.join(",", FIXED));
        for (String a : actionNames) {
            sb.append(',').append(a);
        }
        sb.append('\n');
        for (EpisodeMetrics m : rows) {
            sb.append(m.phase()).append(',').append(m.episode()).append(',').append(m.totalReward()).append(',')
                    .append(m.steps()).append(',').append(m.collided()).append(',').append(m.distance()).append(',')
                    .append(m.areaCells()).append(',').append(m.visitedStates());
            for (int c : m.actionCounts()) {
                sb.append(',').append(c);
            }
            sb.append('\n');
        }
        return sb.toString();
    }

    /** Writes the CSV atomically. */
    public static void write(Path file, List<String> actionNames, List<EpisodeMetrics> rows) {
        AtomicFiles.writeString(file, format(actionNames, rows));
    }

    /**
     * @return the lines of a UTF-8 text file, as {@link Files#readAllLines} gives them
     * @throws TextFiles.NotTextException at the first byte that is not UTF-8 text
     */
    public static List<String> readLines(Path file) throws IOException {
        if (Files.isDirectory(file)) {
            throw new IOException("is a directory, expected a file");
        }
        return io.github.conaim.core.io.InputFiles.read(file, io.github.conaim.core.io.InputFiles.Kind.RESULTS).lines()
                .toList();
    }

    /** The content of a metrics file. */
    public record Table(List<String> actionNames, List<EpisodeMetrics> rows) {
    }

    /**
     * Reads a metrics CSV.
     *
     * @throws IllegalArgumentException naming the file, line and column of what is wrong
     */
    public static Table read(Path file) {
        List<String> lines;
        try {
            lines = readLines(file);
        } catch (TextFiles.NotTextException | io.github.conaim.core.io.InputFiles.RefusedException e) {
            throw new IllegalArgumentException(file + ": " + e.getMessage());
        } catch (NoSuchFileException e) {
            throw new IllegalArgumentException(file + ": no such file");
        } catch (IOException e) {
            throw new IllegalArgumentException(file + ": cannot read: " + e.getMessage());
        }
        if (lines.isEmpty()) {
            throw new IllegalArgumentException(file + ": empty metrics file");
        }
        String[] header = lines.get(0).split(",", -1);
        if (header.length < FIXED.length) {
            throw new IllegalArgumentException(file + ": line 1: expected the columns " + String.join(",", FIXED));
        }
        for (int i = 0; i < FIXED.length; i++) {
            if (!header[i].equals(FIXED[i])) {
                throw new IllegalArgumentException(file + ": line 1: column " + (i + 1) + " is '" + header[i]
                        + "', expected '" + FIXED[i] + "'");
            }
        }
        List<String> actions = List.of(header).subList(FIXED.length, header.length);
        List<EpisodeMetrics> rows = new ArrayList<>();
        for (int ln = 1; ln < lines.size(); ln++) {
            String line = lines.get(ln);
            if (line.isBlank()) {
                continue;
            }
            String[] f = line.split(",", -1);
            if (f.length != header.length) {
                throw new IllegalArgumentException(file + ": line " + (ln + 1) + ": " + f.length
                        + " columns, the header has " + header.length);
            }
            int col = 0;
            try {
                String phase = f[col++];
                int episode = Integer.parseInt(f[col++]);
                double reward = Double.parseDouble(f[col++]);
                int steps = Integer.parseInt(f[col++]);
                String collided = f[col++];
                if (!collided.equals("true") && !collided.equals("false")) {
                    throw new NumberFormatException("not true or false: " + collided);
                }
                double distance = Double.parseDouble(f[col++]);
                int area = Integer.parseInt(f[col++]);
                int states = Integer.parseInt(f[col++]);
                int[] counts = new int[actions.size()];
                for (int a = 0; a < counts.length; a++) {
                    counts[a] = Integer.parseInt(f[col++]);
                }
                if (!Double.isFinite(reward)) {
                    col = 3;
                    throw new NumberFormatException("not a finite number: " + f[2]);
                }
                if (!Double.isFinite(distance) || distance < 0) {
                    col = 6;
                    throw new NumberFormatException("not a finite non-negative number: " + f[5]);
                }
                if (episode != rows.size()) {
                    col = 2;
                    throw new NumberFormatException("episode " + episode + " where " + rows.size() + " was expected"
                            + " (episodes are numbered 0, 1, ... in order: " + (episode < rows.size()
                            ? "a duplicate or out of order" : "one is missing") + ")");
                }
                rows.add(new EpisodeMetrics(phase, episode, reward, steps, Boolean.parseBoolean(collided), distance,
                        area, states, counts));
            } catch (IllegalArgumentException e) { // NumberFormatException, or a value EpisodeMetrics refuses
                throw new IllegalArgumentException(file + ": line " + (ln + 1) + ", column '" + header[col - 1]
                        + "': " + e.getMessage());
            }
        }
        return new Table(List.copyOf(actions), rows);
    }
}

package io.github.conaim.robot.replay;

import io.github.conaim.core.io.JsonMessages;
import io.github.conaim.core.io.TextFiles;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.StreamReadFeature;
import com.fasterxml.jackson.core.json.JsonReadFeature;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.json.JsonMapper;
import io.github.conaim.robot.Motor;
import io.github.conaim.robot.OutsideCommunication;
import io.github.conaim.robot.Pose;
import io.github.conaim.robot.Sensor;
import io.github.conaim.robot.Sensors;
import io.github.conaim.robot.Steppable;
import java.io.BufferedReader;
import java.io.Closeable;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Objects;

/**
 * A body that replays a recorded sensor log (SPEC §3: "a recorded-log replay ... behind the same
 * interface"), so the attentional pathway can run without a simulator.
 *
 * <h2>Format</h2>
 * JSON Lines: one object per line,
 * {@code {"t": <ms>, "sonar": [8 numbers, m], "laser": [180 numbers, m]}}, optionally with
 * {@code "pose": [x, y, yaw]} (the ground truth; without it {@link #getGroundTruth()} reads null).
 * Other fields are ignored. {@code t} is a non-negative integer that never decreases from one line
 * to the next (equal times are allowed); every reading is a finite number ≥ 0 (readings beyond the
 * sensor's range are accepted: the feature maps saturate them). {@code NaN} and {@code Infinity}
 * tokens are read so that they can be reported as such.
 *
 * <h2>Stepping</h2>
 * Each {@link #step()} reads and validates the next line; the sensors then return its readings and
 * {@link #getTimeMs()} its {@code t}. A bad line throws a {@link ReplayFormatException} naming
 * the line and leaves the previous line's readings in place. The lines are read one at a time,
 * so logs of any length replay in constant memory.
 *
 * <p>The wheels are motors that do nothing but remember the last speed they were given.
 * Not thread-safe: step it from the thread that steps the mind.
 */
public final class ReplayOutsideCommunication implements OutsideCommunication, Steppable, Closeable {

    /** SPEC §3: front sonars per line. */
    public static final int SONAR_COUNT = 8;
    /** SPEC §3: laser rays per line. */
    public static final int LASER_COUNT = 180;

    private static final ObjectMapper JSON = JsonMapper.builder()
            .enable(JsonReadFeature.ALLOW_NON_NUMERIC_NUMBERS)
            .enable(StreamReadFeature.STRICT_DUPLICATE_DETECTION)
            .enable(DeserializationFeature.FAIL_ON_TRAILING_TOKENS)
            .enable(StreamReadFeature.USE_FAST_DOUBLE_PARSER) // same values, parsed faster
            .build();

    private final BufferedReader reader;
    private final String source;
    private final int sonarCount;
    private final int laserCount;
    private long lineNumber;
    private Path file;
    private ReplayRecord current;
    private boolean ended;

    private final Sensor<double[]> sonar = Sensors.of("sonar", () -> current == null ? null : current.sonar().clone());
    private final Sensor<double[]> laser = Sensors.of("laser", () -> current == null ? null : current.laser().clone());
    private final Sensor<Pose> groundTruth = Sensors.of("groundTruth", () -> current == null ? null : current.pose());
    private final RecordingMotor leftWheel = new RecordingMotor("leftWheel");
    private final RecordingMotor rightWheel = new RecordingMotor("rightWheel");

    /**
     * @param reader the log, one JSON object per line; closed by {@link #close()}
     * @param source the log's name for error messages, e.g. its path
     */
    public ReplayOutsideCommunication(BufferedReader reader, String source) {
        this(reader, source, SONAR_COUNT, LASER_COUNT);
    }

    /**
     * @param reader     the log
     * @param source     the log's name for error messages
     * @param sonarCount sonar readings expected per line
     * @param laserCount laser readings expected per line
     */
    public ReplayOutsideCommunication(BufferedReader reader, String source, int sonarCount, int laserCount) {
        this.reader = Objects.requireNonNull(reader, "reader");
        this.source = Objects.requireNonNull(source, "source");
        if (sonarCount <= 0 || laserCount <= 0) {
            throw new IllegalArgumentException("sonarCount and laserCount must be positive");
        }
        this.sonarCount = sonarCount;
        this.laserCount = laserCount;
    }

    /**
     * Opens a UTF-8 log file.
     *
     * @param log the file
     * @return the replaying body
     * @throws IOException if the file cannot be opened
     */
    public static ReplayOutsideCommunication open(Path log) throws IOException {
        try {
            io.github.conaim.core.io.InputFiles.check(log, io.github.conaim.core.io.InputFiles.Kind.LOG);
        } catch (io.github.conaim.core.io.InputFiles.RefusedException e) {
            throw new IllegalArgumentException(log + ": " + e.getMessage(), e);
        }
        ReplayOutsideCommunication r = new ReplayOutsideCommunication(Files.newBufferedReader(log, StandardCharsets.UTF_8),
                log.toString());
        r.file = log;
        return r;
    }

    /**
     * Reads the next line.
     *
     * @return false at the end of the log
     * @throws ReplayFormatException if the line is malformed
     * @throws UncheckedIOException  if the log cannot be read
     */
    @Override
    public boolean step() {
        if (ended) {
            return false;
        }
        String line = readLine();
        if (line == null) {
            ended = true;
            return false;
        }
        lineNumber++;
        if (line.isBlank()) {
            // blank lines may end a log; anywhere else they are an error
            long blank = lineNumber;
            String next;
            while ((next = readLine()) != null) {
                lineNumber++;
                if (!next.isBlank()) {
                    throw bad(blank, "empty line, expected a JSON object (only the end of a log may be blank)");
                }
            }
            ended = true;
            return false;
        }
        long previous = current == null ? 0L : current.timeMs();
        current = parse(line, lineNumber, previous);
        return true;
    }

    /** The longest line a sensor log may have, in characters: one cycle's readings take a few thousand. */
    public static final int MAX_LINE_CHARS = 1 << 20;

    private final char[] buffer = new char[8192];
    private int position;
    private int limit;

    /** @return the next line without its terminator, or null at the end; a line may not exceed {@link #MAX_LINE_CHARS} */
    private String boundedLine() throws IOException {
        StringBuilder line = null;
        while (true) {
            if (position >= limit) {
                limit = reader.read(buffer, 0, buffer.length);
                position = 0;
                if (limit <= 0) {
                    limit = 0;
                    return line == null ? null : line.toString();
                }
            }
            if (line == null) {
                line = new StringBuilder();
            }
            int start = position;
            while (position < limit && buffer[position] != '\n') {
                position++;
            }
            line.append(buffer, start, position - start);
            if (line.length() > MAX_LINE_CHARS + 1) {
                throw bad(lineNumber + 1, "longer than " + MAX_LINE_CHARS + " characters (a line holds one cycle's"
                        + " readings): not a sensor log, or lines without their ends");
            }
            if (position < limit) {
                position++; // the '\n'
                int n = line.length();
                if (n > 0 && line.charAt(n - 1) == '\r') {
                    line.setLength(n - 1);
                }
                return line.toString();
            }
        }
    }

    private String readLine() {
        try {
            return boundedLine();
        } catch (java.nio.charset.CharacterCodingException e) {
            String at = "";
            if (file != null) {
                try {
                    long offset = TextFiles.firstNonText(file);
                    at = offset >= 0 ? " at byte " + offset : "";
                } catch (IOException ignored) {
                    // the line number alone
                }
            }
            throw bad(lineNumber + 1, "not UTF-8 text" + at);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + source + " after line " + lineNumber + ": " + e.getMessage(), e);
        }
    }

    /**
     * Parses and validates one line.
     *
     * @param line       the line's text
     * @param number     its 1-based number, for messages
     * @param previousMs the previous line's t (0 for the first line): t may not be smaller
     * @return the record
     * @throws ReplayFormatException if the line is malformed
     */
    public ReplayRecord parse(String line, long number, long previousMs) {
        JsonNode root;
        try {
            root = JSON.readTree(line);
        } catch (JsonProcessingException e) {
            String where = e.getLocation() == null ? "" : " (column " + e.getLocation().getColumnNr() + ")";
            throw bad(number, "not valid JSON" + where + ": " + JsonMessages.clean(e.getOriginalMessage()));
        }
        if (root == null || root.isMissingNode()) {
            throw bad(number, "empty line, expected a JSON object");
        }
        if (!root.isObject()) {
            throw bad(number, "expected a JSON object, got " + describe(root));
        }
        long t = time(root, number, previousMs);
        double[] s = readings(root, "sonar", sonarCount, number);
        double[] l = readings(root, "laser", laserCount, number);
        Pose pose = null;
        JsonNode p = root.get("pose");
        if (p != null && !p.isNull()) {
            double[] xyz = numbers(p, "pose", 3, number, false);
            pose = new Pose(xyz[0], xyz[1], xyz[2]);
        }
        return new ReplayRecord(t, s, l, pose);
    }

    private long time(JsonNode root, long number, long previousMs) {
        JsonNode t = root.get("t");
        if (t == null) {
            throw bad(number, "missing field \"t\"");
        }
        if (!t.isIntegralNumber() || !t.canConvertToLong()) {
            throw bad(number, "field \"t\" must be an integer number of milliseconds, got " + describe(t));
        }
        long ms = t.longValue();
        if (ms < 0) {
            throw bad(number, "field \"t\" is " + ms + ", must be ≥ 0");
        }
        if (ms < previousMs) {
            throw bad(number, "field \"t\" is " + ms + ", going backwards from the previous line's " + previousMs);
        }
        return ms;
    }

    private double[] readings(JsonNode root, String field, int count, long number) {
        JsonNode a = root.get(field);
        if (a == null) {
            throw bad(number, "missing field \"" + field + "\"");
        }
        return numbers(a, field, count, number, true);
    }

    private double[] numbers(JsonNode a, String field, int count, long number, boolean nonNegative) {
        if (!a.isArray()) {
            throw bad(number, "field \"" + field + "\" must be an array of " + count + " numbers, got " + describe(a));
        }
        if (a.size() != count) {
            throw bad(number, "field \"" + field + "\" has " + a.size() + " values, expected " + count);
        }
        double[] out = new double[count];
        for (int i = 0; i < count; i++) {
            JsonNode v = a.get(i);
            if (!v.isNumber()) {
                throw bad(number, field + "[" + i + "] is " + describe(v) + ", not a number");
            }
            double d = v.doubleValue();
            if (!Double.isFinite(d)) {
                throw bad(number, field + "[" + i + "] is " + d + ", expected a finite number");
            }
            if (nonNegative && d < 0) {
                throw bad(number, field + "[" + i + "] is " + d + ", a range reading cannot be negative");
            }
            out[i] = d;
        }
        return out;
    }

    private static String describe(JsonNode n) {
        String text = n.toString();
        return text.length() > 40 ? text.substring(0, 37) + "..." : text;
    }

    private ReplayFormatException bad(long number, String problem) {
        return new ReplayFormatException(source, number, problem);
    }

    /** @return the current line's t, ms (0 before the first step) */
    @Override
    public long getTimeMs() {
        return current == null ? 0L : current.timeMs();
    }

    /** @return how many lines have been read */
    public long getLineNumber() {
        return lineNumber;
    }

    /** @return the current line, or null before the first step */
    public ReplayRecord getCurrent() {
        return current;
    }

    /** @return the log's name */
    public String getSource() {
        return source;
    }

    @Override
    public Sensor<double[]> getSonar() {
        return sonar;
    }

    @Override
    public Sensor<double[]> getLaser() {
        return laser;
    }

    /** @return the pose of the current line, or null when the log has none */
    @Override
    public Sensor<Pose> getGroundTruth() {
        return groundTruth;
    }

    @Override
    public Motor getLeftWheel() {
        return leftWheel;
    }

    @Override
    public Motor getRightWheel() {
        return rightWheel;
    }

    @Override
    public void close() throws IOException {
        reader.close();
    }

    /** A wheel that moves nothing and remembers the last commanded speed. */
    static final class RecordingMotor implements Motor {
        private final String name;
        private volatile double speed;

        RecordingMotor(String name) {
            this.name = name;
        }

        @Override
        public void setSpeed(double s) {
            if (Double.isNaN(s)) {
                throw new IllegalArgumentException("the " + name + " speed is a number of rad/s, got NaN");
            }
            speed = s;
        }

        @Override
        public double getSpeed() {
            return speed;
        }

        @Override
        public String getName() {
            return name;
        }
    }
}

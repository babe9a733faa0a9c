package io.github.conaim.experiment;

import com.fasterxml.jackson.annotation.JsonAutoDetect;
import com.fasterxml.jackson.annotation.JsonPropertyOrder;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.exc.InvalidFormatException;
import com.fasterxml.jackson.databind.exc.MismatchedInputException;
import com.fasterxml.jackson.databind.exc.UnrecognizedPropertyException;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.stream.Collectors;

/**
 * Every parameter of a learning run, with the defaults of SPEC §6–§7. Loaded from JSON (missing
 * fields keep their defaults, unknown fields are errors) and validated with errors that name the
 * source, the field and the value.
 */
@JsonAutoDetect(fieldVisibility = JsonAutoDetect.Visibility.ANY,
        getterVisibility = JsonAutoDetect.Visibility.NONE, isGetterVisibility = JsonAutoDetect.Visibility.NONE)
@JsonPropertyOrder(alphabetic = false)
public final class ExperimentConfig {

    private static final ObjectMapper JSON = new ObjectMapper()
            .enable(DeserializationFeature.FAIL_ON_UNKNOWN_PROPERTIES)
            .enable(DeserializationFeature.FAIL_ON_NULL_FOR_PRIMITIVES)
            .enable(SerializationFeature.INDENT_OUTPUT);

    /** Training episodes (§7.5: 1000). */
    public int episodes = 1000;
    /** Most actions per training episode (§7.5: 700). */
    public int maxActions = 700;
    /** Greedy test runs after training (SPEC §6: 3). */
    public int testRuns = 3;
    /** Most actions per test run (SPEC §6: 3000). */
    public int testMaxActions = 3000;
    /** Learning rate α. */
    public double alpha = 0.5;
    /** Discount γ. */
    public double gamma = 0.9;
    /** ε at the first training episode; it decays linearly to {@link #epsilonEnd} at the last. */
    public double epsilonStart = 0.95;
    /** ε at the last training episode. */
    public double epsilonEnd = 0.0;
    /** Discretisation levels τ of eq. 7.1. */
    public int tau = 5;
    /** Level width λ of eq. 7.1. */
    public double lambda = 0.2;
    /** Reward of moving forward (eq. 7.3). */
    public double rewardForward = 1.0;
    /** Reward of any turn or rotation. */
    public double rewardTurn = 0.5;
    /** Reward of doing nothing. */
    public double rewardDoNothing = 0.0;
    /** Reward of the step that collides (replaces the action's reward). */
    public double rewardCollision = 0.0;
    /** Simulated milliseconds per cognitive cycle (one action per cycle). */
    public int cyclePeriodMs = 100;
    /** Episodes between checkpoints. */
    public int checkpointEvery = 50;
    /** Episodes per window in the mean ± std reports and plots. */
    public int windowSize = 50;
    /** Direction feature scoring: AGREEMENT (eq. 6.2 as printed) or RARITY. */
    public String directionScore = "AGREEMENT";
    /** Smallest distance from a random start pose to the nearest laser hit, m. */
    public double minStartClearance = 0.5;

    /** @return a configuration with every default */
    public static ExperimentConfig defaults() {
        return new ExperimentConfig();
    }

    /**
     * Reads a configuration file.
     *
     * @throws IllegalArgumentException naming the file, the field and the value
     */
    public static ExperimentConfig load(Path file) {
        String text;
        try {
            text = Files.readString(file);
        } catch (NoSuchFileException e) {
            throw new IllegalArgumentException(file + ": no such file");
        } catch (IOException e) {
            throw new IllegalArgumentException(file + ": cannot read: " + e.getMessage());
        }
        return parse(text, file.toString());
    }

    /**
     * Parses a configuration from JSON text.
     *
     * @param source names the text in errors (a file name)
     * @throws IllegalArgumentException naming the source, the field and the value
     */
    public static ExperimentConfig parse(String text, String source) {
        ExperimentConfig c;
        try {
            c = JSON.readValue(text, ExperimentConfig.class);
        } catch (UnrecognizedPropertyException e) {
            throw new IllegalArgumentException(source + ": unknown field '" + e.getPropertyName()
                    + "'; known fields: " + e.getKnownPropertyIds().stream().map(Object::toString)
                    .sorted().collect(Collectors.joining(", ")));
        } catch (InvalidFormatException e) {
            throw new IllegalArgumentException(source + ": field '" + path(e) + "': value " + e.getValue()
                    + " is not a " + e.getTargetType().getSimpleName());
        } catch (MismatchedInputException e) {
            throw new IllegalArgumentException(source + ": field '" + path(e) + "': " + e.getOriginalMessage());
        } catch (JsonProcessingException e) {
            throw new IllegalArgumentException(source + ": not valid JSON at line "
                    + e.getLocation().getLineNr() + ": " + e.getOriginalMessage());
        }
        if (c == null) {
            throw new IllegalArgumentException(source + ": empty configuration");
        }
        return c.validate(source);
    }

    private static String path(MismatchedInputException e) {
        return e.getPath().stream().map(r -> r.getFieldName() != null ? r.getFieldName() : "[" + r.getIndex() + "]")
                .collect(Collectors.joining("."));
    }

    /**
     * Checks every parameter's range.
     *
     * @param source names the configuration in errors
     * @return this
     * @throws IllegalArgumentException naming the source, the field and the value
     */
    public ExperimentConfig validate(String source) {
        positive(source, "episodes", episodes);
        positive(source, "maxActions", maxActions);
        nonNegative(source, "testRuns", testRuns);
        positive(source, "testMaxActions", testMaxActions);
        unit(source, "alpha", alpha, false);
        unit(source, "gamma", gamma, true);
        unit(source, "epsilonStart", epsilonStart, true);
        unit(source, "epsilonEnd", epsilonEnd, true);
        if (tau < 2) {
            throw bad(source, "tau", tau, "must be at least 2");
        }
        if (!(lambda > 0) || !Double.isFinite(lambda)) {
            throw bad(source, "lambda", lambda, "must be a positive number");
        }
        finite(source, "rewardForward", rewardForward);
        finite(source, "rewardTurn", rewardTurn);
        finite(source, "rewardDoNothing", rewardDoNothing);
        finite(source, "rewardCollision", rewardCollision);
        positive(source, "cyclePeriodMs", cyclePeriodMs);
        positive(source, "checkpointEvery", checkpointEvery);
        positive(source, "windowSize", windowSize);
        if (!directionScore.equals("AGREEMENT") && !directionScore.equals("RARITY")) {
            throw bad(source, "directionScore", "\"" + directionScore + "\"", "must be AGREEMENT or RARITY");
        }
        if (!(minStartClearance >= 0) || !Double.isFinite(minStartClearance)) {
            throw bad(source, "minStartClearance", minStartClearance, "must be a non-negative number");
        }
        return this;
    }

    private static void positive(String source, String field, long v) {
        if (v <= 0) {
            throw bad(source, field, v, "must be positive");
        }
    }

    private static void nonNegative(String source, String field, long v) {
        if (v < 0) {
            throw bad(source, field, v, "must not be negative");
        }
    }

    private static void finite(String source, String field, double v) {
        if (!Double.isFinite(v)) {
            throw bad(source, field, v, "must be a finite number");
        }
    }

    private static void unit(String source, String field, double v, boolean zeroAllowed) {
        if (!(v <= 1.0) || !(zeroAllowed ? v >= 0.0 : v > 0.0)) {
            throw bad(source, field, v, zeroAllowed ? "must be in [0, 1]" : "must be in (0, 1]");
        }
    }

    private static IllegalArgumentException bad(String source, String field, Object value, String rule) {
        return new IllegalArgumentException(source + ": field '" + field + "' " + rule + ", got " + value);
    }

    /** @return a copy */
    public ExperimentConfig copy() {
        return parse(toJson(), "copy");
    }

    /** @return this configuration as indented JSON, every field present */
    public String toJson() {
        try {
            return JSON.writeValueAsString(this);
        } catch (JsonProcessingException e) {
            throw new IllegalStateException("cannot serialise the configuration", e);
        }
    }
}

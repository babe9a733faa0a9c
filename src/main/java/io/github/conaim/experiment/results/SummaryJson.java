package io.github.conaim.experiment.results;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.thesis.ThesisMeasure;
import io.github.conaim.learning.StateMode;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;

/**
 * A run's {@value ResultsStore#SUMMARY}: written from a {@link RunResult}
 * ({@link ResultsStore#summaryJson}, which documents its fields) and read back as the identity and
 * counts the other files are checked against, every error naming the file and the field.
 */
final class SummaryJson {

    private static final ObjectMapper JSON = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);

    private SummaryJson() {
    }

    /** @see ResultsStore#summaryJson */
    static String write(RunResult run) {
        ObjectNode root = JSON.createObjectNode();
        root.put("formatVersion", ResultsStore.FORMAT_VERSION);
        root.put("slug", run.slug());
        root.put("experiment", run.configuration().experiment().name());
        root.put("mode", run.configuration().mode().name());
        root.put("seed", run.seed());
        root.put("episodes", run.train().size());
        root.put("testRuns", run.test().size());
        root.put("attentionSamples", run.attention().size());
        number(root, "wallSeconds", run.wallSeconds());
        root.put("totalCycles", run.totalCycles());
        number(root, "cyclesPerSecond", run.cyclesPerSecond());
        root.put("resumedFromEpisode", run.resumedFromEpisode());
        if (run.cyclesRun() != run.totalCycles()) {
            // a resumed run: cyclesPerSecond is over the cycles this process ran, which this says
            root.put("cyclesRun", run.cyclesRun());
        }
        ArrayNode actions = root.putArray("actions");
        run.actionNames().forEach(actions::add);
        PhaseStats test = run.testStats();
        ObjectNode counts = root.putObject("testActionCountsMean");
        for (int a = 0; a < run.actionNames().size(); a++) {
            number(counts, run.actionNames().get(a), test.meanActionCount(a));
        }
        phase(root.putObject("train"), run.trainStats());
        phase(root.putObject("test"), test);
        Optional<ThesisMeasure> measure = ThesisMeasure.of(run.configuration());
        if (measure.isPresent()) {
            ObjectNode t = root.putObject("thesis");
            t.put("column", measure.get().column());
            t.put("measure", measure.get().label());
            t.put("thesisValue", measure.get().thesisValue());
            number(t, "measured", measure.get().measured(run));
        }
        try {
            return JSON.writeValueAsString(root) + "\n";
        } catch (JsonProcessingException e) {
            throw new IllegalStateException("cannot serialise the summary of " + run, e);
        }
    }

    private static void phase(ObjectNode node, PhaseStats s) {
        node.put("episodes", s.episodes());
        number(node, "meanReward", s.meanReward());
        number(node, "meanSteps", s.meanSteps());
        node.put("collisions", s.collisions());
        number(node, "collisionRate", s.collisionRate());
    }

    private static void number(ObjectNode node, String field, double v) {
        if (Double.isFinite(v)) {
            node.put(field, v);
        } else {
            node.putNull(field);
        }
    }

    /** The identity and counts {@code summary.json} states. */
    record Summary(Configuration configuration, long seed, List<String> actions, int episodes,
            int testRuns, int attentionSamples, double wallSeconds, long totalCycles, int resumedFromEpisode,
            long cyclesRun) {
    }

    static Summary read(Path file) {
        JsonNode root;
        try {
            root = io.github.conaim.core.io.StrictJson.reader().readTree(io.github.conaim.core.io.InputFiles.read(file,
                    io.github.conaim.core.io.InputFiles.Kind.RESULTS));
        } catch (JsonProcessingException e) {
            throw new ResultsFormatException(file, io.github.conaim.core.io.StrictJson.message(e), e);
        } catch (io.github.conaim.core.io.TextFiles.NotTextException
                | io.github.conaim.core.io.InputFiles.RefusedException e) {
            throw new ResultsFormatException(file, e.getMessage(), e);
        } catch (IOException e) {
            throw new ResultsFormatException(file, "cannot read: " + e.getMessage(), e);
        }
        if (root == null || !root.isObject()) {
            throw new ResultsFormatException(file, "expected a JSON object");
        }
        long version = integer(file, root, "formatVersion", 1, Integer.MAX_VALUE);
        if (version != ResultsStore.FORMAT_VERSION) {
            throw new ResultsFormatException(file, "field 'formatVersion': this reader knows version "
                    + ResultsStore.FORMAT_VERSION + ", got " + version);
        }
        Configuration configuration = configuration(file, root);
        Experiment experiment = configuration.experiment();
        long seed = integer(file, root, "seed", 0, Long.MAX_VALUE);
        int episodes = (int) integer(file, root, "episodes", 0, Integer.MAX_VALUE);
        int testRuns = (int) integer(file, root, "testRuns", 0, Integer.MAX_VALUE);
        int attentionSamples = (int) integer(file, root, "attentionSamples", 0, Integer.MAX_VALUE);
        JsonNode wall = root.get("wallSeconds");
        if (wall == null || !wall.isNumber() || !(wall.asDouble() >= 0) || !Double.isFinite(wall.asDouble())) {
            throw new ResultsFormatException(file, "field 'wallSeconds' must be a non-negative number, got " + wall);
        }
        long totalCycles = integer(file, root, "totalCycles", 0, Long.MAX_VALUE);
        int resumed = root.has("resumedFromEpisode")
                ? (int) integer(file, root, "resumedFromEpisode", 0, episodes) : 0;
        long cyclesRun = root.has("cyclesRun") ? integer(file, root, "cyclesRun", 0, totalCycles) : totalCycles;
        List<String> actions = actions(file, root, experiment);
        return new Summary(configuration, seed, List.copyOf(actions), episodes, testRuns, attentionSamples,
                wall.asDouble(), totalCycles, resumed, cyclesRun);
    }

    /** @return the text field {@code field} of {@code root}, or a format error naming the file and the field */
    static String text(Path file, JsonNode root, String field) {
        JsonNode n = root.get(field);
        if (n == null || !n.isTextual()) {
            throw new ResultsFormatException(file, "field '" + field + "' must be a string, got "
                    + (n == null ? "nothing" : n.toString()));
        }
        return n.asText();
    }

    private static long integer(Path file, JsonNode root, String field, long min, long max) {
        JsonNode n = root.get(field);
        if (n == null || !n.isIntegralNumber() || !n.canConvertToLong() || n.asLong() < min || n.asLong() > max) {
            throw new ResultsFormatException(file, "field '" + field + "' must be an integer in [" + min + ", " + max
                    + "], got " + (n == null ? "nothing" : n.toString()));
        }
        return n.asLong();
    }

    /** @return the configuration the summary names, its slug checked */
    private static Configuration configuration(Path file, JsonNode root) {
        String experimentText = text(file, root, "experiment");
        Experiment experiment = StoredDefinition.experimentOf(experimentText, file.toAbsolutePath().getParent())
                .orElseThrow(() -> new ResultsFormatException(file, "field 'experiment': unknown experiment \""
                        + experimentText + "\"; known: EXP01..EXP06, or one defined in " + ResultsStore.EXPERIMENT
                        + " beside it"));
        String modeText = text(file, root, "mode");
        io.github.conaim.learning.NamedEncoder mode = null;
        for (io.github.conaim.learning.NamedEncoder m : experiment.modes()) {
            if (m.name().equals(modeText)) {
                mode = m;
            }
        }
        try {
            mode = mode != null ? mode : StateMode.valueOf(modeText);
        } catch (IllegalArgumentException e) {
            throw new ResultsFormatException(file, "field 'mode': unknown mode \"" + modeText
                    + "\"; known: " + java.util.Arrays.toString(StateMode.values())
                    + (experiment.isThesis() ? "" : " and " + experiment + "'s " + experiment.modes()));
        }
        Configuration configuration;
        try {
            configuration = new Configuration(experiment, mode);
        } catch (IllegalArgumentException e) {
            throw new ResultsFormatException(file, "fields 'experiment', 'mode': " + e.getMessage());
        }
        String slug = text(file, root, "slug");
        if (!slug.equals(configuration.slug())) {
            throw new ResultsFormatException(file, "field 'slug' is \"" + slug + "\", but experiment " + experiment
                    + " in mode " + mode + " is \"" + configuration.slug() + "\"");
        }
        return configuration;
    }

    /** @return the action names the summary lists, checked against the experiment's */
    private static List<String> actions(Path file, JsonNode root, Experiment experiment) {
        JsonNode actionsNode = root.get("actions");
        if (actionsNode == null || !actionsNode.isArray()) {
            throw new ResultsFormatException(file, "field 'actions' must be an array of action names, got "
                    + actionsNode);
        }
        List<String> actions = new ArrayList<>();
        for (JsonNode a : actionsNode) {
            if (!a.isTextual()) {
                throw new ResultsFormatException(file, "field 'actions': expected names, got " + a);
            }
            actions.add(a.asText());
        }
        List<String> expected = RunResult.actionNames(experiment.actions());
        if (!actions.equals(expected)) {
            throw new ResultsFormatException(file, "field 'actions' is " + actions + ", but " + experiment
                    + "'s actions are " + expected);
        }
        return actions;
    }
}

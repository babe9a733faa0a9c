package io.github.conaim.experiment.study;

import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.ExperimentConfig;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.experiment.Experiments;
import io.github.conaim.experiment.Profile;
import java.io.IOException;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * A sweep's design: named factors whose levels set run parameters, the training settings they
 * make (a full factorial, a two-level fractional factorial with generators, or a listed design),
 * test factors crossed with every training setting (tested on the same trained table), the
 * configurations, the seeds and the base parameters. Read from a JSON file:
 *
 * <pre>{@code
 * {"name": "example", "profile": "spec", "base": {"episodes": 300},
 *  "configurations": ["EXP01-sonar", "EXP02-salience"], "seeds": [1, 2],
 *  "factors": [
 *    {"name": "collision", "levels": {"0": {"rewardCollision": 0}, "-10": {"rewardCollision": -10}}},
 *    {"name": "turns", "levels": {"spec": {}, "inplace4": {"turnLeftWheels": [-4, 4], "turnRightWheels": [4, -4]}}},
 *    {"name": "cycle", "levels": {"100": {"cyclePeriodMs": 100}, "200": {"cyclePeriodMs": 200}}}],
 *  "design": {"type": "fractional", "generators": {"cycle": ["collision", "turns"]}},
 *  "testFactors": [{"name": "testEpsilon", "levels": {"0": {}, "0.05": {"testEpsilon": 0.05}}}],
 *  "untrainedTwins": true}
 * }</pre>
 *
 * The configurations name the thesis's experiments, or experiments of one's own that the
 * {@code experiments} field defines: a list of definition files
 * ({@link io.github.conaim.experiment.ExperimentJson}), relative to the design's folder, e.g.
 * {@code "experiments": ["touch01.json"], "configurations": ["TOUCH01-sonar-nearest"]}.
 *
 * <p>Design types: {@code full} (every combination, the first factor varying fastest),
 * {@code fractional} (two levels each; the factors not generated form a full factorial, and a
 * generated factor is at its second level when the product of its generators' signs, −1 for a
 * first level and +1 for a second, is +1), {@code list} ({@code "settings": [{"factor": "level",
 * …}, …]}, every factor named in each). Test factors may set only test-phase fields
 * ({@link ExperimentConfig#TEST_FIELDS}).
 *
 * <p>A design that names a seed which a committed held-out design holds out ({@link HeldOutSeeds})
 * is refused, naming the seed and that design, unless it declares {@code "replication": true}.
 *
 * @param name           the design's name
 * @param base           the parameters every setting starts from
 * @param configurations the configurations run in every setting
 * @param seeds          the seeds
 * @param factors        the training factors
 * @param testFactors    the test factors
 * @param settings       the training settings, in design order
 * @param tests          the test variants (every combination of the test factors)
 * @param untrainedTwins whether each run gets an untrained twin (0 episodes, same test protocol)
 */
public record SweepDesign(String name, ExperimentConfig base, List<Configuration> configurations, List<Long> seeds,
        List<Factor> factors, List<Factor> testFactors, List<Setting> settings, List<Setting> tests,
        boolean untrainedTwins) {

    private static final ObjectMapper JSON = io.github.conaim.core.io.StrictJson.reader();

    /**
     * A factor: named levels, each a set of parameter values.
     *
     * @param name   the factor's name
     * @param levels level name → the fields it sets, in order
     */
    public record Factor(String name, Map<String, Map<String, Object>> levels) {
        public Factor {
            levels = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(levels));
        }

        /** @return the level names, in order */
        public List<String> levelNames() {
            return List.copyOf(levels.keySet());
        }
    }

    /**
     * A setting: one level of each factor.
     *
     * @param index  its number in the design, from 0
     * @param id     its folder name, e.g. {@code t07} or {@code p2}
     * @param levels factor name → level name, in factor order
     */
    public record Setting(int index, String id, Map<String, String> levels) {
        public Setting {
            levels = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(levels));
        }
    }

    /** @return the id of a training setting tested with a test variant, e.g. {@code t07-p2} */
    public static String id(Setting training, Setting test) {
        return training.id() + "-" + test.id();
    }

    /**
     * The parameters of a training setting with a test variant, before any normalisation.
     *
     * @throws IllegalArgumentException naming the setting and the bad value
     */
    public ExperimentConfig params(Setting training, Setting test) {
        ExperimentConfig c = base;
        for (Factor f : factors) {
            c = c.with(f.levels().get(training.levels().get(f.name())), name + ": setting " + training.id()
                    + ", factor '" + f.name() + "'");
        }
        for (Factor f : testFactors) {
            c = c.with(f.levels().get(test.levels().get(f.name())), name + ": test variant " + test.id()
                    + ", factor '" + f.name() + "'");
        }
        return c;
    }

    /**
     * Reads a design file whose configurations are the thesis's experiments or those its
     * {@code experiments} field defines.
     *
     * @throws IllegalArgumentException naming the file, the field and the value
     */
    public static SweepDesign load(Path file) {
        return load(file, Experiments.thesis());
    }

    /**
     * Reads a design file. Its configurations name experiments of the catalogue, or of the
     * definition files ({@link io.github.conaim.experiment.ExperimentJson}) its {@code experiments}
     * field lists, relative to the design's folder.
     *
     * @param catalogue the experiments known beside the design's own
     * @throws IllegalArgumentException naming the file, the field and the value
     */
    public static SweepDesign load(Path file, Experiments catalogue) {
        String text;
        try {
            text = io.github.conaim.core.io.InputFiles.read(file, io.github.conaim.core.io.InputFiles.Kind.DESIGN);
        } catch (NoSuchFileException e) {
            throw new IllegalArgumentException(file + ": no such file");
        } catch (io.github.conaim.core.io.TextFiles.NotTextException
                | io.github.conaim.core.io.InputFiles.RefusedException e) {
            throw new IllegalArgumentException(file + ": " + e.getMessage());
        } catch (IOException e) {
            throw new IllegalArgumentException(file + ": cannot read: " + e.getMessage());
        }
        return parse(text, file.toString(), catalogue, file.toAbsolutePath().getParent());
    }

    /**
     * Parses a design.
     *
     * @param source names the text in errors
     * @throws IllegalArgumentException naming the source, the field and the value
     */
    public static SweepDesign parse(String text, String source) {
        return parse(text, source, Experiments.thesis(), null);
    }

    private static SweepDesign parse(String text, String source, Experiments catalogue, Path folder) {
        JsonNode root;
        try {
            root = JSON.readTree(text);
        } catch (JsonProcessingException e) {
            throw new IllegalArgumentException(source + ": " + io.github.conaim.core.io.StrictJson.message(e));
        }
        if (root == null || !root.isObject()) {
            throw new IllegalArgumentException(source + ": expected a JSON object (a design)");
        }
        io.github.conaim.core.io.StrictJson.requireNoNull(root, source);
        Set<String> known = Set.of("name", "profile", "base", "experiments", "configurations", "seeds", "factors",
                "design", "testFactors", "untrainedTwins", "replication");
        for (Iterator<String> it = root.fieldNames(); it.hasNext();) {
            String f = it.next();
            if (!known.contains(f)) {
                throw new IllegalArgumentException(source + ": unknown field '" + f + "'; known fields: "
                        + String.join(", ", new java.util.TreeSet<>(known)));
            }
        }
        String name = root.path("name").isTextual() ? root.get("name").asText() : "sweep";
        ExperimentConfig base = ExperimentConfig.defaults();
        if (root.has("profile")) {
            requireText(root.get("profile"), source, "profile");
            try {
                base = Profile.parse(root.get("profile").asText()).config();
            } catch (IllegalArgumentException e) {
                throw new IllegalArgumentException(source + ": field 'profile': " + e.getMessage());
            }
        }
        if (root.has("base")) {
            base = base.with(fields(root.get("base"), source, "base"), source + " (base)");
        }
        List<Configuration> configurations = configurations(root, source, definitions(root, source, catalogue, folder));
        List<Long> seeds = seeds(root, source);
        if (root.has("replication") && !root.get("replication").isBoolean()) {
            throw new IllegalArgumentException(source + ": field 'replication' must be true or false, got "
                    + root.get("replication"));
        }
        HeldOutSeeds.committed().check(source, name, seeds, root.path("replication").asBoolean(false));
        List<Factor> factors = factors(root.path("factors"), source, "factors", false);
        List<Factor> testFactors = root.has("testFactors") ? factors(root.get("testFactors"), source, "testFactors", true)
                : List.of();
        Set<String> names = new LinkedHashSet<>();
        for (Factor f : factors) {
            names.add(f.name());
        }
        for (Factor f : testFactors) {
            if (!names.add(f.name())) {
                throw new IllegalArgumentException(source + ": factor '" + f.name() + "' is named twice");
            }
        }
        DesignSize.require(source, root.path("design"), factors, testFactors, configurations.size(), seeds.size(),
                root.path("untrainedTwins").asBoolean(false));
        List<Setting> settings = settings(root.path("design"), factors, source);
        List<Setting> tests = full(testFactors, "p");
        boolean twins = root.path("untrainedTwins").asBoolean(false);
        if (root.has("untrainedTwins") && !root.get("untrainedTwins").isBoolean()) {
            throw new IllegalArgumentException(source + ": field 'untrainedTwins' must be true or false, got "
                    + root.get("untrainedTwins"));
        }
        SweepDesign d = new SweepDesign(name, base, List.copyOf(configurations), List.copyOf(seeds), factors,
                testFactors, settings, tests, twins);
        for (Setting s : settings) {
            for (Setting t : tests) {
                d.params(s, t); // every setting's parameters are valid before anything runs
            }
        }
        return d;
    }

    /** @return the design's configurations, at least one */
    /** @return the catalogue with the experiments the design's {@code experiments} field defines */
    private static Experiments definitions(JsonNode root, String source, Experiments catalogue, Path folder) {
        if (!root.has("experiments")) {
            return catalogue;
        }
        JsonNode es = root.get("experiments");
        if (!es.isArray()) {
            throw new IllegalArgumentException(source + ": field 'experiments' must be an array of definition files,"
                    + " got " + es);
        }
        Experiments all = catalogue;
        for (JsonNode e : es) {
            requireText(e, source, "experiments");
            all = all.withDefinition(folder == null ? Path.of(e.asText()) : folder.resolve(e.asText()));
        }
        return all;
    }

    private static List<Configuration> configurations(JsonNode root, String source, Experiments catalogue) {
        List<Configuration> configurations = new ArrayList<>();
        JsonNode cs = require(root, "configurations", source);
        if (!cs.isArray() || cs.isEmpty()) {
            throw new IllegalArgumentException(source + ": field 'configurations' must be a non-empty array of"
                    + " configurations such as \"EXP02-salience\", got " + cs);
        }
        for (JsonNode c : cs) {
            requireText(c, source, "configurations");
            configurations.add(parseConfiguration(c.asText(), source, catalogue));
        }
        return configurations;
    }

    /** @return the design's seeds, at least one, each non-negative and listed once */
    private static List<Long> seeds(JsonNode root, String source) {
        List<Long> seeds = new ArrayList<>();
        Set<Long> seen = new java.util.HashSet<>();
        JsonNode ss = require(root, "seeds", source);
        if (!ss.isArray() || ss.isEmpty()) {
            throw new IllegalArgumentException(source + ": field 'seeds' must be a non-empty array of integers, got " + ss);
        }
        for (JsonNode s : ss) {
            if (!s.isIntegralNumber() || !s.canConvertToLong() || s.asLong() < 0) {
                throw new IllegalArgumentException(source + ": field 'seeds': expected non-negative integers, got " + s);
            }
            if (!seen.add(s.asLong())) {
                throw new IllegalArgumentException(source + ": field 'seeds': seed " + s + " is listed twice");
            }
            seeds.add(s.asLong());
        }
        return seeds;
    }

    static Configuration parseConfiguration(String text, String source, Experiments catalogue) {
        String t = text.trim();
        int dash = t.indexOf('-');
        try {
            Experiment e = catalogue.parse(dash < 0 ? t : t.substring(0, dash));
            return dash < 0 ? new Configuration(e, e.modes().get(0))
                    : new Configuration(e, Configuration.parseMode(e, t.substring(dash + 1)));
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException(source + ": field 'configurations': '" + text + "': " + e.getMessage());
        }
    }

    private static List<Factor> factors(JsonNode node, String source, String field, boolean testOnly) {
        if (node.isMissingNode()) {
            throw new IllegalArgumentException(source + ": field '" + field + "' is missing");
        }
        if (!node.isArray() || (!testOnly && node.isEmpty())) {
            throw new IllegalArgumentException(source + ": field '" + field + "' must be an array of factors"
                    + " {\"name\": …, \"levels\": {…}}, got " + node);
        }
        List<Factor> out = new ArrayList<>();
        Set<String> names = new LinkedHashSet<>();
        for (int i = 0; i < node.size(); i++) {
            JsonNode f = node.get(i);
            String at = field + "[" + i + "]";
            if (!f.isObject() || !f.path("name").isTextual() || !f.path("levels").isObject() || f.get("levels").isEmpty()) {
                throw new IllegalArgumentException(source + ": field '" + at + "' must be {\"name\": \"…\", \"levels\":"
                        + " {\"level\": {fields}, …}}, got " + f);
            }
            String n = f.get("name").asText();
            if (!names.add(n)) {
                throw new IllegalArgumentException(source + ": field '" + at + "': factor '" + n + "' is named twice");
            }
            Map<String, Map<String, Object>> levels = new LinkedHashMap<>();
            for (Iterator<Map.Entry<String, JsonNode>> it = f.get("levels").fields(); it.hasNext();) {
                Map.Entry<String, JsonNode> e = it.next();
                Map<String, Object> set = fields(e.getValue(), source, at + ".levels." + e.getKey());
                if (testOnly) {
                    for (String k : set.keySet()) {
                        if (!ExperimentConfig.TEST_FIELDS.contains(k)) {
                            throw new IllegalArgumentException(source + ": field '" + at + ".levels." + e.getKey()
                                    + "': a test factor may set only " + ExperimentConfig.TEST_FIELDS + ", not '" + k + "'");
                        }
                    }
                }
                levels.put(e.getKey(), set);
            }
            out.add(new Factor(n, levels));
        }
        return List.copyOf(out);
    }

    private static Map<String, Object> fields(JsonNode node, String source, String field) {
        if (!node.isObject()) {
            throw new IllegalArgumentException(source + ": field '" + field + "' must be a JSON object of parameters,"
                    + " got " + node);
        }
        Map<String, Object> out = new LinkedHashMap<>();
        for (Iterator<Map.Entry<String, JsonNode>> it = node.fields(); it.hasNext();) {
            Map.Entry<String, JsonNode> e = it.next();
            out.put(e.getKey(), e.getValue());
        }
        ExperimentConfig.defaults().with(out, source + " (" + field + ")"); // refuses unknown fields and bad values
        return out;
    }

    private static List<Setting> settings(JsonNode design, List<Factor> factors, String source) {
        String type = design.path("type").asText("full");
        switch (type) {
            case "full":
                return full(factors, "t");
            case "fractional":
                return fractional(design, factors, source);
            case "list":
                return listed(design, factors, source);
            default:
                throw new IllegalArgumentException(source + ": field 'design.type' must be full, fractional or list,"
                        + " got \"" + type + "\"");
        }
    }

    private static List<Setting> full(List<Factor> factors, String prefix) {
        List<Setting> out = new ArrayList<>();
        long total = 1;
        for (Factor f : factors) {
            total *= f.levels().size();
        }
        int width = Math.max(1, String.valueOf(Math.max(0, total - 1)).length());
        for (int i = 0; i < total; i++) {
            Map<String, String> levels = new LinkedHashMap<>();
            long rest = i;
            for (Factor f : factors) {
                List<String> names = f.levelNames();
                levels.put(f.name(), names.get((int) (rest % names.size())));
                rest /= names.size();
            }
            out.add(new Setting(i, prefix + String.format("%0" + width + "d", i), levels));
        }
        return List.copyOf(out);
    }

    private static List<Setting> fractional(JsonNode design, List<Factor> factors, String source) {
        JsonNode gens = design.path("generators");
        if (!gens.isObject() || gens.isEmpty()) {
            throw new IllegalArgumentException(source + ": field 'design.generators' must name each generated factor"
                    + " with the factors whose product it is, e.g. {\"cycle\": [\"collision\", \"turns\"]}");
        }
        Map<String, Factor> byName = new LinkedHashMap<>();
        for (Factor f : factors) {
            if (f.levels().size() != 2) {
                throw new IllegalArgumentException(source + ": a fractional design needs two levels per factor; factor '"
                        + f.name() + "' has " + f.levels().size());
            }
            byName.put(f.name(), f);
        }
        Map<String, List<String>> generated = new LinkedHashMap<>();
        for (Iterator<Map.Entry<String, JsonNode>> it = gens.fields(); it.hasNext();) {
            Map.Entry<String, JsonNode> e = it.next();
            if (!byName.containsKey(e.getKey())) {
                throw new IllegalArgumentException(source + ": field 'design.generators': no factor '" + e.getKey() + "'");
            }
            List<String> of = new ArrayList<>();
            if (!e.getValue().isArray() || e.getValue().size() < 2) {
                throw new IllegalArgumentException(source + ": field 'design.generators." + e.getKey()
                        + "' must list at least two base factors, got " + e.getValue());
            }
            for (JsonNode g : e.getValue()) {
                of.add(g.asText());
            }
            generated.put(e.getKey(), of);
        }
        List<Factor> baseFactors = new ArrayList<>();
        for (Factor f : factors) {
            if (!generated.containsKey(f.name())) {
                baseFactors.add(f);
            }
        }
        for (Map.Entry<String, List<String>> e : generated.entrySet()) {
            for (String g : e.getValue()) {
                if (generated.containsKey(g) || !byName.containsKey(g)) {
                    throw new IllegalArgumentException(source + ": field 'design.generators." + e.getKey() + "': '" + g
                            + "' is not a base factor (base factors: "
                            + baseFactors.stream().map(Factor::name).toList() + ")");
                }
            }
        }
        List<Setting> base = full(baseFactors, "t");
        List<Setting> out = new ArrayList<>();
        for (Setting s : base) {
            Map<String, String> levels = new LinkedHashMap<>();
            for (Factor f : factors) {
                if (generated.containsKey(f.name())) {
                    int sign = 1;
                    for (String g : generated.get(f.name())) {
                        sign *= byName.get(g).levelNames().indexOf(s.levels().get(g)) == 0 ? -1 : 1;
                    }
                    levels.put(f.name(), f.levelNames().get(sign > 0 ? 1 : 0));
                } else {
                    levels.put(f.name(), s.levels().get(f.name()));
                }
            }
            out.add(new Setting(s.index(), s.id(), levels));
        }
        return List.copyOf(out);
    }

    private static List<Setting> listed(JsonNode design, List<Factor> factors, String source) {
        JsonNode rows = design.path("settings");
        if (!rows.isArray() || rows.isEmpty()) {
            throw new IllegalArgumentException(source + ": field 'design.settings' must be a non-empty array");
        }
        List<Setting> out = new ArrayList<>();
        int width = String.valueOf(rows.size() - 1).length();
        for (int i = 0; i < rows.size(); i++) {
            JsonNode r = rows.get(i);
            Map<String, String> levels = new LinkedHashMap<>();
            for (Factor f : factors) {
                JsonNode l = r.path(f.name());
                if (!l.isTextual() || !f.levels().containsKey(l.asText())) {
                    throw new IllegalArgumentException(source + ": field 'design.settings[" + i + "]." + f.name()
                            + "' must be one of " + f.levelNames() + ", got " + l);
                }
                levels.put(f.name(), l.asText());
            }
            out.add(new Setting(i, "t" + String.format("%0" + width + "d", i), levels));
        }
        return List.copyOf(out);
    }

    private static JsonNode require(JsonNode root, String field, String source) {
        JsonNode n = root.get(field);
        if (n == null) {
            throw new IllegalArgumentException(source + ": field '" + field + "' is missing");
        }
        return n;
    }

    private static void requireText(JsonNode n, String source, String field) {
        if (!n.isTextual()) {
            throw new IllegalArgumentException(source + ": field '" + field + "': expected a string, got " + n);
        }
    }
}

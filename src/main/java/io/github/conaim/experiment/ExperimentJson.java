package io.github.conaim.experiment;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.github.conaim.agent.Sense;
import io.github.conaim.core.io.JsonMessages;
import io.github.conaim.learning.Action;
import io.github.conaim.learning.ActionSet;
import io.github.conaim.learning.NamedEncoder;
import io.github.conaim.learning.StateEncoder;
import io.github.conaim.learning.ThesisAction;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import java.util.Locale;
import java.util.Set;

/**
 * An {@link Experiment}'s JSON edge. A definition file names everything by its built-in name:
 *
 * <pre>{@code
 * {
 *   "name": "BUMP01",
 *   "scene": "static",
 *   "attentive": false,
 *   "modes": ["sonar-nearest", "sonar"],
 *   "actions": ["MOVE_FORWARD", "TURN_LEFT", "TURN_RIGHT"],
 *   "senses": ["sonar", "touch"],
 *   "baseline": "EXP01"
 * }
 * }</pre>
 *
 * <ul>
 *   <li>{@code name} (required): letters, digits and underscores;</li>
 *   <li>{@code scene}: a standard scene's name, or a scene file's path, relative to the
 *       definition's folder (default {@code static});</li>
 *   <li>{@code attentive}: whether the attention pathway runs (default false);</li>
 *   <li>{@code modes}: the state modes, the first the default (default {@code ["sonar"]});</li>
 *   <li>{@code actions}: the thesis's actions by name, in Q-table order (default EXP01's);</li>
 *   <li>{@code senses}: {@code sonar}, {@code laser}, {@code touch}, {@code hearing} (default the
 *       thesis's: sonar, and laser when attentive);</li>
 *   <li>{@code baseline}: a thesis experiment's name (default none).</li>
 * </ul>
 * A sense, an action or a behaviour of one's own needs Java: {@link Experiment#builder(String)}.
 *
 * <p>A run of an experiment that is not the thesis's stores its definition beside its results
 * ({@link #toJson}), so that its results read back without the definition at hand
 * ({@link #readStored}): its senses by name, and each action by name, motion and whether it needs
 * the winner.
 */
public final class ExperimentJson {

    private static final Set<String> FIELDS = Set.of("name", "scene", "attentive", "modes", "actions", "senses",
            "baseline");

    private ExperimentJson() {
    }

    /**
     * Reads a definition file.
     *
     * @param file the file
     * @return the experiment it defines
     * @throws IllegalArgumentException one line naming the file, the field and the value
     */
    public static Experiment read(Path file) {
        return parse(ExperimentConfigJson.read(file), file.toString(), file.toAbsolutePath().getParent(), false);
    }

    /**
     * Reads the definition a run stored beside its results: actions it does not know are read as
     * named actions (their behaviours are not stored), senses by their built-in names.
     *
     * @param file the stored {@code experiment.json}
     * @return the experiment, good for reading results
     * @throws IllegalArgumentException one line naming the file, the field and the value
     */
    public static Experiment readStored(Path file) {
        return parseStored(ExperimentConfigJson.read(file), file.toString());
    }

    /** @see #readStored(Path) */
    static Experiment parseStored(String text, String source) {
        return parse(text, source, null, true);
    }

    /**
     * @param text   a definition
     * @param source what to call it in messages
     * @return the experiment it defines (a relative scene path is taken as given)
     * @throws IllegalArgumentException one line naming the source, the field and the value
     */
    public static Experiment parse(String text, String source) {
        return parse(text, source, null, false);
    }

    private static Experiment parse(String text, String source, Path folder, boolean stored) {
        JsonNode root;
        try {
            root = ExperimentConfigJson.JSON.readTree(text);
        } catch (JsonProcessingException e) {
            throw new IllegalArgumentException(source + ": " + io.github.conaim.core.io.StrictJson.message(e));
        }
        if (root == null || !root.isObject()) {
            throw new IllegalArgumentException(source + ": expected a JSON object defining an experiment");
        }
        io.github.conaim.core.io.StrictJson.requireNoNull(root, source);
        for (Iterator<String> it = root.fieldNames(); it.hasNext();) {
            String f = it.next();
            if (!FIELDS.contains(f)) {
                throw new IllegalArgumentException(source + ": unknown field '" + f + "'; known: "
                        + String.join(", ", new java.util.TreeSet<>(FIELDS)));
            }
        }
        Experiment.Builder b;
        String name = text(root, "name", null, source);
        try {
            b = Experiment.builder(name);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException(source + ": field 'name': " + e.getMessage());
        }
        String scene = text(root, "scene", "static", source);
        if (folder != null && (scene.endsWith(".json") || scene.contains("/") || scene.contains("\\"))) {
            scene = insideFolder(folder, scene, source);
        }
        boolean attentive = bool(root, "attentive", source);
        b.scene(scene).attentive(attentive);
        if (root.has("modes")) {
            List<NamedEncoder> modes = new ArrayList<>();
            for (String m : texts(root, "modes", source)) {
                try {
                    modes.add(Configuration.parseMode(m));
                } catch (IllegalArgumentException e) {
                    if (!stored) {
                        throw new IllegalArgumentException(source + ": field 'modes': " + e.getMessage()
                                + " (an encoder of one's own needs Java)");
                    }
                    modes.add(storedMode(m, source));
                }
            }
            b.modes(modes.toArray(new NamedEncoder[0]));
        }
        if (root.has("actions")) {
            b.actions(actions(root, source, stored));
        }
        if (root.has("senses")) {
            List<Sense> senses = new ArrayList<>();
            for (String s : texts(root, "senses", source)) {
                senses.add(stored && !BUILT_IN_SENSES.contains(s) ? new StoredSense(s) : sense(s, source));
            }
            b.senses(senses);
        }
        if (root.has("baseline")) {
            String base = text(root, "baseline", null, source);
            try {
                b.baseline(Experiment.parse(base));
            } catch (IllegalArgumentException e) {
                throw new IllegalArgumentException(source + ": field 'baseline': " + e.getMessage());
            }
        }
        try {
            return b.build();
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException(source + ": " + e.getMessage());
        }
    }

    /**
     * A definition's scene file is in the definition's folder (or below it), never elsewhere: a path
     * that leaves the folder, by {@code ..}, as an absolute path or through a link, is refused
     * before anything is read.
     */
    private static String insideFolder(Path folder, String scene, String source) {
        Path base = folder.toAbsolutePath().normalize();
        Path p;
        try {
            p = base.resolve(scene).normalize();
        } catch (java.nio.file.InvalidPathException e) {
            throw new IllegalArgumentException(source + ": field 'scene': not a path: \"" + scene + "\"");
        }
        boolean inside = p.startsWith(base);
        if (inside && java.nio.file.Files.exists(p)) {
            try {
                inside = p.toRealPath().startsWith(base.toRealPath());
            } catch (java.io.IOException e) {
                inside = false;
            }
        }
        if (!inside) {
            throw new IllegalArgumentException(source + ": field 'scene': \"" + scene + "\" leaves the definition's"
                    + " folder " + base + "; a scene is a standard scene's name or a file in that folder");
        }
        return p.toString();
    }

    private static ActionSet actions(JsonNode root, String source, boolean stored) {
        List<Action> actions = new ArrayList<>();
        JsonNode node = root.get("actions");
        if (!node.isArray() || node.isEmpty()) {
            throw new IllegalArgumentException(source + ": field 'actions' must be a non-empty array, got " + node);
        }
        for (JsonNode a : node) {
            if (a.isTextual()) {
                actions.add(thesisAction(a.asText(), source));
            } else if (stored && a.isObject() && a.path("name").isTextual() && a.path("motion").isTextual()) {
                actions.add(storedAction(a, source));
            } else {
                throw new IllegalArgumentException(source + ": field 'actions': expected an action's name, got " + a);
            }
        }
        try {
            return ActionSet.of(actions);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException(source + ": field 'actions': " + e.getMessage());
        }
    }

    private static Action thesisAction(String name, String source) {
        for (ThesisAction t : ThesisAction.values()) {
            if (t.name().equalsIgnoreCase(name.trim().replace('-', '_'))) {
                return t;
            }
        }
        throw new IllegalArgumentException(source + ": field 'actions': unknown action '" + name + "'; known: "
                + java.util.Arrays.toString(ThesisAction.values()) + " (an action of one's own needs Java)");
    }

    private static Action storedAction(JsonNode a, String source) {
        Action.Motion motion;
        try {
            motion = Action.Motion.valueOf(a.get("motion").asText());
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException(source + ": field 'actions': unknown motion '"
                    + a.get("motion").asText() + "'");
        }
        return new StoredAction(a.get("name").asText(), motion, a.path("needsWinner").asBoolean(false));
    }

    /** An action of one's own as its run stored it: its name, motion and need of the winner. */
    private record StoredAction(String name, Motion motion, boolean needsWinner) implements Action {
    }

    /**
     * An encoder of one's own as its run stored it: its name, good for labelling results; building
     * it (or counting its states) throws, as the definition holds no code.
     */
    private static NamedEncoder storedMode(String name, String source) {
        String upper = name.trim().toUpperCase(Locale.ROOT).replace('-', '_');
        StateEncoder.Factory none = shape -> {
            throw new UnsupportedOperationException("the encoder " + upper + " was read from a run's stored"
                    + " definition, which names it only; run its experiment from its Java definition");
        };
        try {
            return NamedEncoder.of(upper, false, none);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException(source + ": field 'modes': " + e.getMessage());
        }
    }

    private static final Set<String> BUILT_IN_SENSES = Set.of("sonar", "laser", "touch", "hearing");

    /** A sense of one's own as its run stored it: its name alone, which cannot be installed again. */
    private record StoredSense(String name) implements Sense {
        @Override
        public Class<?> capability() {
            return Object.class;
        }

        @Override
        public Class<?> readingType() {
            return Object.class;
        }

        @Override
        public Installed install(io.github.conaim.core.Mind mind, Object body) {
            throw new UnsupportedOperationException("the sense " + name + " was read from a run's stored definition,"
                    + " which names it only; run its experiment from its Java definition");
        }
    }

    private static Sense sense(String name, String source) {
        switch (name.trim().toLowerCase(Locale.ROOT)) {
            case "sonar":
                return new Sense.Sonar();
            case "laser":
                return new Sense.Laser();
            case "touch":
                return new Sense.Touch();
            case "hearing":
                return new Sense.Hearing();
            default:
                throw new IllegalArgumentException(source + ": field 'senses': unknown sense '" + name
                        + "'; known: sonar, laser, touch, hearing (a sense of one's own needs Java)");
        }
    }

    /**
     * @param e an experiment
     * @return its definition as indented JSON: what {@link #readStored} reads back
     */
    public static String toJson(Experiment e) {
        ObjectNode o = ExperimentConfigJson.JSON.createObjectNode();
        o.put("name", e.name());
        o.put("scene", e.scene());
        o.put("attentive", e.attentive());
        ArrayNode modes = o.putArray("modes");
        for (NamedEncoder m : e.modes()) {
            modes.add(m.slug());
        }
        ArrayNode actions = o.putArray("actions");
        for (Action a : e.actions().asList()) {
            if (a instanceof ThesisAction) {
                actions.add(a.name());
            } else {
                actions.addObject().put("name", a.name()).put("motion", a.motion().name())
                        .put("needsWinner", a.needsWinner());
            }
        }
        ArrayNode senses = o.putArray("senses");
        for (Sense s : e.senses()) {
            senses.add(s.name());
        }
        Experiment base = e.baseline();
        if (base != null && base != e) {
            o.put("baseline", base.name());
        }
        try {
            return ExperimentConfigJson.JSON.writeValueAsString(o) + "\n";
        } catch (JsonProcessingException x) {
            throw new IllegalStateException(x);
        }
    }

    private static String text(JsonNode root, String field, String fallback, String source) {
        JsonNode n = root.get(field);
        if (n == null || n.isNull()) {
            if (fallback == null) {
                throw new IllegalArgumentException(source + ": field '" + field + "' is required");
            }
            return fallback;
        }
        if (!n.isTextual()) {
            throw new IllegalArgumentException(source + ": field '" + field + "' must be a string, got " + n);
        }
        return n.asText();
    }

    private static boolean bool(JsonNode root, String field, String source) {
        JsonNode n = root.get(field);
        if (n == null || n.isNull()) {
            return false;
        }
        if (!n.isBoolean()) {
            throw new IllegalArgumentException(source + ": field '" + field + "' must be true or false, got " + n);
        }
        return n.asBoolean();
    }

    private static List<String> texts(JsonNode root, String field, String source) {
        JsonNode n = root.get(field);
        if (!n.isArray() || n.isEmpty()) {
            throw new IllegalArgumentException(source + ": field '" + field + "' must be a non-empty array of"
                    + " names, got " + n);
        }
        List<String> out = new ArrayList<>();
        for (JsonNode x : n) {
            if (!x.isTextual()) {
                throw new IllegalArgumentException(source + ": field '" + field + "': expected names, got " + x);
            }
            out.add(x.asText());
        }
        return out;
    }
}

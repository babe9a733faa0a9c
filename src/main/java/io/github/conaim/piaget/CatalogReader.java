package io.github.conaim.piaget;

import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.InputStream;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;

/**
 * Reads and validates the catalog JSON. The tree is walked by hand rather than bound to classes so
 * every error can name the JSON path, the field and the value.
 */
final class CatalogReader {

    private static final Set<String> ROOT_FIELDS = Set.of("source", "tables", "rows");
    private static final Set<String> TABLE_FIELDS = Set.of("table", "heading", "ability", "caption");
    private static final Set<String> ROW_FIELDS =
            Set.of("table", "ability", "substage", "activity", "expectedResult", "comments", "sensors");

    private static final ObjectMapper MAPPER = io.github.conaim.core.io.StrictJson.configure(new ObjectMapper(
            io.github.conaim.core.io.StrictJson.factory()));

    private final String source;

    private CatalogReader(String source) {
        this.source = source;
    }

    /** Parsed content of a catalog file. */
    record Content(String description, List<CatalogTable> tables, List<CatalogEntry> entries) {
    }

    static Content read(InputStream in, String source) {
        return new CatalogReader(source).read(in);
    }

    private Content read(InputStream in) {
        JsonNode root;
        try {
            root = MAPPER.readTree(in);
        } catch (JsonProcessingException e) {
            JsonLocation loc = e.getLocation();
            String where = loc == null ? "" : " at line " + loc.getLineNr() + " column " + loc.getColumnNr();
            throw new CatalogFormatException(source, null, null, null,
                    "is not valid JSON" + where + ": " + e.getOriginalMessage(), e);
        } catch (IOException e) {
            throw new CatalogFormatException(source, null, null, null, "cannot be read: " + e.getMessage(), e);
        }
        if (root == null || root.isMissingNode() || !root.isObject()) {
            throw error("$", null, root, "must be a JSON object with 'tables' and 'rows'");
        }
        checkFields(root, "$", ROOT_FIELDS);
        String description = root.has("source") ? text(root, "$", "source", true) : "";

        JsonNode tablesNode = array(root, "$", "tables");
        Map<String, CatalogTable> tables = new LinkedHashMap<>();
        for (int i = 0; i < tablesNode.size(); i++) {
            String path = "$.tables[" + i + "]";
            JsonNode t = object(tablesNode.get(i), path, "tables");
            checkFields(t, path, TABLE_FIELDS);
            String number = text(t, path, "table", false);
            if (tables.containsKey(number)) {
                throw error(path + ".table", "table", t.get("table"), "duplicates an earlier table");
            }
            String heading = text(t, path, "heading", false);
            Ability ability = ability(t, path);
            String caption = text(t, path, "caption", false);
            tables.put(number, new CatalogTable(number, heading, ability, caption));
        }

        JsonNode rowsNode = array(root, "$", "rows");
        List<CatalogEntry> entries = new ArrayList<>();
        for (int i = 0; i < rowsNode.size(); i++) {
            String path = "$.rows[" + i + "]";
            JsonNode r = object(rowsNode.get(i), path, "rows");
            checkFields(r, path, ROW_FIELDS);
            String number = text(r, path, "table", false);
            CatalogTable table = tables.get(number);
            if (table == null) {
                throw error(path + ".table", "table", r.get("table"),
                        "names a table not declared in $.tables " + tables.keySet());
            }
            Ability ability = ability(r, path);
            if (ability != table.ability()) {
                throw error(path + ".ability", "ability", r.get("ability"),
                        "must be the ability of table " + number + " (" + table.ability().thesisName() + ")");
            }
            int substage = substage(r, path);
            String activity = text(r, path, "activity", false);
            String expected = text(r, path, "expectedResult", false);
            String comments = text(r, path, "comments", true);
            List<String> sensors = sensors(r, path);
            entries.add(new CatalogEntry(number, ability, substage, activity, expected, comments, sensors));
        }
        if (entries.isEmpty()) {
            throw error("$.rows", "rows", rowsNode, "must hold at least one row");
        }
        return new Content(description, List.copyOf(tables.values()), List.copyOf(entries));
    }

    private void checkFields(JsonNode node, String path, Set<String> allowed) {
        for (Iterator<String> it = node.fieldNames(); it.hasNext();) {
            String name = it.next();
            if (!allowed.contains(name)) {
                throw error(path + "." + name, name, node.get(name),
                        "is not a known field (expected one of " + new java.util.TreeSet<>(allowed) + ")");
            }
        }
    }

    private JsonNode array(JsonNode parent, String path, String field) {
        JsonNode n = parent.get(field);
        if (n == null || !n.isArray()) {
            throw error(path + "." + field, field, n, "must be a JSON array");
        }
        return n;
    }

    private JsonNode object(JsonNode n, String path, String field) {
        if (n == null || !n.isObject()) {
            throw error(path, field, n, "must be a JSON object");
        }
        return n;
    }

    private String text(JsonNode parent, String path, String field, boolean mayBeBlank) {
        JsonNode n = parent.get(field);
        if (n == null || !n.isTextual()) {
            throw error(path + "." + field, field, n, "must be a string");
        }
        if (!mayBeBlank && n.asText().isBlank()) {
            throw error(path + "." + field, field, n, "must not be blank");
        }
        return n.asText();
    }

    private Ability ability(JsonNode parent, String path) {
        JsonNode n = parent.get("ability");
        Optional<Ability> a = n != null && n.isTextual() ? Ability.lookup(n.asText()) : Optional.empty();
        return a.orElseThrow(() -> error(path + ".ability", "ability", n,
                "must name a known ability: " + Ability.knownNames()));
    }

    private int substage(JsonNode parent, String path) {
        JsonNode n = parent.get("substage");
        if (n == null || !n.isIntegralNumber() || !n.canConvertToInt()
                || n.asInt() < CatalogEntry.MIN_SUBSTAGE || n.asInt() > CatalogEntry.MAX_SUBSTAGE) {
            throw error(path + ".substage", "substage", n, "must be an integer in "
                    + CatalogEntry.MIN_SUBSTAGE + ".." + CatalogEntry.MAX_SUBSTAGE);
        }
        return n.asInt();
    }

    private List<String> sensors(JsonNode parent, String path) {
        JsonNode n = parent.get("sensors");
        if (n == null || !n.isArray() || n.isEmpty()) {
            throw error(path + ".sensors", "sensors", n, "must be a non-empty array of sensor names");
        }
        List<String> out = new ArrayList<>();
        Set<String> seen = new HashSet<>();
        for (int j = 0; j < n.size(); j++) {
            JsonNode s = n.get(j);
            String p = path + ".sensors[" + j + "]";
            if (!s.isTextual() || s.asText().isBlank()) {
                throw error(p, "sensors", s, "must be a non-blank sensor name");
            }
            if (!seen.add(Names.key(s.asText()))) {
                throw error(p, "sensors", s, "repeats a sensor of the same row");
            }
            out.add(s.asText());
        }
        return out;
    }

    private CatalogFormatException error(String path, String field, JsonNode value, String problem) {
        String v = value == null || value.isMissingNode() ? "<missing>" : abbreviate(value.toString());
        return new CatalogFormatException(source, path, field, v, problem, null);
    }

    private static String abbreviate(String s) {
        return s.length() <= 80 ? s : s.substring(0, 77) + "...";
    }
}

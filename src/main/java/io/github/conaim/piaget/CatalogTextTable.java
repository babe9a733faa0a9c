package io.github.conaim.piaget;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Function;

/**
 * Renders catalog rows as a plain-text table with word-wrapped columns, for terminals.
 */
public final class CatalogTextTable {

    private record Column(String title, int width, Function<CatalogEntry, String> value) {
    }

    private static final List<Column> COLUMNS = List.of(
            new Column("Table", 5, CatalogEntry::table),
            new Column("Ability", 20, e -> e.ability().thesisName()),
            new Column("Sub", 3, e -> Integer.toString(e.substage())),
            new Column("Activity", 30, CatalogEntry::activity),
            new Column("Expected result", 30, CatalogEntry::expectedResult),
            new Column("Comments", 32, CatalogEntry::comments),
            new Column("Sensors", 16, e -> String.join(", ", e.sensors())));

    private static final String SEPARATOR = " | ";

    private CatalogTextTable() {
    }

    /** @return the width in characters of every line {@link #render} produces */
    public static int lineWidth() {
        int w = 0;
        for (Column c : COLUMNS) {
            w += c.width();
        }
        return w + SEPARATOR.length() * (COLUMNS.size() - 1);
    }

    /**
     * @param rows the rows to show
     * @return the table: a header, a rule, then each row with its cells wrapped to the column
     *         widths and a blank-celled rule between rows; lines end with '\n'
     */
    public static String render(List<CatalogEntry> rows) {
        StringBuilder sb = new StringBuilder();
        List<List<String>> header = new ArrayList<>();
        for (Column c : COLUMNS) {
            header.add(List.of(c.title()));
        }
        appendRow(sb, header);
        appendRule(sb);
        for (int i = 0; i < rows.size(); i++) {
            if (i > 0) {
                appendRule(sb);
            }
            List<List<String>> cells = new ArrayList<>();
            for (Column c : COLUMNS) {
                cells.add(wrap(c.value().apply(rows.get(i)), c.width()));
            }
            appendRow(sb, cells);
        }
        return sb.toString();
    }

    private static void appendRule(StringBuilder sb) {
        for (int i = 0; i < COLUMNS.size(); i++) {
            if (i > 0) {
                sb.append("-+-");
            }
            sb.append("-".repeat(COLUMNS.get(i).width()));
        }
        sb.append('\n');
    }

    private static void appendRow(StringBuilder sb, List<List<String>> cells) {
        int height = 1;
        for (List<String> c : cells) {
            height = Math.max(height, c.size());
        }
        for (int line = 0; line < height; line++) {
            StringBuilder l = new StringBuilder();
            for (int i = 0; i < COLUMNS.size(); i++) {
                if (i > 0) {
                    l.append(SEPARATOR);
                }
                List<String> c = cells.get(i);
                String text = line < c.size() ? c.get(line) : "";
                l.append(text).append(" ".repeat(COLUMNS.get(i).width() - text.length()));
            }
            sb.append(l.toString().stripTrailing()).append('\n');
        }
    }

    /**
     * Greedy word wrap; a word longer than the width is cut.
     *
     * @param text  the text
     * @param width the column width, at least 1
     * @return the lines, at least one, each at most {@code width} characters
     */
    static List<String> wrap(String text, int width) {
        List<String> lines = new ArrayList<>();
        StringBuilder cur = new StringBuilder();
        for (String word : text.trim().split("\\s+")) {
            if (word.isEmpty()) {
                continue;
            }
            while (word.length() > width) {
                if (cur.length() > 0) {
                    lines.add(cur.toString());
                    cur.setLength(0);
                }
                lines.add(word.substring(0, width));
                word = word.substring(width);
            }
            if (cur.length() == 0) {
                cur.append(word);
            } else if (cur.length() + 1 + word.length() <= width) {
                cur.append(' ').append(word);
            } else {
                lines.add(cur.toString());
                cur.setLength(0);
                cur.append(word);
            }
        }
        if (cur.length() > 0 || lines.isEmpty()) {
            lines.add(cur.toString());
        }
        return lines;
    }
}

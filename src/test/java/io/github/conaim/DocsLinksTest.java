package io.github.conaim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/**
 * Every relative link of the README and of the Markdown documents under {@code docs/} resolves (to a
 * file or a folder, and to a heading of a Markdown target when it names one), and every Markdown
 * document under {@code docs/} is linked from the README or from another document.
 */
class DocsLinksTest {

    /** An inline link or image, {@code [text](target)} or {@code [text](target "title")}. */
    private static final Pattern LINK = Pattern.compile("\\]\\(\\s*<?([^)\\s>]+)>?(?:\\s+\"[^\"]*\")?\\s*\\)");
    private static final Pattern CODE_SPAN = Pattern.compile("``[^`]*+``|`[^`]*+`");
    private static final Pattern HEADING = Pattern.compile("^#{1,6}\\s+(.*?)\\s*#*\\s*$", Pattern.MULTILINE);

    static List<Path> documents() throws IOException {
        List<Path> docs = new ArrayList<>(List.of(Path.of("README.md")));
        try (Stream<Path> s = Files.walk(Path.of("docs"))) {
            s.filter(p -> p.toString().endsWith(".md")).sorted().forEach(docs::add);
        }
        return docs;
    }

    /** The document's text without fenced blocks and code spans, where a bracket is not a link. */
    static String prose(String markdown) {
        return CODE_SPAN.matcher(outsideFences(markdown)).replaceAll("");
    }

    /** The lines outside fenced code blocks. */
    static String outsideFences(String markdown) {
        StringBuilder out = new StringBuilder();
        String fence = null;
        for (String line : markdown.split("\n", -1)) {
            String s = line.strip();
            if (fence == null && (s.startsWith("```") || s.startsWith("~~~"))) {
                fence = s.substring(0, 3);
            } else if (fence != null && s.startsWith(fence)) {
                fence = null;
            } else if (fence == null) {
                out.append(line).append('\n');
            }
        }
        return out.toString();
    }

    /** The relative link targets of a document, as written. */
    static List<String> relativeLinks(String markdown) {
        List<String> targets = new ArrayList<>();
        Matcher m = LINK.matcher(prose(markdown));
        while (m.find()) {
            String t = m.group(1);
            if (!t.matches("^[a-zA-Z][a-zA-Z0-9+.-]*:.*") && !t.startsWith("//")) {
                targets.add(t);
            }
        }
        return targets;
    }

    /** GitHub's anchor of a heading: lower case, punctuation dropped, spaces as hyphens. */
    static String anchor(String heading) {
        String text = heading.replaceAll("`", "").replaceAll("\\[([^\\]]*)\\]\\([^)]*\\)", "$1");
        return text.toLowerCase(Locale.ROOT).replaceAll("[^\\p{L}\\p{N} _-]", "").replace(' ', '-');
    }

    static Set<String> anchors(String markdown) {
        Set<String> anchors = new HashSet<>();
        Matcher m = HEADING.matcher(outsideFences(markdown));
        List<String> seen = new ArrayList<>();
        while (m.find()) {
            String a = anchor(m.group(1));
            long before = seen.stream().filter(a::equals).count();
            seen.add(a);
            anchors.add(before == 0 ? a : a + "-" + before);
        }
        return anchors;
    }

    @Test
    void theAnchorOfAHeadingIsGitHubs() {
        assertEquals("the-vector-environment-on-1-and-on-2-threads", anchor("The vector environment on 1 and on 2 threads"));
        assertEquals("what-the-thesiss-code-did", anchor("What the thesis's code did"));
        assertEquals("figures-measured-with-the-commands-shown", anchor("Figures, measured with the commands shown"));
        assertEquals("exp01exp06-the-run", anchor("EXP01–EXP06: the `run`"));
        assertEquals(Set.of("a", "a-1"), anchors("# A\n\n## A\n"));
    }

    @Test
    void linksInCodeAreNotLinks() {
        assertEquals(List.of("b.md", "d.md#x"),
                relativeLinks("[a](https://x.org) [b](b.md) `[c](c.md)`\n```\n[e](e.md)\n```\n![d](d.md#x) [m](mailto:a@b)"));
    }

    @Test
    void everyRelativeLinkResolves() throws IOException {
        List<String> broken = new ArrayList<>();
        for (Path doc : documents()) {
            for (String target : relativeLinks(Files.readString(doc))) {
                int hash = target.indexOf('#');
                String file = hash < 0 ? target : target.substring(0, hash);
                String fragment = hash < 0 ? null : target.substring(hash + 1);
                Path resolved = file.isEmpty() ? doc : doc.resolveSibling(file).normalize();
                if (!Files.exists(resolved)) {
                    broken.add(doc + ": " + target + " (no " + resolved + ")");
                } else if (fragment != null && !fragment.isEmpty() && resolved.toString().endsWith(".md")
                        && !anchors(Files.readString(resolved)).contains(fragment)) {
                    broken.add(doc + ": " + target + " (no heading #" + fragment + " in " + resolved + ")");
                }
            }
        }
        assertTrue(broken.isEmpty(), broken.size() + " broken links:\n" + String.join("\n", broken));
    }

    @Test
    void everyDocumentUnderDocsIsLinkedFromAnother() throws IOException {
        Set<Path> linked = new HashSet<>();
        List<Path> docs = documents();
        for (Path doc : docs) {
            for (String target : relativeLinks(Files.readString(doc))) {
                String file = target.replaceAll("#.*", "");
                Path resolved = file.isEmpty() ? doc : doc.resolveSibling(file).normalize();
                if (!resolved.equals(doc.normalize())) {
                    linked.add(resolved);
                }
            }
        }
        Set<String> orphans = docs.stream().filter(d -> d.startsWith("docs")).filter(d -> !linked.contains(d.normalize()))
                .map(Path::toString).collect(Collectors.toCollection(TreeSet::new));
        assertTrue(orphans.isEmpty(), "documents nothing links to (link them from docs/index.md):\n"
                + String.join("\n", orphans));
    }
}

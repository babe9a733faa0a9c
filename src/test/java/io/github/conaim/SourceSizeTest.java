package io.github.conaim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/**
 * Size limits on the sources under src/main/java, so that a class or a method stays readable in
 * one sitting:
 * <ul>
 *   <li>a file has at most {@value #MAX_FILE_LINES} lines;</li>
 *   <li>a method or constructor has at most {@value #MAX_METHOD_LINES} lines, counted from the line
 *       of its body's opening brace to the line of its closing brace, both included.</li>
 * </ul>
 * Methods are found by a brace-matching scan of the code with comments, strings and character
 * literals blanked: an opening brace is a method's body when the code before it (back to the
 * previous {@code ;}, <code>{</code> or <code>}</code>) ends with a parameter list's {@code )},
 * optionally followed by a {@code throws} clause, and is not a control statement ({@code if},
 * {@code for}, {@code while}, {@code switch}, {@code catch}, {@code synchronized}, {@code try}), a
 * lambda, an anonymous class ({@code new X(...) {}), a record header or an enum constant's body.
 * A compact record constructor is not measured. Lambdas and local classes count towards the method
 * that holds them.
 *
 * <p><b>Exemption.</b> A file is exempt from both limits when a comment before its
 * {@code package} line contains {@value #EXEMPTION} followed by the reason (at least
 * {@value #MIN_REASON} characters), e.g. that it mirrors an external API one to one.
 */
class SourceSizeTest {

    static final int MAX_FILE_LINES = 600;
    static final int MAX_METHOD_LINES = 80;
    static final String EXEMPTION = "size-limit exemption:";
    static final int MIN_REASON = 30;

    private static final Path SOURCES = Paths.get("src", "main", "java");

    @Test
    void noFileOrMethodOfTheLibraryIsTooLong() throws IOException {
        List<String> violations = new ArrayList<>();
        int scanned = 0;
        try (Stream<Path> files = Files.walk(SOURCES)) {
            for (Path file : (Iterable<Path>) files.filter(p -> p.toString().endsWith(".java")).sorted()::iterator) {
                scanned++;
                String source = read(file);
                if (exemption(source) != null) {
                    continue;
                }
                for (String v : violations(source)) {
                    violations.add(file + ": " + v);
                }
            }
        }
        assertTrue(scanned > 100, "found only " + scanned + " source files under " + SOURCES.toAbsolutePath());
        assertEquals(List.of(), violations, "size limits (see SourceSizeTest's javadoc; a file that must stay"
                + " longer says why in a '" + EXEMPTION + "' comment before its package line)");
    }

    @Test
    void everyExemptionGivesAReason() throws IOException {
        List<String> bare = new ArrayList<>();
        try (Stream<Path> files = Files.walk(SOURCES)) {
            for (Path file : (Iterable<Path>) files.filter(p -> p.toString().endsWith(".java"))::iterator) {
                String source = read(file);
                String reason = exemption(source);
                if (reason != null && reason.length() < MIN_REASON) {
                    bare.add(file + ": '" + reason + "'");
                }
                if (reason == null && source.contains(EXEMPTION)) {
                    bare.add(file + ": the exemption is not before the package line");
                }
            }
        }
        assertEquals(List.of(), bare, "exemptions without a reason");
    }

    /** @return the reason of the file's exemption, or null when it has none */
    static String exemption(String source) {
        Matcher pkg = Pattern.compile("(?m)^\\s*package\\s").matcher(source);
        String header = pkg.find() ? source.substring(0, pkg.start()) : "";
        int at = header.indexOf(EXEMPTION);
        if (at < 0) {
            return null;
        }
        String rest = header.substring(at + EXEMPTION.length());
        int end = rest.indexOf("*/");
        rest = end < 0 ? rest : rest.substring(0, end);
        return rest.replaceAll("(?m)^\\s*(\\*|//)", " ").replaceAll("\\s+", " ").trim();
    }

    /** @return what in a source breaks the limits, one line each */
    static List<String> violations(String source) {
        List<String> out = new ArrayList<>();
        long lines = source.lines().count();
        if (lines > MAX_FILE_LINES) {
            out.add(lines + " lines (at most " + MAX_FILE_LINES + ")");
        }
        for (Method m : methods(source)) {
            if (m.lines() > MAX_METHOD_LINES) {
                out.add("the method at line " + m.line + ", " + m.header + ", has " + m.lines() + " lines (at most "
                        + MAX_METHOD_LINES + ")");
            }
        }
        return out;
    }

    /** A method's body: its declaration (shortened), the lines of its braces (1-based). */
    record Method(String header, int line, int endLine) {
        int lines() {
            return endLine - line + 1;
        }
    }

    private static final Pattern PARAMETERS_END = Pattern.compile("\\)\\s*(throws\\s+[\\w.,\\s<>]+)?$");
    private static final Pattern CONTROL = Pattern.compile("(?s).*\\b(if|for|while|switch|catch|synchronized|try)\\s*$");
    private static final Pattern TYPE_HEADER = Pattern.compile("(?:^|[^\\w])(record|class|interface|enum)\\s");

    /** @return the methods and constructors of a source, in order of their closing braces */
    static List<Method> methods(String source) {
        String code = blankCommentsAndStrings(source);
        List<Method> out = new ArrayList<>();
        List<int[]> open = new ArrayList<>(); // {offset of the brace, 1 if a method}
        List<String> headers = new ArrayList<>();
        int statementStart = 0;
        for (int i = 0; i < code.length(); i++) {
            char c = code.charAt(i);
            if (c == '{') {
                String head = code.substring(statementStart, i).trim();
                boolean method = isMethodHeader(head);
                open.add(new int[] {i, method ? 1 : 0});
                headers.add(head.replaceAll("\\s+", " "));
                statementStart = i + 1;
            } else if (c == '}') {
                if (!open.isEmpty()) {
                    int[] o = open.remove(open.size() - 1);
                    String head = headers.remove(headers.size() - 1);
                    if (o[1] == 1) {
                        String shown = head.length() > 70 ? head.substring(0, 70) + "…" : head;
                        out.add(new Method(shown, lineOf(code, o[0]), lineOf(code, i)));
                    }
                }
                statementStart = i + 1;
            } else if (c == ';') {
                statementStart = i + 1;
            }
        }
        return out;
    }

    static boolean isMethodHeader(String head) {
        if (!PARAMETERS_END.matcher(head).find() || head.contains("->") || head.indexOf('(') < 0) {
            return false;
        }
        String beforeParameters = head.substring(0, head.indexOf('('));
        if (CONTROL.matcher(beforeParameters).matches()) {
            return false;
        }
        if (beforeParameters.matches("(?s).*(^|[^\\w])new\\s.*") || TYPE_HEADER.matcher(beforeParameters).find()) {
            return false;
        }
        // an enum constant with a body, FOO(1) {: a bare name before the arguments, no type or modifier
        return !beforeParameters.trim().matches("(?s)(@\\w+(\\([^)]*\\))?\\s+)*[A-Z][A-Z0-9_]*");
    }

    /** Blanks comments, strings, text blocks and character literals, keeping every newline. */
    private static String blankCommentsAndStrings(String s) {
        StringBuilder out = new StringBuilder(s.length());
        int i = 0;
        int n = s.length();
        while (i < n) {
            if (s.startsWith("/*", i) || s.startsWith("\"\"\"", i)) {
                String close = s.startsWith("/*", i) ? "*/" : "\"\"\"";
                int end = s.indexOf(close, i + close.length());
                end = end < 0 ? n : end + close.length();
                for (int j = i; j < end; j++) {
                    out.append(s.charAt(j) == '\n' ? '\n' : ' ');
                }
                i = end;
            } else if (s.startsWith("//", i)) {
                int end = s.indexOf('\n', i);
                i = end < 0 ? n : end;
            } else if (s.charAt(i) == '"' || s.charAt(i) == '\'') {
                char q = s.charAt(i);
                int j = i + 1;
                while (j < n && s.charAt(j) != q && s.charAt(j) != '\n') {
                    j += s.charAt(j) == '\\' ? 2 : 1;
                }
                out.append(q).append(q);
                i = Math.min(n, j + 1);
            } else {
                out.append(s.charAt(i));
                i++;
            }
        }
        return out.toString();
    }

    private static int lineOf(String code, int offset) {
        int line = 1;
        for (int i = 0; i < offset; i++) {
            if (code.charAt(i) == '\n') {
                line++;
            }
        }
        return line;
    }

    private static String read(Path file) {
        try {
            return Files.readString(file, StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    // ---------------------------------------------------------------- the scanner itself

    @Test
    void theScannerMeasuresMethodsAndConstructorsOnly() {
        String src = "package p;\n"                                  // 1
                + "/** a {brace} in a comment */\n"                  // 2
                + "record R(int a) {\n"                              // 3
                + "    R {\n"                                        // 4
                + "        if (a < 0) { throw new X(\"}\"); }\n"     // 5
                + "    }\n"                                          // 6
                + "    static int f(int x) throws IOException {\n"   // 7
                + "        Runnable r = () -> { };\n"                // 8
                + "        Object o = new Object() {\n"              // 9
                + "            public String toString() { return \"{\"; }\n" // 10
                + "        };\n"                                     // 11
                + "        for (int i = 0; i < x; i++) {\n"          // 12
                + "        }\n"                                      // 13
                + "        return '}';\n"                            // 14
                + "    }\n"                                          // 15
                + "    enum Kind { A(1) { }, B(2); Kind(int v) { } }\n" // 16
                + "}\n";
        List<Method> m = methods(src);
        assertEquals(List.of(10, 7, 16), m.stream().map(Method::line).toList(), m.toString());
        assertEquals(9, m.get(1).lines(), "f: lines 7 to 15");
        assertEquals(1, m.get(0).lines());
    }

    @Test
    void anExemptionIsACommentBeforeThePackageLine() {
        assertEquals("mirrors CST 1.6's Codelet API one to one",
                exemption("/*\n * size-limit exemption: mirrors CST 1.6's Codelet API\n * one to one\n */\npackage x;\n"));
        assertEquals(null, exemption("package x;\n// size-limit exemption: too late\nclass A { }\n"));
        assertEquals(null, exemption("package x;\nclass A { }\n"));
    }
}

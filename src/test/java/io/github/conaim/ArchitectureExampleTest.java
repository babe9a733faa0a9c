package io.github.conaim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.core.Mind;
import java.io.ByteArrayOutputStream;
import java.io.File;
import java.io.PrintStream;
import java.lang.reflect.Method;
import java.net.URL;
import java.net.URLClassLoader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.tools.JavaCompiler;
import javax.tools.ToolProvider;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The example of docs/architecture.md, extracted verbatim from its {@code ```java} block: a custom
 * body and a custom reward running EXP02's mind compile against the library alone and run.
 */
class ArchitectureExampleTest {

    private static final Pattern JAVA_BLOCK = Pattern.compile("```java\\n(.*?)```", Pattern.DOTALL);
    private static final Pattern LINE = Pattern.compile("episode (\\d): (\\d+) actions, reward -?\\d+\\.\\d, (collided|no collision)");

    @TempDir
    Path classes;

    @Test
    void theCustomBodyAndRewardRunEpisodesOfExp02sMind() throws Exception {
        String doc = Files.readString(Path.of("docs", "architecture.md"));
        Matcher m = JAVA_BLOCK.matcher(doc);
        List<String> examples = new ArrayList<>();
        while (m.find()) {
            if (m.group(1).contains("public class PointRobotInASquare")) {
                examples.add(m.group(1));
            }
        }
        assertEquals(1, examples.size(), "docs/architecture.md has one java block of the example");
        String code = examples.get(0);
        assertTrue(code.contains("implements SimulatedBody") && code.contains("new StateEncoder()") && code.contains("LearningAgent.builder(spec, body)") && code.contains(".behaviour(")
                && code.contains("Episode.run("), code);
        Path src = Files.createDirectories(classes.resolve("src")).resolve("PointRobotInASquare.java");
        Files.writeString(src, code);
        List<String> args = new ArrayList<>(List.of("-d", classes.toString(), "-classpath", libraryClasspath(),
                "-Xlint:all", "-Werror", "--release", "17", src.toString()));
        JavaCompiler javac = ToolProvider.getSystemJavaCompiler();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        assertEquals(0, javac.run(null, null, err, args.toArray(new String[0])),
                "the example does not compile:\n" + err.toString(StandardCharsets.UTF_8));

        String first = run();
        List<String> lines = first.lines().toList();
        assertEquals(3, lines.size(), first);
        for (int i = 0; i < 3; i++) {
            Matcher l = LINE.matcher(lines.get(i));
            assertTrue(l.matches(), lines.get(i));
            assertEquals(String.valueOf(i), l.group(1));
            int actions = Integer.parseInt(l.group(2));
            assertTrue(actions >= 1 && actions <= 300, lines.get(i));
        }
        assertEquals(first, run(), "the example is deterministic");
        assertTrue(doc.contains("e.g. `" + lines.get(0) + "`"), "the doc quotes the example's first line: " + lines.get(0));
    }

    private String run() throws Exception {
        PrintStream saved = System.out;
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try (URLClassLoader loader = new URLClassLoader(new URL[] {classes.toUri().toURL()},
                ArchitectureExampleTest.class.getClassLoader())) {
            Method main = loader.loadClass("PointRobotInASquare").getMethod("main", String[].class);
            System.setOut(new PrintStream(out, true, StandardCharsets.UTF_8));
            main.invoke(null, (Object) new String[0]);
        } finally {
            System.setOut(saved);
        }
        return out.toString(StandardCharsets.UTF_8).trim();
    }

    /** Only the library's classes and its required dependencies. */
    private static String libraryClasspath() throws Exception {
        List<String> entries = new ArrayList<>();
        for (Class<?> c : new Class<?>[] {Mind.class, org.dyn4j.world.World.class,
            com.fasterxml.jackson.databind.ObjectMapper.class, com.fasterxml.jackson.core.JsonFactory.class,
            com.fasterxml.jackson.annotation.JsonProperty.class, org.slf4j.Logger.class}) {
            entries.add(Path.of(c.getProtectionDomain().getCodeSource().getLocation().toURI()).toString());
        }
        return String.join(File.pathSeparator, entries);
    }
}

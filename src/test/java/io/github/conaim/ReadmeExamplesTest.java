package io.github.conaim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import io.github.conaim.core.Mind;
import java.io.ByteArrayOutputStream;
import java.io.File;
import java.io.IOException;
import java.io.PrintStream;
import java.lang.reflect.Method;
import java.net.URISyntaxException;
import java.net.URL;
import java.net.URLClassLoader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.tools.JavaCompiler;
import javax.tools.ToolProvider;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The Java code of the README and of the tutorial ({@code docs/guide/tutorial.md}), extracted
 * verbatim from their {@code ```java} blocks, compiles against the library alone and, run, prints
 * what the document says it does. The README stays short: its length and where its two commands
 * stand are checked here too.
 */
class ReadmeExamplesTest {

    private static final Pattern JAVA_BLOCK = Pattern.compile("```java\\n(.*?)```", Pattern.DOTALL);
    private static final Pattern CLASS_NAME = Pattern.compile("public\\s+(?:final\\s+)?class\\s+(\\w+)");

    @TempDir
    static Path classes;

    static final Path README = Path.of("README.md");
    static final Path TUTORIAL = Path.of("docs", "guide", "tutorial.md");

    /** The Java blocks of the README, then of the tutorial, by class name, in order. */
    private static final Map<String, String> EXAMPLES = new LinkedHashMap<>();

    /** The document each example is in. */
    private static final Map<String, Path> SOURCE = new LinkedHashMap<>();

    @BeforeAll
    static void compileTheReadmesJavaBlocks() throws IOException, URISyntaxException {
        Path sources = Files.createDirectories(classes.resolve("src"));
        List<String> args = new ArrayList<>(List.of("-d", classes.toString(), "-classpath", libraryClasspath(),
                "-Xlint:all", "-Werror", "--release", "17"));
        for (Path doc : List.of(README, TUTORIAL)) {
            Matcher m = JAVA_BLOCK.matcher(Files.readString(doc));
            while (m.find()) {
                String code = m.group(1);
                Matcher c = CLASS_NAME.matcher(code);
                assertTrue(c.find(), "every java block of " + doc + " is a whole class with its imports:\n" + code);
                assertEquals(null, EXAMPLES.put(c.group(1), code), "two examples named " + c.group(1));
                SOURCE.put(c.group(1), doc);
                Path file = sources.resolve(c.group(1) + ".java");
                Files.writeString(file, code);
                args.add(file.toString());
            }
        }
        assertEquals(List.of("MakeByName", "TwoCodelets", "AttentionOnThePioneer", "OwnLearner", "VectorLearner"),
                List.copyOf(EXAMPLES.keySet()));
        JavaCompiler javac = ToolProvider.getSystemJavaCompiler();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int rc = javac.run(null, null, err, args.toArray(new String[0]));
        assertEquals(0, rc, "the README's and the tutorial's java blocks do not compile:\n" + err.toString(StandardCharsets.UTF_8));
    }

    /** Only the library's classes and its required dependencies: what a user who depends on it has. */
    private static String libraryClasspath() throws URISyntaxException {
        List<String> entries = new ArrayList<>();
        for (Class<?> c : new Class<?>[] {Mind.class, org.dyn4j.world.World.class,
            com.fasterxml.jackson.databind.ObjectMapper.class, com.fasterxml.jackson.core.JsonFactory.class,
            com.fasterxml.jackson.annotation.JsonProperty.class, org.slf4j.Logger.class}) {
            entries.add(Path.of(c.getProtectionDomain().getCodeSource().getLocation().toURI()).toString());
        }
        return String.join(File.pathSeparator, entries);
    }

    private static String run(String className) throws Exception {
        PrintStream saved = System.out;
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try (URLClassLoader loader = new URLClassLoader(new URL[] {classes.toUri().toURL()},
                ReadmeExamplesTest.class.getClassLoader())) {
            Method main = loader.loadClass(className).getMethod("main", String[].class);
            System.setOut(new PrintStream(out, true, StandardCharsets.UTF_8));
            main.invoke(null, (Object) new String[0]);
        } finally {
            System.setOut(saved);
        }
        return out.toString(StandardCharsets.UTF_8).trim();
    }

    @Test
    void theTwoCodeletMindCountsAndDoublesOnTheSimulatedClock() throws Exception {
        assertTrue(EXAMPLES.get("TwoCodelets").contains("// deterministic: TWICE is 20, at t = 900 ms"));
        assertEquals("TWICE = 20 at t = 900 ms", run("TwoCodelets"));
    }

    @Test
    void theAttentionPathwayFindsAWinnerInTheValidationScene() throws Exception {
        String code = EXAMPLES.get("AttentionOnThePioneer");
        assertTrue(code.indexOf("mind.step();") < code.indexOf("body.step();"), "the mind steps first, then the body");
        String out = run("AttentionOnThePioneer");
        Matcher m = Pattern.compile("winner (-?\\d+), salience .*").matcher(out);
        assertTrue(m.matches(), out);
        int winner = Integer.parseInt(m.group(1));
        assertTrue(winner >= 0 && winner < 8, "winner " + winner);
    }

    @Test
    void aLearnerOfOnesOwnLearnsThroughTheEnvironmentToStayClearOfTheWalls() throws Exception {
        String out = run("OwnLearner");
        Matcher m = Pattern.compile("actions per episode: first 50 (\\d+), last 50 (\\d+) \\(of 300\\)").matcher(out);
        assertTrue(m.matches(), out);
        int first = Integer.parseInt(m.group(1));
        int last = Integer.parseInt(m.group(2));
        assertTrue(last > 2 * first, "the learner survives longer after training: " + out);
        assertEquals(out, run("OwnLearner"), "the environment is deterministic");
        assertQuoted("OwnLearner", out);
    }

    @Test
    void aLearnerOfOnesOwnLearnsOnTheVectorEnvironment() throws Exception {
        String code = EXAMPLES.get("VectorLearner");
        assertTrue(code.contains("VectorEnvironment.of(4, 2,"), "four environments on two threads");
        String out = run("VectorLearner");
        Matcher m = Pattern.compile("(\\d+) episodes, actions per episode: first 50 (\\d+), last 50 (\\d+) \\(of 300\\)")
                .matcher(out);
        assertTrue(m.matches(), out);
        assertTrue(Integer.parseInt(m.group(1)) >= 400, out);
        int first = Integer.parseInt(m.group(2));
        int last = Integer.parseInt(m.group(3));
        assertTrue(last > 2 * first, "the learner survives longer after training: " + out);
        assertEquals(out, run("VectorLearner"), "the vector environment is deterministic");
        assertQuoted("VectorLearner", out);
    }

    @Test
    void anEnvironmentMadeByNameRunsWrappedRandomEpisodes() throws Exception {
        String code = EXAMPLES.get("MakeByName");
        assertTrue(code.contains("Environments.make(\"EXP02-focus\")"), "the example makes the environment by name");
        String out = run("MakeByName");
        Matcher m = Pattern.compile("EXP02-focus: 5 random episodes, mean return -?\\d+\\.\\d, mean length (\\d+\\.\\d)"
                + " \\(of 200\\)").matcher(out);
        assertTrue(m.matches(), out);
        double length = Double.parseDouble(m.group(1));
        assertTrue(length >= 1 && length <= 200, out);
        assertEquals(out, run("MakeByName"), "the same seeds give the same episodes");
        assertQuoted("MakeByName", out);
    }

    /** The document that holds the example quotes what it prints, word for word. */
    private static void assertQuoted(String className, String out) throws IOException {
        Path doc = SOURCE.get(className);
        assertTrue(Files.readString(doc).contains("It prints `" + out + "`"), doc + " quotes what " + className
                + " prints: " + out);
    }

    @Test
    void theDependencySnippetCarriesTheCompilerSettingsAConsumerNeeds() throws IOException {
        String readme = Files.readString(README);
        String consumer = Files.readString(Path.of("src/it/consumer/pom.xml"));
        for (String setting : List.of("<maven.compiler.release>17</maven.compiler.release>",
                "<artifactId>maven-compiler-plugin</artifactId>\n      <version>3.13.0</version>")) {
            assertTrue(readme.contains(setting), "the README's snippet has " + setting);
            assertTrue(consumer.contains(setting.replace("\n      ", "\n        ")),
                    "the consumer project, which CI builds, has " + setting);
        }
    }

    @Test
    void theReadmeShowsTheTwoCommands() throws IOException {
        String readme = Files.readString(README);
        assertTrue(readme.contains("mvn -B install -DskipTests"));
        assertTrue(readme.contains("<artifactId>conaim-cst</artifactId>"));
        List<String> lines = Files.readAllLines(README);
        assertTrue(lines.size() <= 150, "the README is at most 150 lines, not " + lines.size());
        String first40 = String.join("\n", lines.subList(0, Math.min(40, lines.size())));
        for (String command : List.of("mvn test", "scripts/conaim reproduce", "mvn -B install")) {
            assertTrue(first40.contains(command), "the README's first 40 lines show " + command);
        }
    }

    @Test
    void theReadmeQuotesNoMeasuredFigure() throws IOException {
        // test counts and timings live in docs/performance.md, where each names its command
        String readme = Files.readString(README);
        Matcher m = Pattern.compile("\\b\\d+ tests\\b|\\b\\d+(\\.\\d+)? ?(s|ms|min|k cycles/s)\\b").matcher(readme);
        if (m.find()) {
            fail("the README quotes a measured figure, '" + m.group() + "': it belongs in docs/performance.md");
        }
    }
}

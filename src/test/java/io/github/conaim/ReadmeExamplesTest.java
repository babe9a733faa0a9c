package io.github.conaim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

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
 * The README's Java code, extracted verbatim from its {@code ```java} blocks, compiles against the
 * library alone and, run, prints what the README says it does.
 */
class ReadmeExamplesTest {

    private static final Pattern JAVA_BLOCK = Pattern.compile("```java\\n(.*?)```", Pattern.DOTALL);
    private static final Pattern CLASS_NAME = Pattern.compile("public\\s+(?:final\\s+)?class\\s+(\\w+)");

    @TempDir
    static Path classes;

    /** The README's Java blocks by class name, in order. */
    private static final Map<String, String> EXAMPLES = new LinkedHashMap<>();

    @BeforeAll
    static void compileTheReadmesJavaBlocks() throws IOException, URISyntaxException {
        String readme = Files.readString(Path.of("README.md"));
        Matcher m = JAVA_BLOCK.matcher(readme);
        Path sources = Files.createDirectories(classes.resolve("src"));
        List<String> args = new ArrayList<>(List.of("-d", classes.toString(), "-classpath", libraryClasspath(),
                "-Xlint:all", "-Werror", "--release", "17"));
        while (m.find()) {
            String code = m.group(1);
            Matcher c = CLASS_NAME.matcher(code);
            assertTrue(c.find(), "every java block of the README is a whole class with its imports:\n" + code);
            EXAMPLES.put(c.group(1), code);
            Path file = sources.resolve(c.group(1) + ".java");
            Files.writeString(file, code);
            args.add(file.toString());
        }
        assertEquals(List.of("TwoCodelets", "AttentionOnThePioneer", "OwnLearner", "VectorLearner", "MakeByName"),
                List.copyOf(EXAMPLES.keySet()));
        JavaCompiler javac = ToolProvider.getSystemJavaCompiler();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int rc = javac.run(null, null, err, args.toArray(new String[0]));
        assertEquals(0, rc, "the README's java blocks do not compile:\n" + err.toString(StandardCharsets.UTF_8));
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
        assertTrue(Files.readString(Path.of("README.md")).contains("It prints `" + out + "`"),
                "the README quotes what the example prints: " + out);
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
        assertTrue(Files.readString(Path.of("README.md")).contains("It prints `" + out + "`"),
                "the README quotes what the example prints: " + out);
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
        assertTrue(Files.readString(Path.of("README.md")).contains("It prints `" + out + "`"),
                "the README quotes what the example prints: " + out);
    }

    @Test
    void theDependencySnippetCarriesTheCompilerSettingsAConsumerNeeds() throws IOException {
        String readme = Files.readString(Path.of("README.md"));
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
        String readme = Files.readString(Path.of("README.md"));
        assertTrue(readme.contains("mvn test"));
        assertTrue(readme.contains("scripts/conaim reproduce"));
        assertTrue(readme.contains("mvn -B install -DskipTests"));
        assertTrue(readme.contains("<artifactId>conaim-cst</artifactId>"));
    }
}

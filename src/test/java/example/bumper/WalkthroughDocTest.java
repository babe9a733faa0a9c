package example.bumper;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;

/**
 * docs/architecture.md's walkthrough shows the code {@link BumperWalkthroughTest} compiles and
 * runs: each region of that file between {@code // walkthrough: NAME} and {@code // end} is one of
 * the doc's {@code ```java} blocks, verbatim once de-indented.
 */
class WalkthroughDocTest {

    private static final Pattern REGION = Pattern.compile("^( *)// walkthrough: (\\w+)\\n(.*?)^ *// end\\n",
            Pattern.DOTALL | Pattern.MULTILINE);
    private static final Pattern JAVA_BLOCK = Pattern.compile("```java\\n(.*?)```", Pattern.DOTALL);

    static Map<String, String> regions(String source) {
        Map<String, String> out = new LinkedHashMap<>();
        Matcher m = REGION.matcher(source);
        while (m.find()) {
            int indent = m.group(1).length();
            StringBuilder sb = new StringBuilder();
            for (String line : m.group(3).split("\n", -1)) {
                sb.append(line.length() >= indent ? line.substring(indent) : line.strip()).append('\n');
            }
            out.put(m.group(2), sb.toString().replaceAll("\\n+$", "\n"));
        }
        return out;
    }

    @Test
    void theWalkthroughsBlocksAreTheTestsCode() throws IOException {
        String source = Files.readString(Path.of("src/test/java/example/bumper/BumperWalkthroughTest.java"));
        Map<String, String> regions = regions(source);
        assertEquals(List.of("sense", "action", "state", "experiment", "run"), new ArrayList<>(regions.keySet()));
        String doc = Files.readString(Path.of("docs", "architecture.md"));
        List<String> blocks = new ArrayList<>();
        Matcher m = JAVA_BLOCK.matcher(doc);
        while (m.find()) {
            blocks.add(m.group(1));
        }
        regions.forEach((name, code) -> assertTrue(blocks.contains(code),
                "docs/architecture.md's walkthrough lacks the block '" + name + "' of BumperWalkthroughTest:\n" + code));
    }
}

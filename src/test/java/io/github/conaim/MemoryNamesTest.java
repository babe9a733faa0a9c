package io.github.conaim;

import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.conaim.attention.pioneer.AttentionPathway;
import io.github.conaim.behavior.WheelsContainer;
import io.github.conaim.learning.LearnerCodelet;
import io.github.conaim.robot.codelets.GetLaserCodelet;
import io.github.conaim.robot.codelets.GetSonarCodelet;
import io.github.conaim.robot.codelets.GroundTruthCodelet;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/** Each memory name of the learning mind is spelled once, as a constant of the package that writes it. */
class MemoryNamesTest {

    private static final Pattern DECLARATION = Pattern.compile("String\\s+(\\w+)\\s*=\\s*\"([^\"]*)\"\\s*;");

    @Test
    void everyMemoryNameIsDeclaredOnceByItsWriter() throws IOException {
        List<String> owners = List.of(
                "GetSonarCodelet.OUTPUT=" + GetSonarCodelet.OUTPUT,
                "GetLaserCodelet.OUTPUT=" + GetLaserCodelet.OUTPUT,
                "GroundTruthCodelet.OUTPUT=" + GroundTruthCodelet.OUTPUT,
                "AttentionPathway.SALIENCE_MAP=" + AttentionPathway.SALIENCE_MAP,
                "AttentionPathway.WINNER=" + AttentionPathway.WINNER,
                "AttentionPathway.WINNERS=" + AttentionPathway.WINNERS,
                "LearnerCodelet.STATE_MEMORY=" + LearnerCodelet.STATE_MEMORY,
                "LearnerCodelet.ACTION_MEMORY=" + LearnerCodelet.ACTION_MEMORY,
                "WheelsContainer.NAME=" + WheelsContainer.NAME);
        List<String> declarations = new ArrayList<>();
        try (Stream<Path> files = Files.walk(Path.of("src", "main", "java"))) {
            for (Path f : (Iterable<Path>) files.filter(p -> p.toString().endsWith(".java"))::iterator) {
                Matcher m = DECLARATION.matcher(Files.readString(f));
                while (m.find()) {
                    if (!m.group(1).startsWith("MODE_")) { // a state mode's label, not a memory
                        declarations.add(f.getFileName().toString().replace(".java", "") + "." + m.group(1) + "="
                                + m.group(2));
                    }
                }
            }
        }
        for (String owner : owners) {
            String value = owner.substring(owner.indexOf('=') + 1);
            List<String> found = declarations.stream().filter(d -> d.endsWith("=" + value)).toList();
            assertEquals(List.of(owner), found, "the memory name '" + value + "' is spelled in more than its owner");
        }
    }
}

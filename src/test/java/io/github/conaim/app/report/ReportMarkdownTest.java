package io.github.conaim.app.report;

import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.conaim.experiment.Configuration;
import io.github.conaim.experiment.Experiment;
import io.github.conaim.learning.StateMode;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** How a report counts the configurations it holds. */
class ReportMarkdownTest {

    @Test
    void configurationsBeyondTheThesisAreCountedApartFromTheThesissFourteen() {
        List<Configuration> some = new ArrayList<>(Configuration.all());
        assertEquals("14 of the 14 configurations", ReportMarkdown.ofConfigurations(some));
        some.add(new Configuration(Experiment.EXP02, StateMode.FOCUS));
        some.add(new Configuration(Experiment.EXP01, StateMode.SONAR_NEAREST));
        assertEquals("14 of the 14 configurations and 2 beyond the thesis", ReportMarkdown.ofConfigurations(some));
        assertEquals("1 of the 14 configurations and 1 beyond the thesis", ReportMarkdown.ofConfigurations(
                List.of(new Configuration(Experiment.EXP01, StateMode.SONAR),
                        new Configuration(Experiment.EXP03, StateMode.FOCUS_SALIENCE))));
    }
}

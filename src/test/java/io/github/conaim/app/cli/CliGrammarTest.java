package io.github.conaim.app.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import org.junit.jupiter.api.Test;
import picocli.CommandLine;
import picocli.CommandLine.Model.ArgSpec;
import picocli.CommandLine.Model.OptionSpec;

/** One grammar across every command: option names, placeholders, help text and exit codes. */
class CliGrammarTest {

    private static List<CommandLine> allCommands() {
        List<CommandLine> all = new ArrayList<>();
        collect(ConaimCli.commandLine(), all);
        return all;
    }

    private static void collect(CommandLine cl, List<CommandLine> into) {
        into.add(cl);
        for (CommandLine sub : cl.getSubcommands().values()) {
            if (!into.contains(sub)) {
                collect(sub, into);
            }
        }
    }

    @Test
    void noArgumentsPrintsTheUsageAndExits2() {
        CliRun r = CliRun.of();
        assertEquals(2, r.exit());
        assertTrue(r.err().startsWith("Usage: conaim"), r.err());
        assertEquals("", r.out());
        assertEquals(2, CliRun.of("bench").exit());
    }

    @Test
    void everyHelpListsTheExitCodes() {
        for (CommandLine cl : allCommands()) {
            String help = cl.getUsageMessage(CommandLine.Help.Ansi.OFF);
            String name = cl.getCommandSpec().qualifiedName();
            assertTrue(help.contains("Exit codes:"), name + ":\n" + help);
            assertTrue(help.contains("  0   done"), name + ":\n" + help);
            assertTrue(help.contains("  1   failure"), name + ":\n" + help);
            assertTrue(help.contains("  2   bad arguments or"), name + ":\n" + help);
        }
    }

    @Test
    void theSameOptionHasTheSameNameAndPlaceholderEverywhere() {
        Map<String, String> labels = Map.of("--out", "DIR", "--report", "FILE", "--seed", "N", "--seeds", "N",
                "--png", "FILE", "--config", "FILE", "--episodes", "N", "--width", "PX", "--direction-score", "SCORE",
                "--scene", "SCENE");
        Set<String> placeholders = Set.of("N", "DIR", "FILE", "PX", "S", "X", "SCENE", "SCORE", "MODE", "FORMAT",
                "ABILITY", "SENSOR", "DRIVE", "EXP", "X,Y,YAW", "EXPERIMENT", "ID", "RESULTS_DIR", "COMMAND", "PROFILE", "DESIGN", "K", "POLICY");
        for (CommandLine cl : allCommands()) {
            String name = cl.getCommandSpec().qualifiedName();
            for (OptionSpec o : cl.getCommandSpec().options()) {
                if (o.hidden() || o.typeInfo().isBoolean() || o.usageHelp() || o.versionHelp()) {
                    continue;
                }
                String label = o.paramLabel();
                String expected = labels.get(o.longestName());
                if (expected != null) {
                    assertEquals(expected, label, name + " " + o.longestName());
                }
                assertTrue(placeholders.contains(label), name + " " + o.longestName() + ": placeholder " + label);
            }
            for (ArgSpec a : cl.getCommandSpec().positionalParameters()) {
                assertTrue(placeholders.contains(a.paramLabel()), name + ": placeholder " + a.paramLabel());
            }
        }
    }

    @Test
    void descriptionsHaveNoHardLineBreaksNorIssueReferencesAndEnumsShowTheirValues() {
        for (CommandLine cl : allCommands()) {
            if (cl.getCommand() instanceof CommandLine.HelpCommand) {
                continue; // picocli's own
            }
            String name = cl.getCommandSpec().qualifiedName();
            List<String> texts = new ArrayList<>(List.of(cl.getCommandSpec().usageMessage().description()));
            for (ArgSpec a : cl.getCommandSpec().args()) {
                texts.addAll(List.of(a.description()));
                if (a.type().isEnum() && !a.hidden()) {
                    String help = cl.getUsageMessage(CommandLine.Help.Ansi.OFF);
                    for (Object constant : a.type().getEnumConstants()) {
                        assertTrue(help.contains(((Enum<?>) constant).name()), name + " " + a + ": " + constant);
                    }
                }
            }
            for (String t : texts) {
                assertFalse(t.contains("\n") || t.contains("%n"), name + ": a line break in: " + t);
                assertFalse(t.toLowerCase(Locale.ROOT).matches(".*\\bissue\\s*#?\\d.*"), name + ": " + t);
            }
        }
    }

    @Test
    void oneDefaultWidthForEveryWindowAndFrame() {
        for (CommandLine cl : allCommands()) {
            OptionSpec w = cl.getCommandSpec().findOption("--width");
            if (w != null) {
                assertEquals(ConaimCli.DEFAULT_WIDTH, w.defaultValue(), cl.getCommandSpec().qualifiedName());
            }
        }
    }

    @Test
    void theDirectionScoreTakesTheSameValuesEverywhere() {
        for (String command : List.of("attention", "validate")) {
            OptionSpec o = ConaimCli.commandLine().getSubcommands().get(command).getCommandSpec()
                    .findOption("--direction-score");
            List<String> values = new ArrayList<>();
            o.completionCandidates().forEach(values::add);
            assertEquals(List.of("AGREEMENT", "RARITY"), values, command);
        }
    }
}

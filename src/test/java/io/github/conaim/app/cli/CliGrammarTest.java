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
        Map<String, String> labels = new java.util.HashMap<>(Map.of("--out", "DIR", "--report", "FILE", "--seed", "N",
                "--seeds", "N", "--png", "FILE", "--config", "FILE", "--episodes", "N", "--width", "PX",
                "--direction-score", "SCORE", "--scene", "SCENE"));
        labels.putAll(Map.of("--direction-scores", "SCORE", "--first-seed", "N", "--test-runs", "N", "--jobs", "N",
                "--update-docs", "FILE"));
        Set<String> placeholders = Set.of("N", "DIR", "FILE", "PX", "S", "X", "SCENE", "SCORE", "MODE", "FORMAT",
                "ABILITY", "SENSOR", "DRIVE", "EXP", "X,Y,YAW", "EXPERIMENT", "ID", "RESULTS_DIR", "COMMAND", "PROFILE", "DESIGN", "K", "KIND", "POLICY",
                "BODY", "tcp://HOST:PORT", "PATH");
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
                        // its name, or the kebab-case form a converter reads (learning-study for LEARNING_STUDY)
                        String n = ((Enum<?>) constant).name();
                        assertTrue(help.contains(n) || help.contains(n.toLowerCase(Locale.ROOT).replace('_', '-')),
                                name + " " + a + ": " + constant);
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
    void oneDefaultSeedForEveryCommand() {
        int seen = 0;
        for (CommandLine cl : allCommands()) {
            for (String name : List.of("--seed", "--first-seed")) {
                OptionSpec o = cl.getCommandSpec().findOption(name);
                if (o != null) {
                    assertEquals(ConaimCli.DEFAULT_SEED, o.defaultValue(), cl.getCommandSpec().qualifiedName() + " " + name);
                    seen++;
                }
            }
        }
        assertTrue(seen >= 8, "run, demo, sense, view, validate, bench world, reproduce, piaget run: " + seen);
    }

    @Test
    void oneNamePerMeaningAndTheOldNamesHiddenAsDeprecated() {
        // names that mean the same as another name: never visible, always "Deprecated: <the new name>"
        Map<String, String> replaced = Map.of("--test-episodes", "--test-runs", "--write-doc", "--update-docs");
        for (CommandLine cl : allCommands()) {
            String name = cl.getCommandSpec().qualifiedName();
            for (OptionSpec o : cl.getCommandSpec().options()) {
                String now = replaced.get(o.longestName());
                if (now != null) {
                    assertTrue(o.hidden(), name + " " + o.longestName() + " is visible");
                    assertTrue(o.description()[0].startsWith("Deprecated: " + now), name + " " + o.longestName());
                }
                if (o.hidden() && !o.usageHelp() && !o.versionHelp()) {
                    assertTrue(o.description().length > 0 && o.description()[0].startsWith("Deprecated: "),
                            name + " " + o.longestName() + ": a hidden option says what replaces it");
                }
            }
        }
        // the commands that train take the same options for the same things
        for (String command : List.of("reproduce", "piaget run")) {
            CommandLine cl = command.equals("reproduce") ? ConaimCli.commandLine().getSubcommands().get("reproduce")
                    : ConaimCli.commandLine().getSubcommands().get("piaget").getSubcommands().get("run");
            for (String option : List.of("--test-runs", "--episodes", "--jobs", "--no-progress", "--first-seed", "--out",
                    "--quick", "--resume")) {
                assertTrue(cl.getCommandSpec().findOption(option) != null, command + " has no " + option);
            }
        }
        for (String command : List.of("design", "catalog")) {
            OptionSpec o = ConaimCli.commandLine().getSubcommands().get(command).getCommandSpec().findOption("--update-docs");
            assertTrue(o != null && !o.hidden(), command + " --update-docs");
        }
    }

    @Test
    void piagetQuickRunsGoUnderResultsQuickAndAResultThatIsNotOneIsNeitherKeptNorOverwritten(
            @org.junit.jupiter.api.io.TempDir java.nio.file.Path dir) throws java.io.IOException {
        assertEquals("results/quick/piaget", PiagetCommand.Run.QUICK_OUT);
        java.nio.file.Path f = io.github.conaim.experiment.piaget.PiagetResults.file(dir,
                io.github.conaim.experiment.piaget.PiagetExperiment.TOUCH,
                io.github.conaim.experiment.piaget.PiagetExperiment.TOUCH.conditions().get(0).id(), 1);
        java.nio.file.Files.createDirectories(f.getParent());
        java.nio.file.Files.writeString(f, "{}");
        CliRun r = CliRun.of("piaget", "run", "TOUCH", "--quick", "--seeds", "1", "--out", dir.toString(), "--no-progress");
        assertEquals(2, r.exit(), r.out());
        assertEquals("conaim: " + f + ": not a Piagetian run result: field 'experiment': expected an object", r.err().trim());
        assertEquals("{}", java.nio.file.Files.readString(f), "left as it was");
        assertEquals(2, CliRun.of("piaget", "run", "TOUCH", "--resume", "--force", "--out", dir.toString()).exit());
    }

    @Test
    void aReproductionListsTheFolderItWouldWriteEvenWhenOutNamesTheProfile() {
        CliRun r = CliRun.of("reproduce", "--profile", "calibrated", "--out", "results/repro/calibrated", "--list-jobs",
                "--only", "EXP01");
        assertEquals(0, r.exit(), r.err());
        assertTrue(r.out().contains(" --out results/repro/calibrated "), r.out());
        assertTrue(!r.out().contains("calibrated/calibrated"), r.out());
    }

    @Test
    void theDirectionScoreTakesTheSameValuesEverywhere() {
        for (String command : List.of("attention", "validate")) {
            OptionSpec o = ConaimCli.commandLine().getSubcommands().get(command).getCommandSpec()
                    .findOption(command.equals("validate") ? "--direction-scores" : "--direction-score");
            List<String> values = new ArrayList<>();
            o.completionCandidates().forEach(values::add);
            assertEquals(List.of("AGREEMENT", "RARITY", "CODE_RARITY"), values, command);
        }
    }
}

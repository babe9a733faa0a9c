package io.github.conaim.app.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.experiment.Profile;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.function.Function;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Collectors;
import org.junit.jupiter.api.Test;
import picocli.CommandLine;
import picocli.CommandLine.Model.OptionSpec;

/**
 * What every command's {@code --help} says its default profile is, against the profile it runs when
 * given none; and the help quotes no placeholder it could not resolve.
 */
class HelpDefaultsTest {

    private static final Pattern DEFAULT = Pattern.compile("\\bdefault ([a-z][a-z-]*(?:,[a-z][a-z-]*)*)");

    /** Each command with a profile option, and the profiles it runs when parsed with no option at all. */
    private static final Map<String, Function<CommandLine, List<Profile>>> EFFECTIVE = Map.of(
            "conaim run", cl -> List.of(((RunCommand) cl.getCommand()).options.profile()),
            "conaim reproduce", cl -> ((ReproduceCommand) cl.getCommand()).profiles(),
            "conaim demo", cl -> List.of(((DemoCommand) cl.getCommand()).profile()),
            "conaim probe-state", cl -> List.of(((ProbeStateCommand) cl.getCommand()).profile()));

    private static List<CommandLine> allCommands(CommandLine cl, List<CommandLine> into) {
        into.add(cl);
        for (CommandLine sub : cl.getSubcommands().values()) {
            if (!into.contains(sub)) {
                allCommands(sub, into);
            }
        }
        return into;
    }

    /** @return the profiles the option's description names as its default, in order */
    private static List<String> statedDefault(OptionSpec o) {
        String text = String.join(" ", o.description());
        Matcher m = DEFAULT.matcher(text);
        assertTrue(m.find(), o.longestName() + " states its default: " + text);
        return List.of(m.group(1).split(","));
    }

    @Test
    void everyCommandsStatedDefaultProfileIsTheOneItRuns() {
        Map<String, String> checked = new TreeMap<>();
        for (CommandLine cl : allCommands(ConaimCli.commandLine(), new ArrayList<>())) {
            String name = cl.getCommandSpec().qualifiedName();
            for (String option : List.of("--profile", "--profiles")) {
                OptionSpec o = cl.getCommandSpec().findOption(option);
                if (o == null || o.hidden()) {
                    continue;
                }
                assertTrue(EFFECTIVE.containsKey(name), name + " takes " + option + ": add it to this test");
                CommandLine fresh = parsed(name);
                List<String> runs = EFFECTIVE.get(name).apply(fresh).stream().map(Profile::label).toList();
                List<String> stated = statedDefault(o);
                if (option.equals("--profile") && runs.size() > 1) {
                    // reproduce's --profile is one profile; its description names the main job as well
                    assertTrue(String.join(" ", o.description()).contains(String.join(",", runs)), name + " " + option);
                    assertEquals(List.of(Profile.DEFAULT.label()), stated, name + " " + option);
                } else {
                    assertEquals(runs, stated, name + " " + option + ": --help says one default, the command runs another");
                }
                checked.put(name + " " + option, String.join(",", stated));
            }
        }
        String one = Profile.DEFAULT.label();
        assertEquals(Map.of("conaim run --profile", one, "conaim reproduce --profile", one,
                "conaim reproduce --profiles", HelpValues.mainJob(), "conaim demo --profile", one,
                "conaim probe-state --profile", one), checked, "one default profile everywhere, and the main job");
    }

    @Test
    void theProfileConstantsAreWhatTheHelpQuotes() {
        assertEquals(Profile.DEFAULT.label(), new HelpValues().getString(HelpValues.PROFILE));
        assertEquals(Profile.MAIN_JOB.stream().map(Profile::label).collect(Collectors.joining(",")),
                new HelpValues().getString(HelpValues.MAIN_JOB));
        String help = ConaimCli.commandLine().getSubcommands().get("reproduce").getUsageMessage(CommandLine.Help.Ansi.OFF);
        assertTrue(help.contains("default: the main job's profiles, " + HelpValues.mainJob()), help);
        assertFalse(help.contains("calibrated profile only"), help);
    }

    @Test
    void aDeprecatedProfileIsWarnedOfOnceOnTheCommandsOwnErrorStream() {
        CliRun r = CliRun.of("reproduce", "--profiles", "calibrated,spec,calibrated", "--list-jobs", "--only", "EXP01");
        assertEquals(0, r.exit(), r.err());
        assertEquals(List.of("conaim: warning: " + Profile.CALIBRATED.deprecation().orElseThrow()), r.err().lines().toList());
        CliRun help = CliRun.of("reproduce", "--profile", "calibrated", "--help");
        assertEquals(0, help.exit());
        assertEquals("", help.err(), "no warning with --help");
    }

    @Test
    void noHelpQuotesAnUnresolvedValue() {
        for (CommandLine cl : allCommands(ConaimCli.commandLine(), new ArrayList<>())) {
            String help = cl.getUsageMessage(CommandLine.Help.Ansi.OFF);
            assertFalse(help.contains("${"), cl.getCommandSpec().qualifiedName() + ":\n" + help);
            assertFalse(help.contains("null"), cl.getCommandSpec().qualifiedName() + ":\n" + help);
        }
    }

    /** @return the command, parsed from the top with no option but its required positional arguments */
    private static CommandLine parsed(String qualifiedName) {
        List<String> args = new ArrayList<>(List.of(qualifiedName.substring("conaim ".length()).split(" ")));
        args.addAll(List.of(positionals(qualifiedName)));
        CommandLine.ParseResult r = ConaimCli.commandLine().parseArgs(args.toArray(new String[0]));
        while (r.hasSubcommand()) {
            r = r.subcommand();
        }
        return r.commandSpec().commandLine();
    }

    /** The required positional arguments of each command, so that it parses. */
    private static String[] positionals(String name) {
        return name.equals("conaim run") ? new String[] {"EXP01"} : new String[0];
    }
}

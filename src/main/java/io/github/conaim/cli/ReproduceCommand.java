package io.github.conaim.cli;

import java.util.concurrent.Callable;
import picocli.CommandLine.Command;

/** Reproduces the thesis's experiments. Placeholder until the experiment package lands. */
@Command(name = "reproduce", mixinStandardHelpOptions = true,
        description = "Run EXP01-EXP06 and write docs/reproduction.md (not available yet).")
final class ReproduceCommand implements Callable<Integer> {

    @picocli.CommandLine.Spec
    picocli.CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() {
        spec.commandLine().getErr().println("conaim reproduce: not available yet; the experiments have not landed.");
        return ConaimCli.EXIT_FAILURE;
    }
}

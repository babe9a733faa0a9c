package io.github.conaim.app.cli;

import java.util.concurrent.Callable;
import picocli.CommandLine.Command;

/** {@code conaim bench TARGET}: throughput measurements, printed as JSON. */
@Command(name = "bench", mixinStandardHelpOptions = true,
        description = "Measure throughput; prints JSON. Targets are subcommands.",
        subcommands = {BenchWorldCommand.class})
final class BenchCommand implements Callable<Integer> {

    @picocli.CommandLine.Spec
    picocli.CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() {
        return ConaimCli.usageError(spec);
    }
}

package io.github.conaim.app.cli;

import picocli.CommandLine.Command;

/** {@code conaim bench TARGET}: throughput measurements, printed as JSON. */
@Command(name = "bench", mixinStandardHelpOptions = true,
        description = "Measure throughput; prints JSON. Targets are subcommands.",
        subcommands = {BenchWorldCommand.class})
final class BenchCommand implements Runnable {

    @picocli.CommandLine.Spec
    picocli.CommandLine.Model.CommandSpec spec;

    @Override
    public void run() {
        spec.commandLine().usage(spec.commandLine().getOut());
    }
}

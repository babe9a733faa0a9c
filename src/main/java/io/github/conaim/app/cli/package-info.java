/**
 * The {@code conaim} command line (picocli), launched by {@code scripts/conaim}. Start with
 * {@link io.github.conaim.app.cli.ConaimCli}: it lists every command, states the grammar they share
 * ({@code --out DIR}, {@code --report FILE}, {@code --seed N}, {@code --seeds N}) and the exit codes
 * (0 done, 1 failure, 2 bad arguments or input). Each command is one class ({@code RunCommand},
 * {@code ReproduceCommand}, {@code AttentionCommand}, ...); bad input is an {@code InputException}
 * or a picocli conversion error, turned into one line on stderr by {@code CliExceptionHandler}.
 * Application code: the library packages never import it.
 */
package io.github.conaim.app.cli;

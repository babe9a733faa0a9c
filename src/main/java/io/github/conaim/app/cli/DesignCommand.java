package io.github.conaim.app.cli;

import io.github.conaim.experiment.thesis.ThesisDeployments;

import io.github.conaim.piaget.PiagetCatalog;
import io.github.conaim.piaget.design.DesignCheck;
import io.github.conaim.piaget.design.DesignJson;
import io.github.conaim.piaget.design.DesignRegistry;
import io.github.conaim.app.designdoc.DesignText;
import io.github.conaim.piaget.design.ExperimentDesign;
import io.github.conaim.app.designdoc.MethodologyDoc;
import io.github.conaim.piaget.design.MindGraph;
import io.github.conaim.app.designdoc.MindGraphDot;
import io.github.conaim.app.designdoc.MindGraphPng;
import io.github.conaim.app.report.Figures;
import java.awt.image.BufferedImage;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/**
 * {@code conaim design}: shows an experiment designed with the six-step methodology of the
 * thesis's Fig. 5.1 (purpose, robotics equivalent, CONAIM modules, temporal course, deployment,
 * evaluation), as text, Graphviz DOT of its codelet/memory graph, or JSON, and draws the graph as
 * a PNG with an SVG beside it. Exits 1 when the design's own check fails (its output is still printed).
 */
@Command(name = "design",
        header = "Show an experiment design (Fig. 5.1) with its codelet/memory graph.", mixinStandardHelpOptions = true,
        description = {
            "Show an experiment design (thesis Fig. 5.1: purpose, robotics equivalent, CONAIM modules, temporal"
                + " course, deployment, evaluation criteria) and its codelet/memory graph.",
            "Designs: the §6.6 validation and EXP01-EXP06 (§7.5). Ids ignore case."},
        exitCodeListHeading = "Exit codes:%n",
        exitCodeList = {"0:done", "1:failure, or the design fails its own check (its output is still printed)",
            "2:bad arguments or input"})
final class DesignCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Parameters(index = "0", arity = "0..1", paramLabel = "ID", description = "The design, e.g. EXP02 or VALIDATION.")
    String id;

    @Option(names = "--list", description = "List the designs.")
    boolean list;

    @Option(names = "--format", paramLabel = "FORMAT", defaultValue = "TEXT",
            description = "Output format: ${COMPLETION-CANDIDATES} (default ${DEFAULT-VALUE}, the six steps; DOT is"
                    + " the graph as Graphviz DOT; any case).")
    Format format;

    @Option(names = "--png", paramLabel = "FILE", description = "Also draw the design's codelet/memory graph into FILE (a PNG), and an"
            + " SVG of it beside it.")
    Path png;

    @Option(names = "--update-docs", paramLabel = "FILE", arity = "0..1", fallbackValue = MethodologyDoc.DOC_PATH,
            description = "Regenerate the list of designs in the committed " + MethodologyDoc.DOC_PATH + " (or in"
                    + " FILE) between its generated-section markers; takes no other option.")
    Path writeDoc;

    @Option(names = "--write-doc", hidden = true, paramLabel = "FILE", description = "Deprecated: --update-docs FILE.")
    Path legacyWriteDoc;

    /** Output formats. */
    enum Format { TEXT, DOT, JSON }

    @Override
    public Integer call() {
        Format fmt = format;
        PrintWriter out = spec.commandLine().getOut();
        DesignRegistry registry = ThesisDeployments.registry();
        PiagetCatalog catalog = PiagetCatalog.loadDefault();

        if (legacyWriteDoc != null) {
            CliExceptionHandler.deprecated(spec.commandLine(), "--write-doc FILE", "--update-docs [FILE]");
            if (writeDoc != null) {
                throw new InputException("give --update-docs [FILE] or the deprecated --write-doc FILE, not both");
            }
            writeDoc = legacyWriteDoc;
        }
        if (writeDoc != null) {
            if (id != null || list || png != null || spec.commandLine().getParseResult().hasMatchedOption("--format")) {
                throw new InputException("--update-docs regenerates the whole list of designs; do not combine it with"
                        + " an ID, --list, --png or --format");
            }
            MethodologyDoc.update(writeDoc, registry, catalog);
            out.println("wrote " + writeDoc + " (its designs section, " + registry.ids().size() + " designs)");
            out.flush();
            return ConaimCli.EXIT_OK;
        }
        if (list) {
            if (id != null || png != null) {
                throw new InputException("--list takes no design ID and no --png");
            }
            for (ExperimentDesign d : registry.designs()) {
                out.printf("%-11s %s [%s]%n", d.id(), d.title(), d.isDeclaredStructure() ? "declared structure" : "real wiring");
            }
            out.flush();
            return ConaimCli.EXIT_OK;
        }
        if (id == null) {
            throw new InputException("give a design ID or --list; known designs: " + String.join(", ", registry.ids()));
        }
        ExperimentDesign d = registry.find(id).orElseThrow(() -> new InputException(
                "unknown design '" + id + "'; known designs: " + String.join(", ", registry.ids())));
        if (png != null) {
            new PathGuard().outputFile("--png", png);
        }
        DesignCheck check = d.check(catalog);
        MindGraph graph = d.graph();
        String title = d.id() + ": " + d.title();
        switch (fmt) {
            case DOT -> out.print(MindGraphDot.render(graph, title));
            case JSON -> out.println(DesignJson.render(d, check, graph));
            default -> out.print(DesignText.render(d, check));
        }
        out.flush();
        if (png != null) {
            BufferedImage img = MindGraphPng.write(graph, title, png);
            PrintWriter err = spec.commandLine().getErr();
            err.println("wrote " + png + " (" + img.getWidth() + "x" + img.getHeight() + " px) and "
                    + Figures.svgOf(png));
            err.flush();
        }
        if (!check.ok()) {
            PrintWriter err = spec.commandLine().getErr();
            err.println("conaim: design " + d.id() + " fails its check: " + String.join("; ", check.problems()));
            err.flush();
            return ConaimCli.EXIT_FAILURE;
        }
        return ConaimCli.EXIT_OK;
    }

}
